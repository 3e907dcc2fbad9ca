#include "eval/batch_metrics.h"

#include <algorithm>
#include <cmath>

namespace tiltwing {

const std::vector<BatchMetric>& batchMetrics() {
  // clang-format off
  static const std::vector<BatchMetric> list = {
      {"max_alt_dev_m", [](const SampleRun& r) { return r.metrics.max_alt_dev_m; }, true, "max |alt - alt_ref| [m]", 1},
      {"rms_alt_dev_m", [](const SampleRun& r) { return r.metrics.rms_alt_dev_m; }, false, "RMS alt dev [m]", 1},
      {"rms_path_dev_m", [](const SampleRun& r) { return r.metrics.rms_path_dev_m; }, true, "RMS path dev [m]", 1},
      {"max_path_dev_m", [](const SampleRun& r) { return r.metrics.max_path_dev_m; }, false, "max path dev [m]", 1},
      {"max_speed_err_mps", [](const SampleRun& r) { return r.metrics.max_speed_err_mps; }, true, "max |V - V_ref| [m/s]", 1},
      {"max_ground_speed_err_mps", [](const SampleRun& r) { return r.metrics.max_ground_speed_err_mps; }, true, "max |V_g - V_ref| [m/s]", 1},
      {"max_alpha_e_deg", [](const SampleRun& r) { return r.metrics.max_alpha_e_deg; }, false, "max |alpha_e| [deg]", 1},
      {"max_loaded_alpha_e_deg", [](const SampleRun& r) { return r.metrics.max_loaded_alpha_e_deg; }, true, "max |alpha_e|, q_e above threshold [deg]", 1},
      {"low_q_fraction", [](const SampleRun& r) { return r.metrics.low_q_fraction; }, false, "rows below the q_e threshold", 1},
      {"max_theta_deg", [](const SampleRun& r) { return r.metrics.max_theta_deg; }, false, "max |theta| [deg]", 1},
      {"max_iw_err_deg", [](const SampleRun& r) { return r.metrics.max_iw_err_deg; }, false, "max i_w error [deg]", 1},
      {"tube_exit_fraction", [](const SampleRun& r) { return r.metrics.tube_exit_fraction; }, false, "tube exit fraction", 1},
      {"max_tube_excursion_deg", [](const SampleRun& r) { return r.tube.max_air_deg; }, true, "max gamma outside tube (air) [deg]", 1},
      {"max_ground_tube_excursion_deg", [](const SampleRun& r) { return r.tube.max_ground_deg; }, true, "max gamma outside tube (ground) [deg]", 1},
      {"saturation_fraction", [](const SampleRun& r) { return r.metrics.saturation_fraction; }, true, "saturated tick fraction", 1},
      {"thrust_saturation_fraction", [](const SampleRun& r) { return r.metrics.thrust_saturation_fraction; }, false, "thrust saturated", 1},
      {"torque_saturation_fraction", [](const SampleRun& r) { return r.metrics.torque_saturation_fraction; }, false, "torque saturated", 1},
      {"energy_J", [](const SampleRun& r) { return r.metrics.energy_J; }, true, "energy [MJ]", 1e-6},
      {"final_speed_err_mps", [](const SampleRun& r) { return r.metrics.final_speed_err_mps; }, false, "final V - V_f [m/s]", 1},
      {"final_ground_speed_err_mps", [](const SampleRun& r) { return r.metrics.final_ground_speed_err_mps; }, true, "final mean V_g - V_f [m/s]", 1},
      {"final_alt_dev_m", [](const SampleRun& r) { return r.metrics.final_alt_dev_m; }, false, "final alt dev [m]", 1},
      {"duration_s", [](const SampleRun& r) { return r.metrics.duration_s; }, false, "simulated time [s]", 1},
      {"mpc_solve_mean_ms", [](const SampleRun& r) { return r.metrics.mpc_solve_mean_ms; }, false, "mpc solve mean [ms]", 1},
      {"mpc_solve_p99_ms", [](const SampleRun& r) { return r.metrics.mpc_solve_p99_ms; }, false, "mpc solve p99 [ms]", 1},
      {"mpc_solve_max_ms", [](const SampleRun& r) { return r.metrics.mpc_solve_max_ms; }, false, "mpc solve max [ms]", 1},
      {"mpc_fallbacks", [](const SampleRun& r) { return double(r.metrics.mpc_fallbacks); }, false, "mpc fallbacks", 1},
      {"mpc_active_fraction", [](const SampleRun& r) { return r.metrics.mpc_active_fraction; }, false, "mpc solves with a limit active", 1},
  };
  // clang-format on
  return list;
}

const BatchMetric* findBatchMetric(const std::string& name) {
  for (const BatchMetric& m : batchMetrics()) {
    if (name == m.name) return &m;
  }
  return nullptr;
}

double quantileSorted(const std::vector<double>& v, double q) {
  if (v.empty()) return NAN;
  const double h = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

MetricStats metricStats(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double x) { return !std::isfinite(x); }), values.end());
  MetricStats s;
  s.n = static_cast<long>(values.size());
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (double x : values) sum += x;
  s.mean = sum / static_cast<double>(values.size());
  s.p95 = quantileSorted(values, 0.95);
  s.max = values.back();
  s.min = values.front();
  return s;
}

}  // namespace tiltwing
