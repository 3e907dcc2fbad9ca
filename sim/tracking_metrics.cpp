#include "sim/tracking_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/aerodynamics.h"

namespace tiltwing {

namespace {
constexpr double kDeg = 180.0 / M_PI;
}

PlanTrack::PlanTrack(const Plan& plan) : x_(plan.x), alt_(plan.alt) {}

double PlanTrack::crossTrack(double x, double alt, size_t* k_out, double* f_out) const {
  double best = std::numeric_limits<double>::infinity(), signed_best = 0;
  size_t bk = 0;
  double bf = 0;
  for (size_t k = 0; k + 1 < x_.size(); ++k) {
    const double dx = x_[k + 1] - x_[k], dz = alt_[k + 1] - alt_[k];
    const double l2 = dx * dx + dz * dz;
    const double px = x - x_[k], pz = alt - alt_[k];
    const double f = l2 > 0 ? std::clamp((px * dx + pz * dz) / l2, 0.0, 1.0) : 0.0;
    const double ex = px - f * dx, ez = pz - f * dz;
    const double dist2 = ex * ex + ez * ez;
    if (dist2 < best) {
      best = dist2;
      bk = k;
      bf = f;
      const double cross = dx * pz - dz * px;  // > 0: left of the segment's direction
      signed_best = (cross >= 0 ? 1 : -1) * std::sqrt(dist2);
    }
  }
  if (k_out) *k_out = bk;
  if (f_out) *f_out = bf;
  return signed_best;
}

void fillTubeColumns(const Plan& plan, SimLog* log) {
  const PlanTrack track(plan);
  const size_t n = log->size();
  log->gamma_lo.resize(n);
  log->gamma_hi.resize(n);
  for (size_t i = 0; i < n; ++i) {
    size_t k = 0;
    double f = 0;
    track.crossTrack(log->x[i], log->alt[i], &k, &f);
    log->gamma_lo[i] = plan.gamma_lo[k] + f * (plan.gamma_lo[k + 1] - plan.gamma_lo[k]);
    log->gamma_hi[i] = plan.gamma_hi[k] + f * (plan.gamma_hi[k + 1] - plan.gamma_hi[k]);
  }
}

std::vector<double> groundSpeeds(const SimLog& log) {
  const size_t n = log.size();
  std::vector<double> vg(n, 0.0);
  if (n < 2) return vg;
  for (size_t i = 0; i < n; ++i) {
    const size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    const double dt = log.t[b] - log.t[a];
    vg[i] = dt > 0 ? std::hypot(log.x[b] - log.x[a], log.alt[b] - log.alt[a]) / dt : 0.0;
  }
  return vg;
}

TrackingMetrics computeTrackingMetrics(const Plan& plan, const SimLog& log, double log_dt, long ticks,
                                       long thrust_sat, long torque_sat, long any_sat,
                                       const AircraftParams& params, const MetricSettings& ms) {
  TrackingMetrics r;
  const size_t n = log.size();
  if (n == 0) return r;
  const PlanTrack track(plan);
  const std::vector<double> vg = groundSpeeds(log);
  double sum_alt2 = 0, sum_path2 = 0;
  long exits = 0, low_q = 0;
  for (size_t i = 0; i < n; ++i) {
    const double da = log.alt[i] - log.alt_ref[i];
    r.max_alt_dev_m = std::max(r.max_alt_dev_m, std::abs(da));
    sum_alt2 += da * da;
    const double dp = track.crossTrack(log.x[i], log.alt[i], nullptr, nullptr);
    r.max_path_dev_m = std::max(r.max_path_dev_m, std::abs(dp));
    sum_path2 += dp * dp;
    r.max_speed_err_mps = std::max(r.max_speed_err_mps, std::abs(log.v[i] - log.v_ref[i]));
    r.max_ground_speed_err_mps = std::max(r.max_ground_speed_err_mps, std::abs(vg[i] - log.v_ref[i]));
    r.max_alpha_e_deg = std::max(r.max_alpha_e_deg, std::abs(log.alpha_e[i]) * kDeg);
    // the wake law of the simulator's aerodynamics (10): q_e = rho V_e^2 / 2 = rho V^2 / 2 + T / (A n)
    const double ve = wingForces(params, log.v[i], log.alpha[i], log.thrust[i]).ve;
    if (0.5 * params.rho * ve * ve >= ms.alpha_e_min_q_pa) {
      r.max_loaded_alpha_e_deg = std::max(r.max_loaded_alpha_e_deg, std::abs(log.alpha_e[i]) * kDeg);
    } else {
      ++low_q;
    }
    r.max_theta_deg = std::max(r.max_theta_deg, std::abs(log.theta[i]) * kDeg);
    r.max_iw_err_deg = std::max(r.max_iw_err_deg, std::abs(log.iw[i] - log.iw_ref[i]) * kDeg);
    if (log.gamma[i] < log.gamma_lo[i] || log.gamma[i] > log.gamma_hi[i]) ++exits;
    // inputs are held over each log interval
    if (i + 1 < n) r.energy_J += log.thrust[i] * log.v[i] * std::cos(log.alpha[i]) * log_dt;
  }
  r.rms_alt_dev_m = std::sqrt(sum_alt2 / n);
  r.rms_path_dev_m = std::sqrt(sum_path2 / n);
  r.tube_exit_fraction = static_cast<double>(exits) / n;
  r.low_q_fraction = static_cast<double>(low_q) / n;
  if (ticks > 0) {
    r.saturation_fraction = static_cast<double>(any_sat) / ticks;
    r.thrust_saturation_fraction = static_cast<double>(thrust_sat) / ticks;
    r.torque_saturation_fraction = static_cast<double>(torque_sat) / ticks;
  }
  r.final_speed_err_mps = log.v[n - 1] - plan.v.back();
  // mean ground speed over the rows of the last window (at least the last row)
  const double t_from = log.t[n - 1] - ms.final_speed_window_s;
  double sum_vg = 0;
  size_t rows = 0;
  for (size_t i = n; i-- > 0 && (rows == 0 || log.t[i] >= t_from - 1e-9 * log_dt);) {
    sum_vg += vg[i];
    ++rows;
  }
  r.final_ground_speed_err_mps = sum_vg / static_cast<double>(rows) - plan.v.back();
  r.final_alt_dev_m = log.alt[n - 1] - log.alt_ref[n - 1];
  r.duration_s = log.t[n - 1] - log.t[0];
  return r;
}

}  // namespace tiltwing
