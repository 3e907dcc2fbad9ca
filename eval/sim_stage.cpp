// The simulation stage shared by `tiltwing sim`, `tiltwing run` and the batch: the plan-scenario
// consistency check, the size guard, the flight, and the `tracking` object of summary.json.
#include "eval/sim_stage.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "eval/summary.h"
#include "common/atomic_file.h"
#include "common/format.h"
#include "planner/path.h"
#include "planner/plan_csv.h"
#include "sim/aircraft_loader.h"

namespace tiltwing {

namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string num(double v) { return strprintf("%.6g", v); }

void requireClose(double plan_value, double scenario_value, double tol, const std::string& what,
                  const std::string& key, const Scenario& sc, const std::string& plan_name) {
  if (!(std::abs(plan_value - scenario_value) <= tol)) {
    throw PlanFileError(plan_name + ": the plan does not match scenario " + sc.file + ": its " + what + " is " +
                        num(plan_value) + " but the scenario's " + key + " is " + num(scenario_value));
  }
}

// a column of the plan within [lo, hi]; the row is named as plan.csv's line (header = line 1)
void requireWithin(const std::vector<double>& col, double scale, double lo, double hi, const char* column,
                   const char* limit, const std::string& plan_name) {
  for (size_t k = 0; k < col.size(); ++k) {
    const double v = col[k] * scale;
    if (!(v >= lo && v <= hi)) {
      throw PlanFileError(plan_name + ":" + std::to_string(k + 2) + ": column '" + column + "' = " + num(v) +
                          " is far outside the aircraft's " + limit + " [" + num(lo) + ", " + num(hi) +
                          "]: this plan is not for this aircraft");
    }
  }
}

}  // namespace

void checkPlanMatchesScenario(const Plan& plan, const Scenario& sc, const std::string& plan_name) {
  const size_t n = plan.size();
  const BoundaryConditions& b = sc.boundary;
  requireClose(plan.v[0], b.v0, 0.01 + 1e-3 * b.v0, "first speed V [m/s]", "boundary.V0_mps", sc, plan_name);
  requireClose(plan.v[n - 1], b.vf, 0.01 + 1e-3 * b.vf, "last speed V [m/s]", "boundary.Vf_mps", sc, plan_name);
  requireClose(plan.iw[0] * kDeg, b.iw0 * kDeg, 0.1, "first tiltwing angle [deg]", "boundary.iw0_deg", sc, plan_name);
  const double length = Path(sc.path).length();
  requireClose(plan.s[n - 1] - plan.s[0], length, 0.5 + 1e-3 * length, "path length [m]", "path", sc, plan_name);
  // inputs and states far beyond the model's limits (here 1.5x) make no simulation worth running: MuJoCo
  // clamps the inputs, and values like T = 1e300 overflow the plan's consistency residuals
  const AircraftParams p = loadAircraftParams(sc.aircraft);
  constexpr double kSlack = 1.5;
  requireWithin(plan.v, 1, 0, kSlack * p.speed_max, "V_mps", "speed range (limit_speed_max)", plan_name);
  requireWithin(plan.thrust, 1, 0, kSlack * p.thrust_max, "T_N", "thrust range (limit_thrust_max)", plan_name);
  requireWithin(plan.torque, 1, kSlack * p.torque_min, kSlack * p.torque_max, "M_Nm", "torque range (limit_torque)",
                plan_name);
  requireWithin(plan.iw, kDeg, -180, 180, "iw_deg", "angle range", plan_name);
  requireWithin(plan.gamma, kDeg, -180, 180, "gamma_deg", "angle range", plan_name);
}

