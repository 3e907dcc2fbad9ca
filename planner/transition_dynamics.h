// The discrete flight-path and tilt dynamics in the path coordinate s (paper, eqs 29-31, 39-40).
#pragma once

#include <cmath>

#include "planner/aircraft_params.h"

namespace tiltwing {

/// (31): zeta_{k+1} = a_k zeta_k + b_k M_k with a_k = 1 - (E_{k+1} - E_k) / (2 E_k) (the paper's explicit step).
/// With `exact`, (16) is integrated over the step instead: omega = zeta V obeys d omega / ds = M / (J_w V), so
/// a_k = sqrt(E_k / E_{k+1}), the exact factor that (31) expands to first order (beyond the paper).
inline double tiltRateDecay(double e_k, double e_k1, bool exact = false) {
  return exact ? std::sqrt(e_k / e_k1) : 1.0 - (e_k1 - e_k) / (2.0 * e_k);
}
/// (31): b_k = delta_k / (J_w E_k); with `exact`, delta_k / (J_w sqrt(E_k E_{k+1})).
inline double tiltTorqueGain(const AircraftParams& p, double e_k, double e_k1, double delta, bool exact = false) {
  return exact ? delta / (p.wing_inertia * std::sqrt(e_k * e_k1)) : delta / (p.wing_inertia * e_k);
}

/// (29)/(40): gamma_{k+1} = gamma_k + delta/(m E_k) (f - m g cos gamma_k) for a given f value.
double gammaStep(const AircraftParams& p, double gamma, double delta, double energy, double normal_force);

/// (39): E_{k+1} = E_k + 2 delta/m (T cos a - D - m g sin gamma), with the full quadratic drag.
double energyStep(const AircraftParams& p, double energy, double delta, double thrust, double alpha, double gamma);

/// Per-step gain of the explicit gamma update, 1 - delta f'(alpha) / (m E): |gain| > 1 is the
/// low-speed stiffness of docs/paper-notes.md.
double gammaStepGain(const AircraftParams& p, double delta, double energy, double normal_force_slope);

}  // namespace tiltwing
