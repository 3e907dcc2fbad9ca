// The complete longitudinal equations of motion (1)-(4) in time, with the full quadratic drag and the
// propeller-wake law (9)-(12) exactly as the simulator's aerodynamics use them, and the quantities the
// refinement stage constrains. Templated on the scalar so that one text serves doubles and jets.
#pragma once

#include <cmath>

#include "planner/aircraft_params.h"
#include "planner/jet.h"

namespace tiltwing {

/// Right-hand sides and path quantities at one instant, for speed V, flight-path angle gamma, tiltwing
/// angle i_w (pitch held at 0, so alpha = i_w - gamma) and thrust T.
template <class S>
struct LongitudinalRates {
  S x_rate;        // dx/dt = V cos gamma [m/s]
  S alt_rate;      // d alt/dt = V sin gamma [m/s]
  S accel;         // dV/dt = (T cos a - D - m g sin gamma) / m, eq (1) [m/s^2]
  S gamma_rate;    // dgamma/dt = (T sin a + L - m g cos gamma) / (m V), eq (2) [rad/s]
  S sin_alpha_e;   // sin alpha_e = (V / V_e) sin a, eq (9)
  S drive_power;   // tau V = T V (cos a + lambda sin a - kappa): the energy rate of P1's cost, eq (18) [W]
};

/// Evaluates (1), (2), (4), (9)-(12) and (18) at one instant; V must be positive.
template <class S>
LongitudinalRates<S> longitudinalRates(const AircraftParams& p, const S& v, const S& gamma, const S& iw,
                                       const S& thrust) {
  constexpr double kDegPerRad = 180.0 / M_PI;  // the lift and drag slopes are per degree
  const S alpha = iw - gamma;
  const S sa = sin(alpha), ca = cos(alpha), sg = sin(gamma), cg = cos(gamma);
  const S ve2 = v * v + thrust * (2.0 / p.rho_a_n());
  const S sae = v * sa / sqrt(ve2);
  const S ae = asin(sae) * kDegPerRad;
  const S q = ve2 * (0.5 * p.rho * p.wing_area);
  const S lift = q * (ae * p.b1 + p.b0);
  const S drag = q * (ae * ae * p.a2 + ae * p.a1 + p.a0);
  const double mg = p.mass * p.gravity;
  LongitudinalRates<S> r;
  r.x_rate = v * cg;
  r.alt_rate = v * sg;
  r.accel = (thrust * ca - drag - sg * mg) / p.mass;
  r.gamma_rate = (thrust * sa + lift - cg * mg) / (v * p.mass);
  r.sin_alpha_e = sae;
  r.drive_power = thrust * v * (ca + sa * p.lambda() - p.kappa());
  return r;
}

}  // namespace tiltwing
