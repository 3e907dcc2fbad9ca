#include "planner/aerodynamics.h"

#include <algorithm>
#include <cmath>

namespace tiltwing {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
}

WingForces wingForces(const AircraftParams& p, double v, double alpha, double thrust) {
  WingForces w;
  const double t = std::max(thrust, 0.0);
  const double ve2 = v * v + 2.0 * t / p.rho_a_n();
  w.ve = std::sqrt(ve2);
  if (w.ve <= 0) return w;
  // (9): the wake turns the flow; the ratio is clamped only against rounding.
  const double s = std::clamp(v / w.ve * std::sin(alpha), -1.0, 1.0);
  w.alpha_e = std::asin(s);
  const double ae = w.alpha_e * kRadToDeg;  // the slopes are per degree (docs/paper-notes.md)
  const double q = 0.5 * p.rho * p.wing_area * ve2;
  w.lift = q * (p.b1 * ae + p.b0);
  w.drag = q * (p.a2 * ae * ae + p.a1 * ae + p.a0);
  return w;
}

double thrustDenominator(const AircraftParams& p, double alpha) {
  return std::cos(alpha) + p.lambda() * std::sin(alpha) - p.kappa();
}

double thrustFromTau(const AircraftParams& p, double tau, double alpha) {
  return tau / thrustDenominator(p, alpha);
}

double tauFromThrust(const AircraftParams& p, double thrust, double alpha) {
  return thrust * thrustDenominator(p, alpha);
}

double normalForce(const AircraftParams& p, double alpha, double energy, double tau) {
  const double t = thrustFromTau(p, tau, alpha);
  const WingForces w = wingForces(p, std::sqrt(std::max(energy, 0.0)), alpha, t);
  return t * std::sin(alpha) + w.lift;
}

double normalForceSlope(const AircraftParams& p, double alpha, double energy, double tau) {
  const double h = 1e-6;
  return (normalForce(p, alpha + h, energy, tau) - normalForce(p, alpha - h, energy, tau)) / (2 * h);
}

double effectiveAlpha(const AircraftParams& p, double alpha, double energy, double tau) {
  const double t = thrustFromTau(p, tau, alpha);
  return wingForces(p, std::sqrt(std::max(energy, 0.0)), alpha, t).alpha_e;
}

void thrustPoles(const AircraftParams& p, double* lower, double* upper) {
  // cos a + lambda sin a = r cos(a - phi) with r = sqrt(1 + lambda^2), phi = atan(lambda).
  const double lam = p.lambda();
  const double r = std::sqrt(1 + lam * lam);
  const double phi = std::atan(lam);
  const double c = std::acos(std::clamp(p.kappa() / r, -1.0, 1.0));
  *lower = phi - c;
  *upper = phi + c;
}

}  // namespace tiltwing
