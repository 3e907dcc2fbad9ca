#include "planner/transition_dynamics.h"

#include <cmath>

#include "planner/aerodynamics.h"

namespace tiltwing {

double gammaStep(const AircraftParams& p, double gamma, double delta, double energy, double normal_force) {
  return gamma + delta / (p.mass * energy) * (normal_force - p.mass * p.gravity * std::cos(gamma));
}

double energyStep(const AircraftParams& p, double energy, double delta, double thrust, double alpha, double gamma) {
  const WingForces w = wingForces(p, std::sqrt(std::max(energy, 0.0)), alpha, thrust);
  return energy + 2.0 * delta / p.mass * (thrust * std::cos(alpha) - w.drag - p.mass * p.gravity * std::sin(gamma));
}

double gammaStepGain(const AircraftParams& p, double delta, double energy, double normal_force_slope) {
  return 1.0 - delta * normal_force_slope / (p.mass * energy);
}

}  // namespace tiltwing
