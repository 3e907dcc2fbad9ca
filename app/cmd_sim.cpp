// tiltwing sim SCENARIO [--plan DIR/plan.csv] [--out DIR] [--controller NAME]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "eval/sim_stage.h"
#include "eval/summary.h"
#include "common/atomic_file.h"
#include "planner/path.h"
#include "planner/plan_csv.h"
#include "sim/aircraft_loader.h"
#include "sim/controller_registry.h"

namespace tiltwing {

int runSim(const CliArgs& cli) {
  const Scenario sc = loadScenario(cli.positional()[0]);
  const std::string out = cli.value("--out", sc.output.dir);
  const std::string plan_name = cli.value("--plan", out + "/plan.csv");
  ControllerSettings controller = sc.controller;
  if (cli.has("--controller")) {
    const std::string name = cli.value("--controller");
    if (!parseControllerType(name, &controller.type)) {
      throw UsageError("unknown controller '" + name + "' (expected one of: " + controllerNames() + ")");
    }
  }
  const Plan plan = readPlanCsv(plan_name);
  checkPlanMatchesScenario(plan, sc, plan_name);
  const SimResult r = runSimStage(sc, plan, controller);
  if (r.status != SimStatus::Ok) {
    std::cerr << "error: " << sc.file << ": simulation failed (" << toString(r.status) << "): " << r.message
              << "\nno output written\n";
    return kExitSimFailed;
  }
  writeSimOutputs(out, r, sc, plan_name);
  std::cerr << "[sim] wrote " << out << "/sim.csv (" << r.log.size() << " rows) and the tracking object of "
            << out << "/summary.json\n";
  return kExitOk;
}

}  // namespace tiltwing
