// The paper's propeller-wake aerodynamics, eqs (9)-(12), and the exact elimination of the
// thrust through the virtual input tau, eq (18). Pure functions, shared by planner and simulator.
#pragma once

#include "planner/aircraft_params.h"

namespace tiltwing {

/// Wing forces and wake state for one air-relative condition.
struct WingForces {
  double ve = 0;        // effective velocity V_e [m/s], (10)
  double alpha_e = 0;   // effective angle of attack [rad], (9)
  double lift = 0;      // L [N], (12), perpendicular to the air-relative velocity
  double drag = 0;      // D [N], (11) with the full quadratic law (a2 included)
};

/// Lift and drag for air speed v [m/s], angle of attack alpha [rad] and thrust T [N], eqs (9)-(12).
WingForces wingForces(const AircraftParams& p, double v, double alpha, double thrust);

/// Denominator of (26): cos a + lambda sin a - kappa; positive on the usable alpha range.
double thrustDenominator(const AircraftParams& p, double alpha);

/// Thrust from the virtual input, T(tau, alpha) = tau / (cos a + lambda sin a - kappa), eq (26).
double thrustFromTau(const AircraftParams& p, double tau, double alpha);

/// Virtual input tau = T (cos a + lambda sin a - kappa), eq (18).
double tauFromThrust(const AircraftParams& p, double thrust, double alpha);

/// Normal-force function of (22) with the exact elimination of T (docs/paper-notes.md):
/// f(alpha, E, tau) = T sin a + L, with T = T(tau, alpha) also in the wake term. [N]
double normalForce(const AircraftParams& p, double alpha, double energy, double tau);

/// Derivative d f / d alpha of normalForce by central differences (used for mesh grading only).
double normalForceSlope(const AircraftParams& p, double alpha, double energy, double tau);

/// Effective angle of attack [rad] at (alpha, E, tau), with T eliminated as in normalForce.
double effectiveAlpha(const AircraftParams& p, double alpha, double energy, double tau);

/// Alpha poles of T(tau, alpha) (where the denominator vanishes), [rad]: {lower, upper}.
void thrustPoles(const AircraftParams& p, double* lower, double* upper);

}  // namespace tiltwing
