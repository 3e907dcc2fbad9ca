// Boundary conditions of a transition, shared by Algorithm 1 and the refinement stage.
#pragma once

#include <cmath>

namespace tiltwing {

/// Boundary conditions of the transition (scenario section `boundary`, Table II).
struct BoundaryConditions {
  double v0 = 0.5;                 // V(s_0) [m/s]
  double vf = 40;                  // V(s_f) [m/s]
  double iw0 = 75 * M_PI / 180;    // i_w(s_0) [rad]
  double omega0 = 0;               // d i_w / dt at s_0 [rad/s]
  double gamma0 = 0;               // gamma(s_0) [rad]
};

}  // namespace tiltwing
