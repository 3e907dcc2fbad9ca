// `tiltwing sim` end to end: exit codes and messages for bad input (2) and a failed simulation (4),
// no partial output on failure, and sim.csv plus the tracking object on success.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "paper_reference.h"
#include "planner/plan_csv.h"
#include "tests/support/cli_harness.h"

namespace tiltwing {
namespace {

using namespace test;

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

CliResult tiltwing(const std::string& args) {
  // per process: ctest -j runs the cases side by side
  return runTiltwing(args, ::testing::TempDir() + "cli_sim_stderr_" + std::to_string(::getpid()) + ".txt");
}

class CliSim : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir(testScratchPath("cli_sim_"));
    std::filesystem::create_directories(dir_ + "/out");
    // a 5 s hover-trim plan at 0.5 m/s along a 2.5 m level path
    plan_ = ref::trimPlan(0.5, 5, 0.1);
    writePlanCsv(plan_, dir_ + "/plan.csv");
  }
  // a scenario matching the trim plan, with extra YAML appended
  std::string scenario(const std::string& extra = "", double vf = 0.5, double length = 2.5) {
    char buf[600];
    std::snprintf(buf, sizeof(buf),
                  "name: trim\naircraft: %s\npath:\n  type: level\n  length_m: %g\n"
                  "boundary:\n  V0_mps: 0.5\n  Vf_mps: %g\n  iw0_deg: %.9f\n",
                  kModel.c_str(), length, vf, plan_.iw[0] * 180 / M_PI);
    const std::string path = dir_ + "/scenario.yaml";
    std::ofstream(path) << buf << extra;
    return path;
  }
  std::string args(const std::string& sc, const std::string& more = "") {
    return "sim '" + sc + "' --plan '" + dir_ + "/plan.csv' --out '" + dir_ + "/out' " + more;
  }
  std::string dir_;
  Plan plan_;
};

