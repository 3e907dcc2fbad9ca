#include "eval/batch_stage.h"

#include <filesystem>
#include <iostream>
#include <set>

#include "eval/plan_stage.h"
#include "eval/sim_stage.h"
#include "eval/summary.h"
#include "planner/plan_csv.h"

namespace tiltwing {

std::optional<NominalPlan> nominalPlan(const Scenario& sc, const AircraftParams& params, const std::string& plan_file) {
  NominalPlan p;
  if (!plan_file.empty()) {
    p.plan = readPlanCsv(plan_file);
    checkPlanMatchesScenario(p.plan, sc, plan_file);
    p.source = plan_file;
    // `tiltwing plan` writes summary.json beside plan.csv: its planner object, if it is there
    const std::filesystem::path dir = std::filesystem::path(plan_file).parent_path();
    const nlohmann::json s = readSummary(dir.empty() ? "." : dir.string());
    if (s.contains("planner")) p.planner = s["planner"];
    return p;
  }
  const PlanResult r = runPlanStage(sc, params);
  if (!usable(r.status)) {
    std::cerr << "error: " << planFailureMessage(r, sc) << "\n";
    return std::nullopt;
  }
  p.plan = r.plan;
  p.planner = plannerSummary(r, sc);
  p.source = "planned";
  return p;
}

std::vector<ControllerType> batchControllers(const Scenario& sc, const std::vector<ControllerType>& cli) {
  if (!cli.empty()) return cli;
  if (!sc.batch.controllers.empty()) return sc.batch.controllers;
  return {sc.controller.type};
}

std::unique_ptr<TrackingDesign> designController(const mjModel* nominal, const AircraftParams& params,
                                                 const Plan& plan, const Scenario& sc, const ControllerSettings& c) {
  checkSimulationSize(sc, plan, c, nominal->opt.timestep);  // every sample flies as long as the plan
  try {
    return std::make_unique<TrackingDesign>(nominal, params, plan, sc.sim, c);
  } catch (const SimInputError& e) {
    throw ScenarioError(sc.file + ": simulator settings: " + e.what());
  }
}

std::vector<BatchSample> drawSamples(const Scenario& sc, uint64_t seed, long first, long count) {
  std::vector<BatchSample> s;
  s.reserve(static_cast<size_t>(count));
  for (long i = 0; i < count; ++i) s.push_back(drawSample(sc.batch, sc.wind, seed, first + i));
  return s;
}

}  // namespace tiltwing
