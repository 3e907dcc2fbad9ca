// Initial feasible guess for P2-double-dagger (docs/paper-notes.md): trim alpha per step, a torque sequence that
// tracks the trim tiltwing angle within the torque limits, and a simulation of (29)-(31).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "planner/aircraft_params.h"

namespace tiltwing {

/// Trim angles of attack f_k(alpha) = m g cos gamma*_k + m E_k gamma*'_k, solved by Newton or NLopt LD_SLSQP.
struct TrimResult {
  std::vector<double> alpha;  // (N) trim alpha per step [rad]; the closest bound where no trim exists
  std::vector<double> alpha_lo, alpha_hi;  // (N) the alpha bounds each step was trimmed within [rad]
  int empty_step = -1;        // first step whose bounds were empty (then nothing else is filled)
  int untrimmed = 0;          // steps without a trim within their alpha bounds
  int first_untrimmed = -1, last_untrimmed = -1;
  double worst_deficit = 0;   // largest |f - target| at the clamped alpha [N]
  std::string message;        // summary of the untrimmed stretch, empty if every step trims
};

/// Solves the trim of every step within [alpha_lo_k, alpha_hi_k]; `f(k, alpha)` is the normal force.
/// Where no root exists, alpha is the bound closest to trim and the step is counted as untrimmed.
/// `bounds(k, alpha_ref, lo, hi)` gives step k's alpha interval around the previous step's trim (false: empty).
/// `newton_first`: each step tries Newton's method from the previous trim first (a few evaluations), and
/// SLSQP (the closest root to that trim) where Newton stalls or lands over a degree away.
TrimResult trimAngles(const std::function<double(int, double)>& f, const std::vector<double>& target,
                      const std::function<bool(int, double, double*, double*)>& bounds, double alpha_start,
                      bool newton_first = true);

/// Time-varying LQR of the discrete tilt dynamics (30)-(31) about a reference, with saturation.
struct TiltTracker {
  std::vector<double> k_iw, k_zeta;  // (N) feedback gains on (i_w - i_ref, zeta - zeta_ref) [N m/rad, N m/(rad/m)]
  std::vector<double> m_ff;          // (N) feedforward torque [N m]
  std::vector<double> iw_ref, zeta_ref;  // (N+1) reference [rad], [rad/m]
};

/// Designs the tracker for reference i_ref (N+1) on steps delta (N) with energies E (N+1).
/// q_iw and q_rate weight the angle [rad] and rate [rad/s] errors against torque / M_bar.
/// `exact_step` selects the discretisation of (31) (see tiltRateDecay).
TiltTracker designTiltTracker(const AircraftParams& p, const std::vector<double>& delta, const std::vector<double>& energy,
                              const std::vector<double>& iw_ref, double q_iw, double q_rate, bool exact_step = false);

}  // namespace tiltwing
