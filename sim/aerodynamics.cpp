#include "sim/aerodynamics.h"

#include <cmath>

#include "planner/aerodynamics.h"

namespace tiltwing {

double wrapAngle(double a) {
  a = std::remainder(a, 2 * M_PI);  // in [-pi, pi]
  return a <= -M_PI ? a + 2 * M_PI : a;
}

AeroState liftDragWorld(const AircraftParams& p, double v, double gamma, double alpha, double thrust) {
  const WingForces w = wingForces(p, v, alpha, thrust);
  AeroState s;
  s.v = v;
  s.gamma = gamma;
  s.alpha = alpha;
  s.alpha_e = w.alpha_e;
  s.ve = w.ve;
  s.lift = w.lift;
  s.drag = w.drag;
  const double c = std::cos(gamma), sn = std::sin(gamma);
  s.force[0] = -w.lift * sn - w.drag * c;
  s.force[1] = w.lift * c - w.drag * sn;
  return s;
}

AeroState aeroForces(const AircraftParams& p, const double v_air[2], double chord_angle, double thrust,
                     double blend_speed) {
  const double v = std::hypot(v_air[0], v_air[1]);
  double gamma = chord_angle;  // V = 0: the wake direction
  if (v > 0) {
    gamma = std::atan2(v_air[1], v_air[0]);
    if (v < blend_speed) gamma += (1 - v / blend_speed) * wrapAngle(chord_angle - gamma);
  }
  return liftDragWorld(p, v, gamma, wrapAngle(chord_angle - gamma), thrust);
}

}  // namespace tiltwing
