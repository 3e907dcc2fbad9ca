// Controller plugins (include/tiltwing/controller.h): the example C plugin against the same PD law
// written here in C++ (not shipped), per-flight handles on several threads, and every failure (missing
// library, missing symbol, wrong ABI, failed create, NaN command) as a PluginError in process and as
// exit code 6 with no output through `tiltwing sim`.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "paper_reference.h"
#include "planner/plan_csv.h"
#include "sim/aircraft_loader.h"
#include "sim/controller_registry.h"
#include "sim/plugin_controller.h"
#include "sim/simulator.h"
#include "tests/support/cli_harness.h"

namespace tiltwing {
namespace {

using namespace test;

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

// the gains the tests give the plugin, away from its defaults so that the settings must arrive
constexpr double kKpAlt = 450, kKdAlt = 700, kKpIw = 350, kKdIw = 250;

// the example plugin's law, written independently in C++
class PdReference : public Controller {
 public:
  using Controller::Controller;
  bool design(const mjModel*, double, std::string*) override { return true; }
  ControlInputs compute(double t, const mjData* d) const override {
    const ReferenceSample r = ref_.at(t);
    const double alt = d->qpos[ix_.qpos_z], vz = d->qvel[ix_.dof_z];
    const double iw = d->qpos[ix_.qpos_tilt], iw_rate = d->qvel[ix_.dof_tilt];
    return {r.thrust + kKpAlt * (r.alt - alt) + kKdAlt * (r.vz - vz),
            r.torque + kKpIw * (r.iw - iw) + kKdIw * (r.iw_rate - iw_rate)};
  }
};

std::unique_ptr<Controller> makePdReference(const ControllerContext& c) { return std::make_unique<PdReference>(c); }

PluginSetting number(const std::string& key, double v) {
  PluginSetting s;
  s.key = key;
  s.text = std::to_string(v);
  s.is_number = true;
  s.number = v;
  return s;
}

ControllerSettings pluginSettings(const std::string& library) {
  ControllerSettings c;
  c.type.name = "plugin";
  c.library = library;
  c.plugin_settings = {number("kp_alt", kKpAlt), number("kd_alt", kKdAlt), number("kp_iw", kKpIw),
                       number("kd_iw", kKdIw)};
  return c;
}

class PluginSim : public ::testing::Test {
 public:
  void SetUp() override {
    model_ = loadModel(kModel);
    params_ = readAircraftParams(model_.get(), kModel);
    // a 10 -> 16 m/s acceleration through an updraft: the feedback has errors to correct
    plan_ = ref::integratedPlan(10, 16, 4, 2, 0.1);
    s_.initial_tilt_rate = 0;
    wind_.gust.enabled = true;
    wind_.gust.amplitude_mps = 3;
    wind_.gust.gradient_length_m = 15;
    wind_.gust.start_m = 20;
  }
  SimResult fly(const ControllerSettings& c, const ControllerRegistry& registry = controllerRegistry()) {
    const TrackingDesign design(model_.get(), params_, plan_, s_, c, registry);
    EXPECT_EQ(design.status(), SimStatus::Ok) << design.message();
    Simulator sim(model_.get(), s_);
    SimResult r;
    sim.run(design, params_, wind_, &r);
    return r;
  }
  UniqueMjModel model_;
  AircraftParams params_;
  Plan plan_;
  SimSettings s_;
  WindSettings wind_;
};

double maxDiff(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double m = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

TEST_F(PluginSim, ExamplePluginFliesAsTheSameLawInCpp) {
  ControllerRegistry registry = controllerRegistry();
  registry.push_back({"pd_reference", &makePdReference});
  ControllerSettings cpp;
  cpp.type.name = "pd_reference";
  const SimResult ref = fly(cpp, registry);
  const SimResult plug = fly(pluginSettings(TILTWING_PD_PLUGIN));
  ControllerSettings open;
  open.type.name = "open_loop";
  const SimResult ol = fly(open);
  ASSERT_EQ(ref.status, SimStatus::Ok) << ref.message;
  ASSERT_EQ(plug.status, SimStatus::Ok) << plug.message;
  ASSERT_EQ(ol.status, SimStatus::Ok) << ol.message;
  EXPECT_EQ(plug.metrics.controller, "plugin");
  ASSERT_GT(plug.log.size(), 100u);
  EXPECT_LT(maxDiff(plug.log.t, ref.log.t), 1e-12);
  for (auto col : {&SimLog::x, &SimLog::alt, &SimLog::v, &SimLog::theta, &SimLog::iw, &SimLog::thrust,
                   &SimLog::torque}) {
    EXPECT_LT(maxDiff(plug.log.*col, ref.log.*col), 1e-9);
  }
  // the feedback acts (the commands leave the feed-forward) and holds the altitude better than none
  EXPECT_GT(maxDiff(plug.log.thrust, plug.log.thrust_ff), 10.0);
  EXPECT_GT(maxDiff(plug.log.torque, plug.log.torque_ff), 1.0);
  EXPECT_LT(plug.metrics.max_alt_dev_m, 0.8 * ol.metrics.max_alt_dev_m);
  std::printf("max altitude deviation: plugin %.3f m, C++ PD %.3f m, open loop %.3f m\n",
              plug.metrics.max_alt_dev_m, ref.metrics.max_alt_dev_m, ol.metrics.max_alt_dev_m);
}

TEST_F(PluginSim, OneHandlePerFlightOnConcurrentThreads) {
  // one design shared by four flights at once, as a batch does: each must get its own handle
  const TrackingDesign design(model_.get(), params_, plan_, s_, pluginSettings(TILTWING_PD_PLUGIN));
  ASSERT_EQ(design.status(), SimStatus::Ok);
  SimResult serial;
  Simulator(model_.get(), s_).run(design, params_, wind_, &serial);
  std::vector<SimResult> r(4);
  std::vector<std::thread> threads;
  for (SimResult& out : r) {
    threads.emplace_back([&] { Simulator(model_.get(), s_).run(design, params_, wind_, &out); });
  }
  for (std::thread& t : threads) t.join();
  for (const SimResult& out : r) {
    ASSERT_EQ(out.status, SimStatus::Ok) << out.message;
    EXPECT_EQ(out.log.alt, serial.log.alt);
    EXPECT_EQ(out.log.thrust, serial.log.thrust);
  }
}

// the PluginError of flying `c`, or "" if none
std::string pluginError(PluginSim* t, const ControllerSettings& c) {
  try {
    t->fly(c);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST_F(PluginSim, FailuresNameTheLibraryTheSymbolAndTheReason) {
  const std::string missing = "/nonexistent/libnothing.so";
  std::string e = pluginError(this, pluginSettings(missing));
  EXPECT_TRUE(has(e, missing) && has(e, "cannot load")) << e;

  e = pluginError(this, pluginSettings("libm.so.6"));  // loads, but is no plugin
  EXPECT_TRUE(has(e, "libm.so.6") && has(e, "missing symbol 'tiltwing_controller_abi_version'")) << e;

  e = pluginError(this, pluginSettings(TILTWING_WRONG_ABI_PLUGIN));
  EXPECT_TRUE(has(e, TILTWING_WRONG_ABI_PLUGIN) && has(e, "tiltwing_controller_abi_version() is 1001") &&
              has(e, "needs 1"))
      << e;

  e = pluginError(this, pluginSettings(TILTWING_FAIL_CREATE_PLUGIN));
  EXPECT_TRUE(has(e, "tiltwing_controller_create failed: refusing on purpose")) << e;

  e = pluginError(this, pluginSettings(TILTWING_NAN_PLUGIN));
  EXPECT_TRUE(has(e, TILTWING_NAN_PLUGIN) && has(e, "non-finite output.T") && has(e, "t = 0.020 s")) << e;

  // the example refuses a setting it does not know
  ControllerSettings c = pluginSettings(TILTWING_PD_PLUGIN);
  c.plugin_settings.push_back(number("kp_speed", 1));
  e = pluginError(this, c);
  EXPECT_TRUE(has(e, "unknown setting 'kp_speed'")) << e;
}

// ---- through the binary ----

CliResult tiltwing(const std::string& args) {
  return runTiltwing(args, ::testing::TempDir() + "plugin_cli_stderr_" + std::to_string(::getpid()) + ".txt");
}

class PluginCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir(testScratchPath("plugin_cli_"));
    std::filesystem::create_directories(dir_ + "/out");
    plan_ = ref::trimPlan(0.5, 5, 0.1);
    writePlanCsv(plan_, dir_ + "/plan.csv");
  }
  // a scenario for the trim plan with `controller` appended
  std::string scenario(const std::string& controller) {
    char buf[600];
    std::snprintf(buf, sizeof(buf),
                  "name: trim\naircraft: %s\npath:\n  type: level\n  length_m: 2.5\n"
                  "boundary:\n  V0_mps: 0.5\n  Vf_mps: 0.5\n  iw0_deg: %.9f\n",
                  kModel.c_str(), plan_.iw[0] * 180 / M_PI);
    const std::string path = dir_ + "/scenario.yaml";
    std::ofstream(path) << buf << controller;
    return path;
  }
  CliResult sim(const std::string& controller) {
    return tiltwing("sim '" + scenario(controller) + "' --plan '" + dir_ + "/plan.csv' --out '" + dir_ + "/out'");
  }
  bool outEmpty() const { return filesUnder(dir_ + "/out").empty(); }
  std::string dir_;
  Plan plan_;
};

TEST_F(PluginCli, RelativeLibraryResolvesAgainstTheScenarioFolder) {
  std::filesystem::copy_file(TILTWING_PD_PLUGIN, dir_ + "/libpd.so");
  const CliResult r = sim("controller:\n  type: plugin\n  library: ./libpd.so\n  settings: {kp_alt: 400}\n");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(dir_ + "/out/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["tracking"]["controller"], "plugin");
  EXPECT_LT(j["tracking"]["max_alt_dev_m"].get<double>(), 1e-2);
  EXPECT_TRUE(fileExists(dir_ + "/out/sim.csv"));
}

TEST_F(PluginCli, FailuresExitSixWithNoOutput) {
  struct Case {
    std::string library, message;
  };
  for (const Case& c : {Case{dir_ + "/missing.so", "cannot load the library"},
                        Case{TILTWING_WRONG_ABI_PLUGIN, "tiltwing_controller_abi_version() is 1001"},
                        Case{TILTWING_NAN_PLUGIN, "non-finite output.T"}}) {
    const CliResult r = sim("controller:\n  type: plugin\n  library: " + c.library + "\n");
    EXPECT_EQ(r.code, 6) << r.err;
    EXPECT_TRUE(has(r.err, c.library) && has(r.err, c.message)) << r.err;
    EXPECT_TRUE(outEmpty()) << c.library;
  }
}

TEST_F(PluginCli, ControllerOptionPluginNeedsTheScenariosLibrary) {
  const CliResult r = tiltwing("sim '" + scenario("") + "' --plan '" + dir_ + "/plan.csv' --out '" + dir_ +
                               "/out' --controller plugin");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "--controller plugin needs a library")) << r.err;
  EXPECT_TRUE(outEmpty());
}

TEST_F(PluginCli, ScenarioKeysAreStrict) {
  for (const std::string& bad : {
           std::string("controller:\n  type: plugin\n"),                                        // no library
           std::string("controller:\n  type: tvlqr\n  library: x.so\n"),                        // not a plugin
           std::string("controller:\n  type: plugin\n  library: x.so\n  librar: y.so\n"),       // unknown key
           std::string("controller:\n  type: plugin\n  library: x.so\n  settings: {k: [1]}\n"),  // not flat
           std::string("controller:\n  type: plugin\n  library: x.so\n  settings: {k: {a: 1}}\n")}) {
    const CliResult r = sim(bad);
    EXPECT_EQ(r.code, 2) << bad << r.err;
    EXPECT_TRUE(has(r.err, "controller")) << r.err;
    EXPECT_TRUE(outEmpty());
  }
  std::string many = "controller:\n  type: plugin\n  library: x.so\n  settings:\n";
  for (int i = 0; i < 65; ++i) many += "    k" + std::to_string(i) + ": 1\n";
  const CliResult r = sim(many);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "at most 64")) << r.err;
}

}  // namespace
}  // namespace tiltwing
