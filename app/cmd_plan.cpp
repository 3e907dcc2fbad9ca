// tiltwing plan SCENARIO [--out DIR] [--wait]
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/output_paths.h"
#include "eval/plan_stage.h"
#include "eval/summary.h"
#include "common/atomic_file.h"
#include "common/output_lock.h"
#include "planner/plan_csv.h"
#include "sim/aircraft_loader.h"

namespace tiltwing {

int runPlan(const CliArgs& cli) {
  const Scenario sc = loadScenario(cli.positional()[0]);
  const std::string out = cli.value("--out", sc.output.dir);
  // the outputs, and the earlier run's files that a new plan makes stale, checked before planning
  std::vector<NamedPath> outputs;
  std::vector<std::string> stale;
  for (const std::string& f : runFolderFiles()) {
    outputs.push_back({(std::filesystem::path(out) / f).string(), "the plan's output " + f});
    if (f != "plan.csv" && f != "summary.json") stale.push_back(f);
  }
  refuseCollisions(scenarioInputs(sc.file, sc.includes, sc.aircraft), outputs);
  checkOutputFolder(out, cli.has("--out") ? "--out" : "output.dir");
  const AircraftParams params = loadAircraftParams(sc.aircraft);
  const PlanResult r = runPlanStage(sc, params);
  if (!usable(r.status)) {
    std::cerr << "error: " << planFailureMessage(r, sc) << "\n";
    return kExitPlanFailed;
  }
  // created and locked only now: a failed plan leaves no folder behind
  ensureOutputDir(out);
  const OutputLock lock(out, cli.has("--wait"));
  nlohmann::json summary = nlohmann::json::object();
  summary["scenario"] = sc.name;
  summary["scenario_file"] = sc.file;
  summary["planner"] = plannerSummary(r, sc);
  // both files appear together or not at all
  writePlanCsv(r.plan, out + "/plan.csv");
  try {
    writeSummary(out, summary);
  } catch (...) {
    std::remove((out + "/plan.csv").c_str());
    throw;
  }
  // an earlier run's simulation, video and figures flew another plan: once the new plan is in place
  removeStaleOutputs(out, stale);
  std::cerr << "[plan] wrote " << out << "/plan.csv (" << r.plan.size() << " points) and summary.json\n";
  return kExitOk;
}

}  // namespace tiltwing
