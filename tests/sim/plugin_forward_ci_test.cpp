// The example plugin flies scenarios/forward_ci.yaml's plan through the binary: its tracking is close
// to the TVLQR's and far better than the open-loop replay of the same plan; a plugin commanding NaN
// fails `tiltwing run`'s sim stage with exit 6.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_harness.h"

namespace tiltwing {
namespace {

using namespace test;

// forward_ci.yaml in `dir` with its model by absolute path and `controller` as its controller section
void writeForwardCi(const std::string& dir, const std::string& controller) {
  std::string text = slurp(std::string(TILTWING_SOURCE_DIR) + "/scenarios/forward_ci.yaml");
  const std::string model = "aircraft: ../models/vahana.xml";
  ASSERT_NE(text.find(model), std::string::npos);
  text.replace(text.find(model), model.size(), "aircraft: " + std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml");
  const std::string ctl = "\ncontroller:\n  type: tvlqr\n";
  ASSERT_NE(text.find(ctl), std::string::npos);
  text.replace(text.find(ctl), ctl.size(), "\ncontroller:\n" + controller);
  std::ofstream(dir + "/forward_ci.yaml") << text;
}

TEST(PluginForwardCi, ExamplePluginTracksLikeTheTvlqr) {
  const std::string dir = freshDir(testScratchPath("plugin_forward_ci_"));
  const std::string log = dir + "/stderr.txt";
  writeForwardCi(dir, "  type: plugin\n  library: ./libpd.so\n  settings: {kp_alt: 300, kd_alt: 600}\n");
  std::filesystem::copy_file(TILTWING_PD_PLUGIN, dir + "/libpd.so");

  const std::string sc = "'" + dir + "/forward_ci.yaml'";
  CliResult r = runTiltwing("plan " + sc + " --out '" + dir + "/plan'", log);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string plan = " --plan '" + dir + "/plan/plan.csv'";
  nlohmann::json t[3];
  const char* names[3] = {"plugin", "tvlqr", "open_loop"};
  for (int i = 0; i < 3; ++i) {
    const std::string out = dir + "/" + names[i];
    r = runTiltwing("sim " + sc + plan + " --out '" + out + "'" + (i ? std::string(" --controller ") + names[i] : ""),
                    log);
    ASSERT_EQ(r.code, 0) << names[i] << ": " << r.err;
    std::ifstream in(out + "/summary.json");
    t[i] = nlohmann::json::parse(in)["tracking"];
    EXPECT_EQ(t[i]["controller"], names[i]);
  }
  const double plug = t[0]["max_alt_dev_m"], tvlqr = t[1]["max_alt_dev_m"], open = t[2]["max_alt_dev_m"];
  std::printf("forward_ci max altitude deviation: plugin %.3f m, tvlqr %.3f m, open loop %.3f m\n", plug, tvlqr, open);
  EXPECT_LT(plug, 0.05);
  EXPECT_LT(plug, 4 * tvlqr);
  EXPECT_LT(plug, 0.1 * open);
  EXPECT_LT(std::abs(t[0]["final_speed_err_mps"].get<double>()), 0.05);
  EXPECT_FALSE(slurp(dir + "/plugin/sim.csv").empty());
}

TEST(PluginForwardCi, RunFailsItsSimStageWithExitSix) {
  // `tiltwing run` plans, then the plugin's NaN fails the sim stage: summary.json says so, no sim.csv
  const std::string dir = freshDir(testScratchPath("plugin_forward_ci_"));
  writeForwardCi(dir, std::string("  type: plugin\n  library: ") + TILTWING_NAN_PLUGIN + "\n");
  const CliResult r = runTiltwing("run '" + dir + "/forward_ci.yaml' --out '" + dir + "/run' --no-video --no-figures",
                                  dir + "/stderr.txt");
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("non-finite output.T"), std::string::npos) << r.err;
  EXPECT_TRUE(fileExists(dir + "/run/plan.csv"));  // the completed stage's file is kept
  EXPECT_FALSE(fileExists(dir + "/run/sim.csv"));
  EXPECT_FALSE(anyTemporary(filesUnder(dir + "/run")));
  std::ifstream in(dir + "/run/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["run"]["failed_stage"], "sim") << j.dump();
  EXPECT_EQ(j["run"]["exit_code"], 6) << j.dump();
}

}  // namespace
}  // namespace tiltwing
