// An independent reference for the sim tests: the paper's equations (1)-(3) and (9)-(12) written out
// again from the paper with Table I's values, sharing no code with planner/ or sim/.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "planner/plan.h"

namespace tiltwing {
namespace ref {

// Table I
constexpr double kMass = 752.2, kG = 9.81, kS = 8.93, kA = 2.83, kN = 4, kJw = 1100, kRho = 1.225;
constexpr double kB0 = 0.43, kB1 = 0.11, kA0 = 0.02, kA1 = 0.004, kA2 = 7.6e-5;
constexpr double kTmax = 8855, kMmax = 50;

/// (9)-(12): effective velocity, effective angle of attack [rad], lift and drag [N].
struct Wake {
  double ve, alpha_e, lift, drag;
};
inline Wake wake(double v, double alpha, double thrust) {
  Wake w;
  w.ve = std::sqrt(v * v + 2 * thrust / (kRho * kA * kN));
  w.alpha_e = std::asin(v / w.ve * std::sin(alpha));
  const double ad = w.alpha_e * 180 / M_PI;
  w.lift = 0.5 * kRho * kS * (kB1 * ad + kB0) * w.ve * w.ve;
  w.drag = 0.5 * kRho * kS * (kA2 * ad * ad + kA1 * ad + kA0) * w.ve * w.ve;
  return w;
}

/// (1)-(3): dV/dt, d gamma/dt and d^2 i_w/dt^2.
struct Rates {
  double vdot, gammadot, iwddot;
};
inline Rates eom(double v, double gamma, double alpha, double thrust, double torque) {
  const Wake w = wake(v, alpha, thrust);
  Rates r;
  r.vdot = (thrust * std::cos(alpha) - w.drag - kMass * kG * std::sin(gamma)) / kMass;
  r.gammadot = (thrust * std::sin(alpha) + w.lift - kMass * kG * std::cos(gamma)) / (kMass * v);
  r.iwddot = torque / kJw;
  return r;
}

/// Cartesian acceleration (x, z up) of a point moving with speed v along gamma with rates vdot, gammadot.
inline void cartesian(double v, double gamma, double vdot, double gammadot, double a[2]) {
  a[0] = vdot * std::cos(gamma) - v * gammadot * std::sin(gamma);
  a[1] = vdot * std::sin(gamma) + v * gammadot * std::cos(gamma);
}

/// Level trim at speed v with acceleration vdot (gamma = 0, gamma' = 0): thrust and alpha by Newton.
bool levelTrim(double v, double vdot, double* thrust, double* alpha);

/// A plan obtained by integrating (1)-(4) in time (RK4, 1 ms) under a closed-loop input history: a
/// smooth speed ramp from v0 to vf over `ramp_s`, thrust and wing angle scheduled on the level trim of
/// that ramp with feedback to stay level, and the tilt torque from a PD on the scheduled i_w within
/// +-50 N m. Rows every `row_dt`; M is held over each row interval and T is linear within it, as the
/// simulator replays them. gamma_lo/hi are gamma -+ 0.5 deg (a synthetic tube).
Plan integratedPlan(double v0, double vf, double ramp_s, double hold_s, double row_dt);

/// A constant-input plan at the level trim of speed v for `duration` seconds.
Plan trimPlan(double v, double duration, double row_dt);

}  // namespace ref
}  // namespace tiltwing
