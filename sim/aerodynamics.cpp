#include "sim/aerodynamics.h"

#include <cmath>

#include "planner/aerodynamics.h"

namespace tiltwing {

double wrapAngle(double a) {
  a = std::remainder(a, 2 * M_PI);  // in [-pi, pi]
  return a <= -M_PI ? a + 2 * M_PI : a;
}

namespace {

// liftDragWorld with the direction given by c = cos gamma, s = sin gamma
AeroState liftDragDir(const AircraftParams& p, double v, double gamma, double c, double sn, double alpha,
                      double thrust) {
  const WingForces w = wingForces(p, v, alpha, thrust);
  AeroState s;
  s.v = v;
  s.gamma = gamma;
  s.alpha = alpha;
  s.alpha_e = w.alpha_e;
  s.ve = w.ve;
  s.lift = w.lift;
  s.drag = w.drag;
  s.force[0] = -w.lift * sn - w.drag * c;
  s.force[1] = w.lift * c - w.drag * sn;
  return s;
}

}  // namespace

AeroState liftDragWorld(const AircraftParams& p, double v, double gamma, double alpha, double thrust) {
  return liftDragDir(p, v, gamma, std::cos(gamma), std::sin(gamma), alpha, thrust);
}

AeroState aeroForcesAxis(const AircraftParams& p, const double v_air[2], const double axis[2], double thrust,
                         double blend_speed) {
  const double v = std::sqrt(v_air[0] * v_air[0] + v_air[1] * v_air[1]);
  if (v >= blend_speed && v > 0) {
    // the common case: directions from the vectors, one atan2 each for alpha and gamma
    const double c = v_air[0] / v, sn = v_air[1] / v;
    const double sin_a = axis[1] * c - axis[0] * sn, cos_a = axis[0] * c + axis[1] * sn;
    return liftDragDir(p, v, std::atan2(sn, c), c, sn, std::atan2(sin_a, cos_a), thrust);
  }
  const double chord = std::atan2(axis[1], axis[0]);
  double gamma = chord;  // V = 0: the wake direction
  if (v > 0) {
    gamma = std::atan2(v_air[1], v_air[0]);
    gamma += (1 - v / blend_speed) * wrapAngle(chord - gamma);
  }
  return liftDragWorld(p, v, gamma, wrapAngle(chord - gamma), thrust);
}

AeroState aeroForces(const AircraftParams& p, const double v_air[2], double chord_angle, double thrust,
                     double blend_speed) {
  const double axis[2] = {std::cos(chord_angle), std::sin(chord_angle)};
  return aeroForcesAxis(p, v_air, axis, thrust, blend_speed);
}

}  // namespace tiltwing
