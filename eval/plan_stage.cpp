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
  try {
    return planTransition(params, path, sc.boundary, sc.planner,
                          [](const std::string& line) { std::cerr << "[plan] " << line << std::endl; });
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
