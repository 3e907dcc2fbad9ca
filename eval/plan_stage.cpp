// The planning stage shared by `tiltwing plan`, `tiltwing run` and the batch: Algorithm 1 with
// progress on stderr, and the `planner` object of summary.json.
#include "eval/plan_stage.h"

#include <cmath>
#include <iostream>

#include "eval/summary.h"

namespace tiltwing {

namespace {
constexpr double kDeg = 180.0 / M_PI;
}

PlanResult runPlanStage(const Scenario& sc, const AircraftParams& params) {
  const Path path(sc.path);
  // with a refinement after it, Algorithm 1's warnings concern the refinement's starting point only
  const bool refining = sc.planner.refine.enabled;
  try {
    return planTransition(params, path, sc.boundary, sc.planner, [refining](const std::string& line) {
      const std::string w = "warning: ";
      if (refining && line.compare(0, w.size(), w) == 0) {
        std::cerr << "[plan] note (Algorithm 1, the refinement's start): " << line.substr(w.size()) << std::endl;
      } else {
        std::cerr << "[plan] " << line << std::endl;
      }
    });
  } catch (const PlannerInputError& e) {
    throw PlannerInputError(sc.file + ": " + e.what());  // the checks against the aircraft name no file
  }
}

nlohmann::json plannerSummary(const PlanResult& r, const Scenario& sc) {
  nlohmann::json j;
  j["status"] = toString(r.status);
  if (!r.diagnosis.empty()) j["diagnosis"] = r.diagnosis;
  j["p1_status"] = toString(r.p1_status);
  j["p1_solver"] = r.p1_solver;
  j["p1_objective"] = jsonNumber(r.p1_objective);
  j["p1_energy_term"] = jsonNumber(r.p1_energy);
  j["p1_time_term_s"] = jsonNumber(r.p1_time);
  j["time_weight"] = sc.planner.p1.time_weight;
  nlohmann::json its = nlohmann::json::array();
  for (const auto& it : r.iterations) {
    its.push_back({{"outer", it.outer},
                   {"inner", it.inner},
                   {"objective", jsonNumber(it.objective)},
                   {"tube_width_max_deg", jsonNumber(it.tube_width_max_deg)},
                   {"gamma_dev_max_deg", jsonNumber(it.gamma_dev_max_deg)},
                   {"time_s", jsonNumber(it.time_s)},
                   {"status", toString(it.status)},
                   {"solver_iterations", it.solver_iterations}});
  }
  j["iterations"] = its;
  j["outer_iterations"] = r.outer_iterations;
  j["time_s"] = {{"p1", jsonNumber(r.time_p1)},
                 {"dc", jsonNumber(r.time_dc)},
                 {"p2", jsonNumber(r.time_p2)},
                 {"total", jsonNumber(r.time_total)}};
  j["alt_drop_m"] = jsonNumber(r.alt_drop);
  j["alt_gain_m"] = jsonNumber(r.alt_gain);
  j["max_alpha_e_deg"] = jsonNumber(r.max_alpha_e * kDeg);
  j["max_thrust_N"] = jsonNumber(r.max_thrust);
  j["duration_s"] = jsonNumber(r.duration);
  j["final_tube_width_deg"] = jsonNumber(r.final_tube_width * kDeg);
  j["max_gamma_dev_deg"] = jsonNumber(r.max_gamma_dev * kDeg);
  j["tube_excursion_deg"] = jsonNumber(r.tube_excursion * kDeg);
  j["mesh"] = {{"uniform_points", r.uniform_points},
               {"points", r.mesh_points},
               {"min_step_m", jsonNumber(r.min_step)},
               {"worst_step_gain", jsonNumber(r.worst_step_gain)}};
  j["dc"] = {{"nodes", r.dc_report.nodes},
             {"fit_max_N", jsonNumber(r.dc_report.fit_max)},
             {"fit_rms_max_N", jsonNumber(r.dc_report.fit_rms_max)},
             {"inflation_max", jsonNumber(r.dc_report.inflation_max)},
             {"min_g2", jsonNumber(r.dc_report.min_g2)},
             {"min_h2", jsonNumber(r.dc_report.min_h2)},
             {"convex", r.dc_report.convex}};
  auto residuals = [](const DynamicsResiduals& d) {
    return nlohmann::json{{"accel_rms_g", jsonNumber(d.accel_rms_g)},   {"accel_max_g", jsonNumber(d.accel_max_g)},
                          {"normal_rms_g", jsonNumber(d.normal_rms_g)}, {"normal_max_g", jsonNumber(d.normal_max_g)},
                          {"torque_rms", jsonNumber(d.torque_rms)},     {"torque_max", jsonNumber(d.torque_max)}};
  };
  // residuals of (1), (2) in g and of (3) in M_bar, of the plan written (trapezoidal rule, torque held per step)
  j["residuals"] = residuals(r.residuals);
  nlohmann::json stages;
  stages["algorithm1"] = {{"status", toString(r.algorithm1_status)},
                          {"alt_gain_m", jsonNumber(r.algorithm1_alt_gain)},
                          {"alt_drop_m", jsonNumber(r.algorithm1_alt_drop)},
                          {"residuals", residuals(r.algorithm1_residuals)}};
  if (!r.algorithm1_diagnosis.empty()) stages["algorithm1"]["diagnosis"] = r.algorithm1_diagnosis;
  if (sc.planner.refine.enabled) {
    const RefineResult& f = r.refinement;
    nlohmann::json rj = {{"status", usable(r.algorithm1_status) ? toString(f.status) : "not_run"},
                         {"objective", jsonNumber(f.objective)},
                         {"objective_over_p1", jsonNumber(r.p1_objective > 0 ? f.objective / r.p1_objective : 0)},
                         {"cost", jsonNumber(f.cost)},
                         {"energy_term", jsonNumber(f.energy_term)},
                         {"time_term_s", jsonNumber(f.duration)},
                         {"path_term", jsonNumber(f.path_term)},
                         {"regularisation", jsonNumber(f.regularisation)},
                         {"max_path_dev_m", jsonNumber(f.max_path_dev)},
                         {"max_torque_Nm", jsonNumber(f.max_torque)},
                         {"torque_at_bound_share", jsonNumber(f.torque_saturation)},
                         {"ipopt_iterations", f.iterations},
                         {"time_s", jsonNumber(f.time_s)},
                         {"input_margin", sc.planner.refine.input_margin},
                         {"alpha_e_margin_deg", sc.planner.refine.alpha_e_margin * kDeg},
                         {"gamma_max_deg", sc.planner.refine.gamma_max * kDeg},
                         {"path_band_m", sc.planner.refine.path_band_m}};
    if (!f.diagnosis.empty()) rj["diagnosis"] = f.diagnosis;
    stages["refinement"] = rj;
  }
  j["stages"] = stages;
  // a refined plan has no tube of its own: its gamma_lo/gamma_hi columns equal gamma
  j["tube_columns"] = r.refined ? "zero width: gamma itself (refined plan); final_tube_width_deg is Algorithm 1's"
                                : "Algorithm 1's tight tube";
  if (r.plan.size() > 0) {
    const size_t n = r.plan.size() - 1;
    j["final"] = {{"V_mps", jsonNumber(r.plan.v[n])},
                  {"iw_deg", jsonNumber(r.plan.iw[n] * kDeg)},
                  {"gamma_deg", jsonNumber(r.plan.gamma[n] * kDeg)},
                  {"x_m", jsonNumber(r.plan.x[n])},
                  {"alt_m", jsonNumber(r.plan.alt[n])}};
  }
  return j;
}

std::string planFailureMessage(const PlanResult& r, const Scenario& sc) {
  std::string m = sc.file + ": planning failed (" + std::string(toString(r.status)) + ")";
  if (!r.diagnosis.empty()) m += ": " + r.diagnosis;
  return m;
}

}  // namespace tiltwing