void checkSimulationSize(const Scenario& sc, const Plan& plan, const ControllerSettings& controller,
                         double model_timestep_s) {
  // the log, the controller's linearisations and gains are held in memory, and the steps take time:
  // a plan's t_s of 1e12 once ended in std::bad_alloc (exit 10)
  constexpr double kMaxFlightS = 3600, kMaxLogRows = 2e6, kMaxTicks = 4e5, kMaxSteps = 5e7;
  const double flight = plan.t.back() - plan.t.front() + sc.sim.extra_time_s;
  const std::string lasts = "the plan lasts " + num(plan.t.back() - plan.t.front()) + " s (plus " +
                            num(sc.sim.extra_time_s) + " s of sim.extra_time_s)";
  if (!(flight <= kMaxFlightS)) {
    throw ScenarioError(sc.file + ": " + lasts + ": more than the simulator's limit of " + num(kMaxFlightS) +
                        " s of flight");
  }
  const double dt = sc.sim.timestep_s > 0 ? sc.sim.timestep_s : model_timestep_s;
  if (flight * sc.sim.log_hz > kMaxLogRows) {
    throw ScenarioError(sc.file + ": " + lasts + ": at sim.log_hz = " + num(sc.sim.log_hz) + " sim.csv would have " +
                        num(flight * sc.sim.log_hz) + " rows, more than " + num(kMaxLogRows));
  }
  if (flight * controller.rate_hz > kMaxTicks) {
    throw ScenarioError(sc.file + ": " + lasts + ": at controller.rate_hz = " + num(controller.rate_hz) +
                        " that is " + num(flight * controller.rate_hz) + " control ticks, more than " +
                        num(kMaxTicks));
  }
  if (dt > 0 && flight / dt > kMaxSteps) {
    throw ScenarioError(sc.file + ": " + lasts + ": at a physics step of " + num(dt) + " s that is " +
                        num(flight / dt) + " steps, more than " + num(kMaxSteps));
  }
}

SimResult runSimStage(const Scenario& sc, const Plan& plan, const ControllerSettings& controller) {
  const UniqueMjModel model = loadModel(sc.aircraft);
  checkSimulationSize(sc, plan, controller, model->opt.timestep);
  const AircraftParams params = readAircraftParams(model.get(), sc.aircraft);
  SimResult r;
  try {
    r = simulate(model.get(), params, plan, sc.sim, sc.wind, controller);
  } catch (const SimInputError& e) {
    throw ScenarioError(sc.file + ": simulator settings: " + e.what());
  }
  const TrackingMetrics& m = r.metrics;
  char line[400];
  std::snprintf(line, sizeof(line),
                "[sim] %s, %s: %s after %.2f s simulated (%ld steps, %.0f steps/s, %.0fx real time, design %.2f s)",
                toString(controller.type), describeWind(sc.wind).c_str(), toString(r.status), m.duration_s, m.steps,
                m.steps_per_s, m.real_time_factor, m.design_s);
  std::cerr << line << "\n";
  if (r.status == SimStatus::Ok) {
    std::snprintf(line, sizeof(line),
                  "[sim] max alt dev %.3f m, rms path dev %.3f m, max speed err %.3f m/s, final speed err %.3f m/s, "
                  "max alpha_e %.1f deg, saturated %.1f%%",
                  m.max_alt_dev_m, m.rms_path_dev_m, m.max_speed_err_mps, m.final_speed_err_mps, m.max_alpha_e_deg,
                  100 * m.saturation_fraction);
    std::cerr << line << "\n";
  }
  if (m.mpc_solves > 0) {
    std::snprintf(line, sizeof(line),
                  "[sim] mpc: %ld solves, %.2f ms mean, %.2f ms p99, %.2f ms max, %.1f iterations, %ld fallbacks, "
                  "limits active in %.1f%%",
                  m.mpc_solves, m.mpc_solve_mean_ms, m.mpc_solve_p99_ms, m.mpc_solve_max_ms, m.mpc_iterations_mean,
                  m.mpc_fallbacks, 100 * m.mpc_active_fraction);
    std::cerr << line << "\n";
  }
  // a plan that violates (1)-(2) cannot be tracked closely by any controller: say so
  if (m.plan_vdot_residual_rms_g > 0.02 || m.plan_normal_residual_rms_g > 0.02) {
    std::snprintf(line, sizeof(line),
                  "[sim] note: the plan itself violates the equations of motion: RMS residual %.3f g in (1) "
                  "(speed), %.3f g in (2) (flight-path angle); its inputs cannot fly its states exactly",
                  m.plan_vdot_residual_rms_g, m.plan_normal_residual_rms_g);
    std::cerr << line << "\n";
  }
  return r;
}

