// A planned transition: one entry per discretisation point, the content of plan.csv.
#pragma once

#include <vector>

namespace tiltwing {

/// Planned states and inputs at the mesh points k = 0..N (SI, angles in radians, altitude up).
/// Inputs on the last point repeat the previous one.
struct Plan {
  std::vector<double> s, t, x, alt, v;           // arc length [m], time [s], position [m], speed [m/s]
  std::vector<double> gamma, gamma_ref;          // flight-path angle, prescribed gamma* [rad]
  std::vector<double> gamma_lo, gamma_hi;        // tube bounds on gamma [rad]
  std::vector<double> iw, alpha, alpha_e;        // tiltwing angle, angle of attack, effective AoA [rad]
  std::vector<double> thrust, torque, tau;       // T [N], M [N m], virtual input tau [N]

  size_t size() const { return s.size(); }
  /// Resizes every column to n points.
  void resize(size_t n);
};

}  // namespace tiltwing
