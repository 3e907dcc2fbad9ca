#include "app/batch_stage.h"

#include <filesystem>
#include <iostream>
#include <set>

#include "app/cli.h"
#include "app/plan_stage.h"
#include "app/sim_stage.h"
#include "app/summary.h"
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

std::vector<ControllerType> parseControllerList(const std::string& list, const std::string& option) {
  std::vector<ControllerType> out;
  std::set<std::string> seen;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    ControllerType t;
    if (!parseControllerType(name, &t)) {
      throw UsageError("option " + option + ": unknown controller '" + name + "' (expected a comma-separated list of: "
                       "open_loop, tvlqr)");
    }
    if (!seen.insert(name).second) throw UsageError("option " + option + ": controller '" + name + "' given twice");
    out.push_back(t);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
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