nlohmann::json trackingSummary(const SimResult& r, const Scenario& sc, const std::string& plan_name) {
  const TrackingMetrics& m = r.metrics;
  nlohmann::json j;
  j["controller"] = m.controller;
  j["status"] = toString(r.status);
  j["plan"] = plan_name;
  j["wind"] = describeWind(sc.wind);
  j["max_alt_dev_m"] = jsonNumber(m.max_alt_dev_m);
  j["rms_alt_dev_m"] = jsonNumber(m.rms_alt_dev_m);
  j["rms_path_dev_m"] = jsonNumber(m.rms_path_dev_m);
  j["max_path_dev_m"] = jsonNumber(m.max_path_dev_m);
  j["max_speed_err_mps"] = jsonNumber(m.max_speed_err_mps);
  j["max_ground_speed_err_mps"] = jsonNumber(m.max_ground_speed_err_mps);
  j["max_alpha_e_deg"] = jsonNumber(m.max_alpha_e_deg);
  j["max_loaded_alpha_e_deg"] = jsonNumber(m.max_loaded_alpha_e_deg);
  j["low_q_fraction"] = jsonNumber(m.low_q_fraction);
  j["max_theta_deg"] = jsonNumber(m.max_theta_deg);
  j["max_iw_err_deg"] = jsonNumber(m.max_iw_err_deg);
  j["tube_exit_fraction"] = jsonNumber(m.tube_exit_fraction);
  j["saturation_fraction"] = jsonNumber(m.saturation_fraction);
  j["thrust_saturation_fraction"] = jsonNumber(m.thrust_saturation_fraction);
  j["torque_saturation_fraction"] = jsonNumber(m.torque_saturation_fraction);
  j["energy_J"] = jsonNumber(m.energy_J);
  j["final_speed_err_mps"] = jsonNumber(m.final_speed_err_mps);
  j["final_ground_speed_err_mps"] = jsonNumber(m.final_ground_speed_err_mps);
  j["final_alt_dev_m"] = jsonNumber(m.final_alt_dev_m);
  j["duration_s"] = jsonNumber(m.duration_s);
  j["steps"] = m.steps;
  j["steps_per_s"] = jsonNumber(m.steps_per_s);
  j["real_time_factor"] = jsonNumber(m.real_time_factor);
  j["design_s"] = jsonNumber(m.design_s);
  if (m.mpc_solves > 0) {  // the mpc's solver figures (sim/tracking_metrics.h)
    j["mpc_solves"] = m.mpc_solves;
    j["mpc_solve_mean_ms"] = jsonNumber(m.mpc_solve_mean_ms);
    j["mpc_solve_p99_ms"] = jsonNumber(m.mpc_solve_p99_ms);
    j["mpc_solve_max_ms"] = jsonNumber(m.mpc_solve_max_ms);
    j["mpc_iterations_mean"] = jsonNumber(m.mpc_iterations_mean);
    j["mpc_fallbacks"] = m.mpc_fallbacks;
    j["mpc_active_fraction"] = jsonNumber(m.mpc_active_fraction);
  }
  j["plan_vdot_residual_rms_g"] = jsonNumber(m.plan_vdot_residual_rms_g);
  j["plan_normal_residual_rms_g"] = jsonNumber(m.plan_normal_residual_rms_g);
  j["control_hz"] = jsonNumber(sc.controller.rate_hz);
  j["log_hz"] = jsonNumber(sc.sim.log_hz);
  j["alpha_e_min_dynamic_pressure_pa"] = jsonNumber(sc.sim.metrics.alpha_e_min_q_pa);
  j["final_speed_window_s"] = jsonNumber(sc.sim.metrics.final_speed_window_s);
  return j;
}

void writeSimOutputs(const std::string& dir, const SimResult& r, const Scenario& sc, const std::string& plan_name,
                     bool keep_planner) {
  ensureOutputDir(dir);
  const nlohmann::json earlier = readSummary(dir);
  nlohmann::json summary = nlohmann::json::object();
  summary["scenario"] = sc.name;
  summary["scenario_file"] = sc.file;
  if (keep_planner && earlier.contains("planner")) summary["planner"] = earlier["planner"];
  summary["tracking"] = trackingSummary(r, sc, plan_name);
  const std::string csv = dir + "/sim.csv";
  // sim.csv goes to a temporary name first; both land only if summary.json is written too
  const std::string tmp = dir + "/.sim.csv.pending";
  try {
    writeSimCsv(r.log, tmp);
  } catch (const std::exception& e) {
    std::remove(tmp.c_str());
    throw OutputError(csv + ": " + e.what());
  }
  try {
    writeSummary(dir, summary);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  commitRename(tmp, csv);
}

}  // namespace tiltwing
