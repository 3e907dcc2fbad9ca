// `tiltwing plan` end to end: exit codes and messages for bad input (2) and failed planning (3), no
// output left behind on failure, and complete plan.csv + summary.json on success.
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "planner/plan_csv.h"
#include "tests/support/cli_harness.h"

namespace tiltwing {
namespace {

using namespace test;

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

class CliPlan : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir(testScratchPath("cli_plan_")); }
  CliResult run(const std::string& args) { return runTiltwing(args, dir_ + "/stderr.txt"); }
  // a short forward scenario (120 m at up to 20 m/s keeps the run short), with the body editable
  std::string scenario(const std::string& boundary = "  V0_mps: 0.5\n  Vf_mps: 20\n  iw0_deg: 75\n",
                       const std::string& extra = "", const std::string& path = "  type: level\n  length_m: 120\n",
                       const std::string& model = kModel) {
    const std::string file = dir_ + "/scenario.yaml";
    std::ofstream(file) << "name: cli\naircraft: " << model << "\npath:\n" << path << "mesh:\n  steps: 240\n"
                        << "boundary:\n" << boundary << extra;
    return file;
  }
  void expectNoOutput() {
    EXPECT_FALSE(fileExists(dir_ + "/out/plan.csv"));
    EXPECT_FALSE(fileExists(dir_ + "/out/summary.json"));
  }
  std::string dir_;
};

