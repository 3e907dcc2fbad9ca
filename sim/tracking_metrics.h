// How well a simulation tracked its plan: the `tracking` object of summary.json.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "planner/aircraft_params.h"
#include "planner/plan.h"
#include "sim/sim_log.h"

namespace tiltwing {

/// Nearest-point queries on the planned trajectory, the polyline through the plan's (x_k, alt_k).
class PlanTrack {
 public:
  explicit PlanTrack(const Plan& plan);
  /// Signed distance from (x, alt) to the polyline, positive to the left of the direction of travel
  /// (above, in forward flight); *k and *f locate the nearest point: segment k, fraction f in [0, 1].
  double crossTrack(double x, double alt, size_t* k, double* f) const;

 private:
  std::vector<double> x_, alt_;  // (N+1) plan points
};

/// How the metrics that judge a flight are taken (scenario section `sim`; docs/evaluation.md).
struct MetricSettings {
  // alpha_e is judged (max_loaded_alpha_e_deg) only where the wing's effective dynamic pressure
  // q_e = rho V_e^2 / 2 = rho V^2 / 2 + T / (A n) is at least this [Pa]. At 20 Pa the whole wing at
  // the paper's 15 deg bound (C_L 2.08) lifts 5% of the weight: below it, whatever alpha_e reads (a
  // thrust cut at hover makes it the air-relative alpha, 80-90 deg) cannot matter to the flight.
  // With any thrust near hover q_e is far above (hover: m g / (A n) = 650 Pa). 0 judges every row.
  double alpha_e_min_q_pa = 20;
  // the final speed is the mean ground speed over the last window [s] of the flight, not one sample
  double final_speed_window_s = 1;
};

/// Tracking figures of one simulation (angles in degrees, as reported).
struct TrackingMetrics {
  std::string controller;
  double max_alt_dev_m = 0;           // max |alt - alt_ref(t)|
  double rms_alt_dev_m = 0;           // RMS of the same
  double rms_path_dev_m = 0;          // RMS cross-track distance to the planned trajectory
  double max_path_dev_m = 0;          // max of the same
  double max_speed_err_mps = 0;       // max |V - V_ref(t)|, V relative to the air
  double max_ground_speed_err_mps = 0;  // max |V_g - V_ref(t)|, V_g the inertial (ground) speed
  double max_alpha_e_deg = 0;         // max |alpha_e|, every row
  double max_loaded_alpha_e_deg = 0;  // max |alpha_e| over the rows with q_e >= alpha_e_min_q_pa
  double low_q_fraction = 0;          // share of rows with q_e below alpha_e_min_q_pa (alpha_e not judged)
  double max_theta_deg = 0;           // max |theta| (the pitch hold's error)
  double max_iw_err_deg = 0;          // max |i_w - i_w,ref(t)|
  double tube_exit_fraction = 0;      // share of samples with gamma outside the planned tube
  double saturation_fraction = 0;     // share of control ticks with T or M at a limit after feedback
  double thrust_saturation_fraction = 0, torque_saturation_fraction = 0;
  double energy_J = 0;                // integral of T V cos(alpha) dt
  double final_speed_err_mps = 0;     // V(t_end) - V_f (signed), air-relative, one sample
  double final_ground_speed_err_mps = 0;  // mean V_g over the last final_speed_window_s - V_f (signed)
  double final_alt_dev_m = 0;         // alt(t_end) - alt_ref(t_end)
  double duration_s = 0;              // simulated time
  long steps = 0;                     // physics steps
  double steps_per_s = 0;             // physics steps per wall-clock second, stepping loop only
  double real_time_factor = 0;        // simulated seconds per wall-clock second
  double design_s = 0;                // controller design time (tvlqr linearisation and Riccati)
  long mpc_solves = 0;                // mpc: horizon problems solved (one per update)
  double mpc_solve_mean_ms = 0;       // mpc: wall time of one solve, mean, 99th percentile and max [ms]
  double mpc_solve_p99_ms = 0;
  double mpc_solve_max_ms = 0;
  double mpc_iterations_mean = 0;     // mpc: interior-point iterations per solve
  long mpc_fallbacks = 0;             // mpc: updates that failed or overran and flew tvlqr instead
  double mpc_active_fraction = 0;     // mpc: share of solves with a limit active somewhere in the horizon
  double plan_vdot_residual_rms_g = 0;   // the plan's own residual of (1) (sim/plan_consistency.h)
  double plan_normal_residual_rms_g = 0; // and of (2)
};

/// Fills the log's gamma_lo/gamma_hi columns with the plan's tube at each row's nearest plan point.
void fillTubeColumns(const Plan& plan, SimLog* log);

/// Ground speed at each row of the log [m/s]: |d(x, alt)/dt| of the logged positions, by central
/// differences (one-sided at the ends). The log holds the air-relative state; this is the inertial one.
std::vector<double> groundSpeeds(const SimLog& log);

/// Computes the metrics from a complete log (fixed rate log_dt) and the plan; saturation counts are
/// the number of control ticks with each input saturated (any: either of them) out of `ticks`.
/// `params` supplies rho and the disk area of the wake (q_e); `ms` the judging settings.
TrackingMetrics computeTrackingMetrics(const Plan& plan, const SimLog& log, double log_dt, long ticks,
                                       long thrust_sat, long torque_sat, long any_sat,
                                       const AircraftParams& params, const MetricSettings& ms);

}  // namespace tiltwing
