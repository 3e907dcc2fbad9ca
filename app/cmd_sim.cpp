// tiltwing sim SCENARIO [--plan DIR/plan.csv] [--out DIR] [--controller NAME] [--wait]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/output_paths.h"
#include "eval/sim_stage.h"
#include "eval/summary.h"
#include "common/atomic_file.h"
#include "common/output_lock.h"
#include "planner/path.h"
#include "planner/plan_csv.h"
#include "sim/aircraft_loader.h"
#include "sim/controller_registry.h"

namespace tiltwing {

namespace {

namespace fs = std::filesystem;

bool sameBytes(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::file_size(a, ec) != fs::file_size(b, ec) || ec) return false;
  std::ifstream x(a, std::ios::binary), y(b, std::ios::binary);
  return std::equal(std::istreambuf_iterator<char>(x), std::istreambuf_iterator<char>(),
                    std::istreambuf_iterator<char>(y));
}

bool samePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

int runSim(const CliArgs& cli) {
  const Scenario sc = loadScenario(cli.positional()[0]);
  const std::string out = cli.value("--out", sc.output.dir);
  const std::string option = cli.has("--out") ? "--out" : "output.dir";
  checkOutputFolder(out, option);
  const std::string folder_plan = (fs::path(out) / "plan.csv").string();
  const std::string plan_name = cli.value("--plan", folder_plan);
  if (plan_name.empty()) throw UsageError("option --plan needs a file name, got an empty string");
  // the usual slip is flying before planning: say how to make the plan
  std::error_code exists_ec;
  const bool plan_exists = fs::exists(plan_name, exists_ec);
  if (exists_ec) throw UsageError(plan_name + ": cannot read the plan file: " + exists_ec.message());
  if (!plan_exists) {
    throw UsageError(plan_name + ": no plan to fly; make one with `tiltwing plan " + sc.file + " --out " +
                     (fs::path(plan_name).parent_path().empty() ? std::string(".") : fs::path(plan_name).parent_path().string()) +
                     "`, or give --plan FILE (or run `tiltwing run " + sc.file + "` to plan, fly and render)");
  }
  ControllerSettings controller = sc.controller;
  if (cli.has("--controller")) {
    const std::string name = cli.value("--controller");
    if (!parseControllerType(name, &controller.type)) {
      throw UsageError("unknown controller '" + name + "' (expected one of: " + controllerNames() + ")");
    }
  }
  // a plugin is a library the scenario names; the option alone cannot give one
  if (controller.type.name == "plugin" && controller.library.empty()) {
    throw UsageError("--controller plugin needs a library: give the scenario 'controller: {type: plugin, library: ...}'");
  }
  // sim.csv and summary.json are written; the earlier run's video and figures, which show another
  // flight, are removed
  std::vector<NamedPath> inputs = scenarioInputs(sc.file, sc.includes, sc.aircraft);
  inputs.push_back({plan_name, "--plan"});
  std::vector<NamedPath> outputs;
  std::vector<std::string> stale;
  for (const std::string& f : runFolderFiles()) {
    if (f == "plan.csv") continue;
    outputs.push_back({(fs::path(out) / f).string(), "the simulation's output " + f});
    if (f != "sim.csv" && f != "summary.json") stale.push_back(f);
  }
  refuseCollisions(inputs, outputs);
  // sim.csv beside a plan.csv it did not fly would mix two runs in one folder
  std::error_code ec;
  const bool own_plan = samePath(plan_name, folder_plan);
  if (!own_plan && fs::exists(folder_plan, ec) && !sameBytes(plan_name, folder_plan)) {
    throw UsageError(option + " " + out + " holds plan.csv of another run, not the plan flown (--plan " + plan_name +
                     "): sim.csv beside it would mix two runs; choose another " + option + " or remove that plan.csv");
  }
  const Plan plan = readPlanCsv(plan_name);
  checkPlanMatchesScenario(plan, sc, plan_name);
  const SimResult r = runSimStage(sc, plan, controller);
  if (r.status != SimStatus::Ok) {
    std::cerr << "error: " << sc.file << ": simulation failed (" << toString(r.status) << "): " << r.message
              << "\nno output written\n";
    return kExitSimFailed;
  }
  // created and locked only now: a failed simulation leaves no folder behind
  ensureOutputDir(out);
  const OutputLock lock(out, cli.has("--wait"));
  // the folder's planner object describes the plan flown only if it is this scenario's plan.csv there
  const nlohmann::json earlier = readSummary(out);
  const bool same_scenario = earlier.contains("scenario_file") && earlier["scenario_file"].is_string() &&
                             samePath(earlier["scenario_file"].get<std::string>(), sc.file);
  const bool folder_plan_flown = own_plan || (fs::exists(folder_plan, ec) && sameBytes(plan_name, folder_plan));
  writeSimOutputs(out, r, sc, plan_name, same_scenario && folder_plan_flown);
  removeStaleOutputs(out, stale);
  std::cerr << "[sim] wrote " << out << "/sim.csv (" << r.log.size() << " rows) and the tracking object of "
            << out << "/summary.json\n";
  return kExitOk;
}

}  // namespace tiltwing