TEST_F(CliPlan, WritesPlanAndSummaryOnSuccess) {
  const CliResult r = run("plan " + scenario() + " --out " + dir_ + "/out");
  ASSERT_EQ(r.code, 0) << r.err;
  // one progress line per stage and per P2 iteration
  EXPECT_NE(r.err.find("P1 ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("P2 outer 1 inner 1"), std::string::npos) << r.err;
  std::ifstream csv(dir_ + "/out/plan.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, kPlanCsvHeader);
  const Plan pl = readPlanCsv(dir_ + "/out/plan.csv");
  EXPECT_NEAR(pl.v.front(), 0.5, 1e-9);
  EXPECT_NEAR(pl.v.back(), 20, 1e-6);
  std::ifstream js(dir_ + "/out/summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  const auto& p = j.at("planner");
  // Algorithm 1 alone: one outer iteration leaves gamma more than epsilon from gamma*, usable but not solved
  EXPECT_EQ(p.at("status"), "inaccurate");
  EXPECT_NE(p.at("diagnosis").get<std::string>().find("outer loop"), std::string::npos);
  EXPECT_EQ(p.at("stages").at("algorithm1").at("status"), "inaccurate");
  EXPECT_FALSE(p.at("stages").contains("refinement"));
  for (const char* key : {"p1_objective", "alt_drop_m", "alt_gain_m", "max_alpha_e_deg", "duration_s"}) {
    EXPECT_TRUE(p.at(key).is_number()) << key;
  }
  for (const char* key : {"p1", "dc", "p2", "total"}) EXPECT_TRUE(p.at("time_s").at(key).is_number()) << key;
  ASSERT_GE(p.at("iterations").size(), 1u);
  for (const char* key : {"outer", "inner", "objective", "tube_width_max_deg", "time_s"}) {
    EXPECT_TRUE(p.at("iterations")[0].contains(key)) << key;
  }
  EXPECT_FALSE(fileExists(dir_ + "/out/plan.csv.tmp." + std::to_string(0)));
}

TEST_F(CliPlan, RefinedPlanIsSolvedAndReportsBothStages) {
  // 120 m to 20 m/s is short for the default margins (the refinement reports that infeasible): none here
  const CliResult r = run("plan " + scenario("  V0_mps: 0.5\n  Vf_mps: 20\n  iw0_deg: 75\n", "refine:\n  enabled: true\n  input_margin: 0\n  alpha_e_margin_deg: 0\n  gamma_max_deg: 30\n"
                                                                                   "  path_band_m: 20\n") +
                          " --out " + dir_ + "/out");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("refinement (full dynamics"), std::string::npos) << r.err;
  // Algorithm 1's outer-loop warning would not apply to the plan written
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  std::ifstream js(dir_ + "/out/summary.json");
  const nlohmann::json p = nlohmann::json::parse(js).at("planner");
  EXPECT_EQ(p.at("status"), "solved");
  EXPECT_EQ(p.at("stages").at("algorithm1").at("status"), "inaccurate");
  EXPECT_EQ(p.at("stages").at("refinement").at("status"), "solved");
  EXPECT_LT(p.at("residuals").at("accel_rms_g").get<double>(), 1e-6);
  EXPECT_LT(p.at("residuals").at("normal_rms_g").get<double>(), 1e-6);
  EXPECT_LT(p.at("residuals").at("torque_rms").get<double>(), 1e-6);
  EXPECT_GT(p.at("stages").at("algorithm1").at("residuals").at("accel_rms_g").get<double>(), 1e-3);
  const Plan pl = readPlanCsv(dir_ + "/out/plan.csv");
  EXPECT_NEAR(pl.v.back(), 20, 1e-6);
  for (size_t k = 0; k < pl.size(); ++k) EXPECT_EQ(pl.gamma_lo[k], pl.gamma_hi[k]) << "zero-width tube columns";
}

// stdout and the exit code of `tiltwing ARGS`
std::pair<int, std::string> stdoutOf(const std::string& args) {
  FILE* p = ::popen(("'" + std::string(TILTWING_BINARY) + "' " + args + " 2>/dev/null").c_str(), "r");
  std::string out;
  char buf[4096];
  for (size_t n; p && (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = p ? ::pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST_F(CliPlan, HelpAndVersionPrintToStdoutAndExitZero) {
  const auto [vcode, version] = stdoutOf("--version");
  EXPECT_EQ(vcode, 0);
  for (const char* s : {"tiltwing 0.", "MuJoCo 2.", "IPOPT 3.", "NLopt 2.", "GLPK ", "Eigen 3.", "libav (FFmpeg) "}) {
    EXPECT_NE(version.find(s), std::string::npos) << s << "\n" << version;
  }
  for (const char* args : {"sim --help", "sim -h", "plan scenario_that_is_not_read.yaml --help", "batch -h"}) {
    const auto [code, out] = stdoutOf(args);
    EXPECT_EQ(code, 0) << args;
    const std::string cmd = std::string(args).substr(0, std::string(args).find(' '));
    EXPECT_EQ(out.rfind("usage: tiltwing " + cmd + " SCENARIO", 0), 0u) << args << ": " << out;
  }
  // an unknown option is still bad input, named
  const CliResult r = run("sim --helpme");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--helpme"), std::string::npos) << r.err;
}

TEST_F(CliPlan, UnknownRefineKeyIsBadInput) {
  const CliResult r = run("plan " + scenario("  V0_mps: 0.5\n  Vf_mps: 20\n  iw0_deg: 75\n",
                                             "refine:\n  enabled: true\n  band_m: 3\n") + " --out " + dir_ + "/out");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("band_m"), std::string::npos) << r.err;
  expectNoOutput();
}

TEST_F(CliPlan, UnknownKeyIsBadInput) {
  const CliResult r = run("plan " + scenario("  V0_mps: 0.5\n  Vf_mps: 20\n  iw0_deg: 75\n  Vfinal: 3\n") + " --out " +
                          dir_ + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scenario.yaml:12: unknown key 'boundary.Vfinal'"), std::string::npos) << r.err;
  expectNoOutput();
}

TEST_F(CliPlan, WrongTypeIsBadInput) {
  const CliResult r =
      run("plan " + scenario("  V0_mps: slow\n  Vf_mps: 20\n  iw0_deg: 75\n") + " --out " + dir_ + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("boundary.V0_mps': expected a number, got 'slow'"), std::string::npos) << r.err;
  expectNoOutput();
}

TEST_F(CliPlan, OutOfRangeIsBadInput) {
  const CliResult r = run("plan " + scenario("  V0_mps: 0.5\n  Vf_mps: 20\n  iw0_deg: 75\n", "dc:\n  degree: 13\n") +
                          " --out " + dir_ + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("dc.degree"), std::string::npos) << r.err;
  // a speed above the aircraft's V_bar (40 m/s, from the model) is bad input too
  const CliResult r2 =
      run("plan " + scenario("  V0_mps: 0.5\n  Vf_mps: 45\n  iw0_deg: 75\n") + " --out " + dir_ + "/out");
  EXPECT_EQ(r2.code, 2);
  EXPECT_NE(r2.err.find("V_bar = 40"), std::string::npos) << r2.err;
  expectNoOutput();
}

TEST_F(CliPlan, MissingModelIsBadInput) {
  const CliResult r = run("plan " + scenario("  V0_mps: 0.5\n  Vf_mps: 20\n  iw0_deg: 75\n", "", "  type: level\n  length_m: 120\n",
                                             dir_ + "/nomodel.xml") + " --out " + dir_ + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nomodel.xml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'aircraft'"), std::string::npos) << r.err;
  expectNoOutput();
}

TEST_F(CliPlan, UsageErrorsAreBadInput) {
  EXPECT_EQ(run("plan").code, 2);
  EXPECT_EQ(run("plan " + scenario() + " --frobnicate 1").code, 2);
  EXPECT_EQ(run("plan " + dir_ + "/missing.yaml").code, 2);
  EXPECT_EQ(run("nosuchcommand").code, 2);
}

TEST_F(CliPlan, PathTooShortIsAPlanningFailureNamingTheLimit) {
  // 0.5 -> 20 m/s at 0.3 g needs 68 m
  const CliResult r = run("plan " + scenario("  V0_mps: 0.5\n  Vf_mps: 20\n  iw0_deg: 75\n", "", "  type: level\n  length_m: 50\n") +
                          " --out " + dir_ + "/out");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("planning failed (infeasible)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("too short"), std::string::npos) << r.err;
  expectNoOutput();
}

TEST_F(CliPlan, LevelBackwardTransitionIsInfeasibleWithADiagnosis) {
  // docs/paper-notes.md: on a level path with |alpha_e| <= 15 deg the wing cannot carry the weight below ~20 m/s
  const CliResult r = run("plan " + scenario("  V0_mps: 40\n  Vf_mps: 0.1\n  iw0_deg: 0\n",
                                             "p1:\n  V_min_mps: 0.1\n  drag_device: 5\n  fix_initial_trim: false\n",
                                             "  type: level\n  length_m: 500\n") +
                          " --out " + dir_ + "/out");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("step k = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("alpha_e"), std::string::npos) << r.err;
  expectNoOutput();
}

}  // namespace
}  // namespace tiltwing
