// tiltwing plan SCENARIO [--out DIR]
#include <cstdio>
#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "eval/plan_stage.h"
#include "eval/summary.h"
#include "common/atomic_file.h"
#include "planner/plan_csv.h"
#include "sim/aircraft_loader.h"

namespace tiltwing {

int runPlan(const CliArgs& cli) {
  const Scenario sc = loadScenario(cli.positional()[0]);
  const std::string out = cli.value("--out", sc.output.dir);
  const AircraftParams params = loadAircraftParams(sc.aircraft);
  const PlanResult r = runPlanStage(sc, params);
  if (!usable(r.status)) {
    std::cerr << "error: " << planFailureMessage(r, sc) << "\n";
    return kExitPlanFailed;
  }
  ensureOutputDir(out);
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
  std::cerr << "[plan] wrote " << out << "/plan.csv (" << r.plan.size() << " points) and summary.json\n";
  return kExitOk;
}

}  // namespace tiltwing