TEST_F(CliSim, SuccessWritesSimCsvAndTracking) {
  // the folder of `tiltwing plan`: its plan.csv, flown, and a summary of the same scenario
  const std::string sc = scenario();
  std::filesystem::copy_file(dir_ + "/plan.csv", dir_ + "/out/plan.csv");
  std::ofstream(dir_ + "/out/summary.json") << R"({"scenario_file": ")" << sc << R"(", "planner": {"status": "solved"}})";
  const CliResult r = tiltwing("sim '" + sc + "' --plan '" + dir_ + "/out/plan.csv' --out '" + dir_ + "/out'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fileExists(dir_ + "/out/sim.csv"));
  std::ifstream in(dir_ + "/out/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["planner"]["status"], "solved");  // the plan stage's object is kept
  const auto& t = j["tracking"];
  for (const char* key : {"controller", "max_alt_dev_m", "rms_path_dev_m", "max_speed_err_mps", "max_alpha_e_deg",
                          "tube_exit_fraction", "saturation_fraction", "energy_J", "final_speed_err_mps",
                          "steps_per_s"}) {
    EXPECT_TRUE(t.contains(key)) << key;
  }
  EXPECT_EQ(t["controller"], "tvlqr");
  EXPECT_LT(t["max_alt_dev_m"].get<double>(), 1e-3);
  EXPECT_GT(t["steps_per_s"].get<double>(), 1000);
}

TEST_F(CliSim, ControllerOptionOverridesTheScenario) {
  const CliResult r = tiltwing(args(scenario("controller:\n  type: tvlqr\n"), "--controller open_loop"));
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(dir_ + "/out/summary.json");
  EXPECT_EQ(nlohmann::json::parse(in)["tracking"]["controller"], "open_loop");
}

TEST_F(CliSim, MpcWritesItsSolverFiguresIntoTracking) {
  const CliResult r = tiltwing(args(scenario("controller:\n  type: tvlqr\n  mpc:\n    horizon_s: 1\n"),
                                    "--controller mpc"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("[sim] mpc: "), std::string::npos) << r.err;
  std::ifstream in(dir_ + "/out/summary.json");
  const nlohmann::json t = nlohmann::json::parse(in)["tracking"];
  EXPECT_EQ(t["controller"], "mpc");
  for (const char* key : {"mpc_solves", "mpc_solve_mean_ms", "mpc_solve_p99_ms", "mpc_solve_max_ms",
                          "mpc_iterations_mean", "mpc_fallbacks", "mpc_active_fraction"}) {
    EXPECT_TRUE(t.contains(key)) << key;
  }
  EXPECT_GT(t["mpc_solves"].get<long>(), 0);
  EXPECT_LE(t["mpc_fallbacks"].get<long>(), t["mpc_solves"].get<long>());
  EXPECT_LE(t["mpc_solve_p99_ms"].get<double>(), t["mpc_solve_max_ms"].get<double>());
}

TEST_F(CliSim, MissingPlanIsBadInput) {
  const CliResult r = tiltwing("sim '" + scenario() + "' --plan '" + dir_ + "/none.csv' --out '" + dir_ + "/out'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("none.csv: no plan to fly; make one with `tiltwing plan "), std::string::npos) << r.err;
  EXPECT_FALSE(fileExists(dir_ + "/out/sim.csv"));
}

TEST_F(CliSim, SimBeforePlanSaysHowToMakeThePlan) {
  const CliResult r = tiltwing("sim '" + scenario() + "' --out '" + dir_ + "/fresh'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("fresh/plan.csv: no plan to fly"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--out " + dir_ + "/fresh`"), std::string::npos) << r.err;
  EXPECT_FALSE(fileExists(dir_ + "/fresh/sim.csv"));
}

TEST_F(CliSim, PlanForAnotherScenarioIsBadInput) {
  CliResult r = tiltwing(args(scenario("", 40)));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("does not match scenario"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("boundary.Vf_mps is 40"), std::string::npos) << r.err;
  r = tiltwing(args(scenario("", 0.5, 500)));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("path length"), std::string::npos) << r.err;
  EXPECT_FALSE(fileExists(dir_ + "/out/sim.csv"));
}

TEST_F(CliSim, UnknownControllerIsBadInput) {
  CliResult r = tiltwing(args(scenario(), "--controller pid"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown controller 'pid'"), std::string::npos) << r.err;
  r = tiltwing(args(scenario("controller:\n  type: nmpc\n")));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scenario.yaml:11: key 'controller.type': unknown value 'nmpc'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("open_loop, tvlqr, plugin, mpc"), std::string::npos) << r.err;
  EXPECT_FALSE(fileExists(dir_ + "/out/sim.csv"));
}

TEST_F(CliSim, UnknownWindModelIsBadInput) {
  const CliResult r = tiltwing(args(scenario("wind:\n  - model: hurricane\n")));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("key 'wind[0].model': unknown value 'hurricane'"), std::string::npos) << r.err;
}

TEST_F(CliSim, UnknownSimKeyIsBadInput) {
  const CliResult r = tiltwing(args(scenario("sim:\n  log_rate: 50\n")));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown key 'sim.log_rate'"), std::string::npos) << r.err;
}

TEST_F(CliSim, FailedSimulationIsExitFourWithoutOutput) {
  // no thrust: the aircraft falls 10 m away from the plan and the divergence guard stops the run
  for (double& t : plan_.thrust) t = 0;
  writePlanCsv(plan_, dir_ + "/plan.csv");
  const CliResult r = tiltwing(args(scenario("sim:\n  max_deviation_m: 1\n")));
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("simulation failed (diverged)"), std::string::npos) << r.err;
  EXPECT_FALSE(fileExists(dir_ + "/out/sim.csv"));
  EXPECT_FALSE(fileExists(dir_ + "/out/summary.json"));
}

}  // namespace
}  // namespace tiltwing
