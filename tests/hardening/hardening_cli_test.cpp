// The hardening cases through the binary: each bad input or fault gives a message naming
// its cause and its documented exit code, and leaves complete files or none (docs/hardening.md has
// the table). Also SIGINT (exit 130, no partial file) and byte-identical reruns.
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/cli_harness.h"

namespace tiltwing {
namespace {

namespace fs = std::filesystem;
using namespace test;

const std::string kBinary = TILTWING_BINARY;
const std::string kSource = TILTWING_SOURCE_DIR;
const std::string kModel = kSource + "/models/vahana.xml";

// a batch section: gusts, turbulence and model errors drawn per sample
const std::string kBatch =
    "batch:\n"
    "  controllers: [open_loop, tvlqr]\n"
    "  gust: {amplitude_mps: {uniform: [1, 4]}, start_m: {uniform: [10, 60]}, direction_deg: {choice: [-90, 90]}}\n"
    "  turbulence: {w20_mps: {uniform: [0, 7.7]}}\n"
    "  perturb: {mass: {uniform_pct: 10}, lift: {uniform_pct: 10}, drag: {uniform_pct: 10}}\n";

// a copy of the real model with one textual substitution
std::string modelWith(const std::string& dir, const std::string& name, const std::string& from, const std::string& to) {
  std::string xml = slurp(kModel);
  const size_t at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) xml.replace(at, from.size(), to);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << xml;
  return path;
}

// a small tmpfs at `dir` (root only); false if this sandbox cannot mount one
bool mountTmpfs(const std::string& dir, long kib, bool read_only = false) {
  fs::create_directories(dir);
  const std::string opts = "size=" + std::to_string(kib) + "k" + (read_only ? ",ro" : "");
  return ::mount("tmpfs", dir.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, opts.c_str()) == 0;
}

class Hardening : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testScratchPath("hardening_");
    ::umount2((dir_ + "/mnt").c_str(), MNT_DETACH);  // a previous crashed run's mount
    freshDir(dir_);
    out_ = dir_ + "/out";
  }
  void TearDown() override {
    if (mounted_) ::umount2((dir_ + "/mnt").c_str(), MNT_DETACH);
  }
  // runs the binary through bash; `prefix` goes before it (e.g. "ulimit -f 100; exec ")
  CliResult run(const std::string& args, const std::string& prefix = "") {
    return runTiltwing(args, dir_ + "/stderr.txt", prefix);
  }
  // the short forward transition (120 m, 0.5 -> 20 m/s; ~2 s to plan), with its sections editable
  static std::string writeScenario(const std::string& file, const std::string& boundary = "",
                                   const std::string& extra = "", const std::string& path = "",
                                   const std::string& model = kModel, const std::string& mesh = "") {
    std::ofstream(file) << "name: short\naircraft: " << model << "\npath:\n"
                        << (path.empty() ? "  type: level\n  length_m: 120\n" : path) << "mesh:\n"
                        << (mesh.empty() ? "  steps: 240\n" : mesh) << "boundary:\n"
                        << (boundary.empty() ? "  V0_mps: 0.5\n  Vf_mps: 20\n  iw0_deg: 75\n" : boundary) << extra;
    return file;
  }
  std::string scenario(const std::string& boundary = "", const std::string& extra = "", const std::string& path = "",
                       const std::string& model = kModel, const std::string& mesh = "") {
    return writeScenario(dir_ + "/scenario.yaml", boundary, extra, path, model, mesh);
  }
  // a plan of the short scenario, made on first use (ctest runs every case in its own process)
  std::string plan() {
    const std::string dir = dir_ + "/planned";
    if (!fs::exists(dir + "/plan.csv")) {
      const std::string sc = writeScenario(dir_ + "/planned.yaml");
      const CliResult r = run("plan '" + sc + "' --out '" + dir + "'");
      EXPECT_EQ(r.code, 0) << "planning the short scenario failed: " << r.err;
    }
    return dir + "/plan.csv";
  }
  // plan.csv with one cell replaced (row 1 = the first data row)
  std::string planWithCell(size_t row, const std::string& column, const std::string& value) {
    std::istringstream in(slurp(plan()));
    std::string line, text;
    std::getline(in, line);
    text = line + "\n";
    size_t col = 0;
    {
      std::istringstream h(line);
      std::string name;
      for (size_t i = 0; std::getline(h, name, ','); ++i) {
        if (name == column) col = i;
      }
    }
    for (size_t r = 1; std::getline(in, line); ++r) {
      if (r == row) {
        std::istringstream cells(line);
        std::string cell, rebuilt;
        for (size_t i = 0; std::getline(cells, cell, ','); ++i) rebuilt += (i ? "," : "") + (i == col ? value : cell);
        line = rebuilt;
      }
      text += line + "\n";
    }
    const std::string path = dir_ + "/edited.csv";
    std::ofstream(path) << text;
    return path;
  }
  std::string dir_, out_;
  bool mounted_ = false;
};

#define EXPECT_HAS(text, part) \
  EXPECT_NE((text).find(part), std::string::npos) << "missing: " << (part) << "\n" << (text)

// ---- NaN or Inf in the inputs ----

TEST_F(Hardening, NonFiniteScenarioValuesAreBadInput) {
  struct Case {
    std::string boundary, extra, path, key;
  };
  const Case cases[] = {
      {"  V0_mps: .nan\n  Vf_mps: 20\n  iw0_deg: 75\n", "", "",
       "boundary.V0_mps': must be a finite number, got '.nan'"},
      {"  V0_mps: 0.5\n  Vf_mps: .inf\n  iw0_deg: 75\n", "", "",
       "boundary.Vf_mps': must be a finite number, got '.inf'"},
      {"", "p1:\n  time_weight: nan\n", "", "p1.time_weight': must be a finite number, got 'nan'"},
      {"", "wind:\n  - model: constant\n    velocity_mps: [-.Inf, 0]\n", "", "wind[0].velocity_mps': must be a finite"},
      {"", "", "  type: polyline\n  waypoints: [[0, 0], [60, .NaN], [120, 0]]\n", "path.waypoints': must be a finite"},
      {"", "sim:\n  extra_time_s: 1e999\n", "", "sim.extra_time_s': the number '1e999' is out of the range"},
  };
  for (const Case& c : cases) {
    const CliResult r = run("plan '" + scenario(c.boundary, c.extra, c.path) + "' --out '" + out_ + "'");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_HAS(r.err, c.key);
    EXPECT_FALSE(fs::exists(out_));
  }
}

TEST_F(Hardening, NonFinitePlanCellsAreBadInput) {
  const std::string sc = scenario();
  for (const char* value : {"nan", "inf", "-inf", "1e999"}) {
    const CliResult r = run("sim '" + sc + "' --plan '" + planWithCell(5, "V_mps", value) + "' --out '" + out_ + "'");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_HAS(r.err, "edited.csv:6: column 'V_mps' is not finite");
  }
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(Hardening, NonFiniteModelNumbersAreBadInput) {
  struct Case {
    const char *from, *to, *field;
  };
  const Case cases[] = {
      {"name=\"aero_rho\" data=\"1.225\"", "name=\"aero_rho\" data=\"nan\"", "numeric_data[0] (numeric 'aero_rho')"},
      {"name=\"limit_torque\" data=\"-50 50\"", "name=\"limit_torque\" data=\"-50 inf\"",
       "numeric_data[11] (numeric 'limit_torque')"},
      {"name=\"prop_1\" type=\"box\" pos=\"1.20 1.05 0\"", "name=\"prop_1\" type=\"box\" pos=\"1.20 nan 0\"",
       "geom_pos[49] (geom 'prop_1')"},
      {"timestep=\"0.002\"", "timestep=\"nan\"", "option timestep"},
  };
  for (const Case& c : cases) {
    const std::string model = modelWith(dir_, "model.xml", c.from, c.to);
    const CliResult r = run("plan '" + scenario("", "", "", model) + "' --out '" + out_ + "'");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_HAS(r.err, "model.xml: the model holds a NaN or an infinity in " + std::string(c.field));
    EXPECT_FALSE(fs::exists(out_));
  }
}

// ---- geometry and boundary conditions ----

TEST_F(Hardening, PathThatDoublesBackIsBadInput) {
  const CliResult r =
      run("plan '" + scenario("", "", "  type: polyline\n  waypoints: [[0, 0], [80, 5], [60, 10], [120, 10]]\n") +
          "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "key 'path.waypoints': waypoint 2 doubles back: x must increase strictly");
  // and one too long for the path's tables (1000 km once took 2.4 GB before any check)
  const CliResult l =
      run("plan '" + scenario("", "", "  type: level\n  length_m: 1000000\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(l.code, 2) << l.err;
  EXPECT_HAS(l.err, "key 'path': path: it extends 1e+06 m horizontally; at most 20000 m (20 km) are supported");
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(Hardening, SpeedsOutsideTheLimitsAreBadInput) {
  struct Case {
    std::string boundary, extra, message;
  };
  const Case cases[] = {
      {"  V0_mps: 41\n  Vf_mps: 20\n  iw0_deg: 75\n", "",
       "scenario.yaml: boundary: V0_mps = 41 and Vf_mps = 20 must not exceed the aircraft's V_bar = 40 m/s"},
      {"  V0_mps: 0.5\n  Vf_mps: 45\n  iw0_deg: 75\n", "", "must not exceed the aircraft's V_bar = 40 m/s"},
      {"  V0_mps: 0.5\n  Vf_mps: 0\n  iw0_deg: 75\n", "", "scenario.yaml: boundary: Vf_mps = 0 must be positive"},
      {"  V0_mps: 0.2\n  Vf_mps: 20\n  iw0_deg: 75\n", "p1:\n  V_min_mps: 0.5\n",
       "must not be below p1.V_min_mps = 0.5"},
      {"  V0_mps: -1\n  Vf_mps: 20\n  iw0_deg: 75\n", "", "key 'boundary.V0_mps': value -1 is outside [0, 1000]"},
  };
  for (const Case& c : cases) {
    const CliResult r = run("plan '" + scenario(c.boundary, c.extra) + "' --out '" + out_ + "'");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_HAS(r.err, c.message);
    EXPECT_FALSE(fs::exists(out_));
  }
}

TEST_F(Hardening, MeshStepCountsAtTheExtremesAreBadInput) {
  CliResult r = run("plan '" + scenario("", "", "", kModel, "  steps: 0\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "key 'mesh.steps': value 0 is outside [2, 2000000]");
  r = run("plan '" + scenario("", "", "", kModel, "  steps: 10000000\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "key 'mesh.steps': value 10000000 is outside [2, 2000000]");
  // within the reader's range but above the planner's guard: refused before any solve
  r = run("plan '" + scenario("", "", "", kModel, "  steps: 2000000\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "mesh: 2000000 steps exceed mesh.max_points = 200000");
  r = run("plan '" + scenario("", "", "", kModel, "  step_m: 1.0e-5\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "mesh: 12000000 steps exceed mesh.max_points");
  // a step so small that the count once overflowed a long (undefined behaviour)
  r = run("plan '" + scenario("", "", "", kModel, "  step_m: 1.0e-300\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "mesh: 1.2e+302 steps exceed mesh.max_points = 200000");
  EXPECT_FALSE(fs::exists(out_));
}

// ---- the model ----

TEST_F(Hardening, ModelsThatFailToLoadOrLackElementsAreBadInput) {
  struct Case {
    const char *from, *to, *message;
  };
  const Case cases[] = {
      {"<worldbody>", "<worldbody><body", "model.xml: cannot load MJCF model: XML parse error"},
      {"<body name=\"wing\"", "<body name=\"wing2\"", "model.xml: missing body 'wing'"},
      {"<joint name=\"slide_x\"", "<joint name=\"slide_y\"", "model.xml: missing joint 'slide_x'"},
      {"<joint name=\"tilt\"", "<joint name=\"tilt2\"", "unknown transmission target 'tilt'"},
      {"<numeric name=\"limit_thrust_max\" data=\"8855\"/>", "",
       "model.xml: missing <custom><numeric name=\"limit_thrust_max\">"},
      {"name=\"limit_torque\" data=\"-50 50\"", "name=\"limit_torque\" data=\"50\"",
       "numeric 'limit_torque' must have 2 value(s), has 1"},
  };
  for (const Case& c : cases) {
    const std::string model = modelWith(dir_, "model.xml", c.from, c.to);
    const CliResult r = run("plan '" + scenario("", "", "", model) + "' --out '" + out_ + "'");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_HAS(r.err, c.message);
    EXPECT_FALSE(fs::exists(out_));
  }
  // a device instead of a file would never finish loading
  const CliResult r = run("plan '" + scenario("", "", "", "/dev/zero") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "model file '/dev/zero' is not a regular file");
  // the simulator needs the actuators and sites the planner does not
  const std::string no_site = modelWith(dir_, "model.xml", "<site name=\"aero_centre\"", "<site name=\"aero\"");
  const CliResult s = run("sim '" + scenario("", "", "", no_site) + "' --plan '" + plan() + "' --out '" + out_ + "'");
  EXPECT_EQ(s.code, 2) << s.err;
  EXPECT_HAS(s.err, "missing site 'aero_centre'");
  EXPECT_FALSE(fs::exists(out_ + "/sim.csv"));
}

// ---- the solvers ----

TEST_F(Hardening, IpoptIterationLimitIsAPlanningFailure) {
  CliResult r = run("plan '" + scenario("", "tube:\n  max_iter: 1\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_HAS(r.err, "planning failed (iteration_limit)");
  EXPECT_HAS(r.err, "P2 tube program iteration_limit after 1 IPOPT iterations");
  EXPECT_FALSE(fs::exists(out_));
  r = run("plan '" + scenario("", "p1:\n  solver: ipopt\n  max_iter: 1\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_HAS(r.err, "planning failed (iteration_limit): P1 speed profile iteration_limit");
  EXPECT_HAS(r.err, "raise p1.max_iter");
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(Hardening, InfeasiblePlanningIsAPlanningFailure) {
  // 0.5 -> 20 m/s at 0.3 g needs 68 m
  const CliResult r = run("plan '" + scenario("", "", "  type: level\n  length_m: 50\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_HAS(r.err, "planning failed (infeasible)");
  EXPECT_FALSE(fs::exists(out_));
}

// ---- the simulation ----

TEST_F(Hardening, DivergingSimulationsAreSimulationFailures) {
  // a model a million times too light: MuJoCo's own check finds a huge position at once
  const std::string light = modelWith(dir_, "light.xml", "mass=\"552.2\"", "mass=\"1e-6\"");
  std::string xml = slurp(light);
  xml.replace(xml.find("mass=\"200\" diaginertia=\"600 1100 1500\""), 38,
              "mass=\"1e-6\" diaginertia=\"1e-6 1e-6 1e-6\"");
  std::ofstream(light) << xml;
  CliResult r = run("sim '" + scenario("", "", "", light) + "' --plan '" + plan() + "' --out '" + out_ +
                    "' --controller open_loop");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_HAS(r.err, "simulation failed (mujoco_warning): MuJoCo warning at t = ");
  EXPECT_HAS(r.err, "Nan, Inf or huge value in QPOS");
  EXPECT_HAS(r.err, "no output written");
  // the same model defeats the TVLQR design
  r = run("sim '" + scenario("", "", "", light) + "' --plan '" + plan() + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_HAS(r.err, "simulation failed (design_failed)");
  // the divergence guard: the aircraft leaves a 1 m corridor around the plan
  r = run("sim '" + scenario("", "sim:\n  max_deviation_m: 1\n") + "' --plan '" + plan() + "' --out '" + out_ +
          "' --controller open_loop");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_HAS(r.err, "simulation failed (diverged)");
  EXPECT_TRUE(filesUnder(out_).empty());
}

TEST_F(Hardening, PlansFarOutsideTheAircraftsLimitsOrTooLongAreBadInput) {
  const std::string sc = scenario();
  CliResult r = run("sim '" + sc + "' --plan '" + planWithCell(100, "T_N", "1e300") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "edited.csv:101: column 'T_N' = 1e+300 is far outside the aircraft's thrust range");
  // the last row a trillion seconds later once ended in std::bad_alloc (exit 10)
  std::istringstream in(slurp(plan()));
  std::string line;
  size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  // (now refused on load: one row per 3e9 s is not a plan; input_hardening_test.cpp has that class)
  r = run("sim '" + sc + "' --plan '" + planWithCell(rows - 1, "t_s", "1e12") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "edited.csv: " + std::to_string(rows - 1) + " rows over 1e+12 s of flight");
  // a consistent plan beyond the simulator's hour
  r = run("sim '" + scenario("", "sim:\n  extra_time_s: 3600\n") + "' --plan '" + plan() + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "s (plus 3600 s of sim.extra_time_s): more than the simulator's limit of 3600 s");
  // within the hour, but too many rows, or too many steps, to hold or to wait for
  r = run("sim '" + scenario("", "sim:\n  log_hz: 10000\n  extra_time_s: 3000\n") + "' --plan '" + plan() +
          "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "at sim.log_hz = 10000 sim.csv would have 3.00");
  r = run("sim '" + scenario("", "sim:\n  timestep_s: 1.0e-300\n") + "' --plan '" + plan() + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "at a physics step of 1e-300 s that is ");
  EXPECT_FALSE(fs::exists(out_));
}

// ---- outputs ----

TEST_F(Hardening, UnwritableOutputFolderIsAnOutputFailure) {
  std::ofstream(dir_ + "/blocker") << "a file where a folder should be\n";
  CliResult r = run("plan '" + scenario() + "' --out '" + dir_ + "/blocker/out'");
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_HAS(r.err, "blocker/out: cannot create output folder: Not a directory");
  r = run("sim '" + scenario() + "' --plan '" + plan() + "' --out '" + dir_ + "/blocker/out'");
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_HAS(r.err, "blocker/out: cannot create output folder");
  // a read-only file system (root ignores permission bits, not this)
  mounted_ = mountTmpfs(dir_ + "/mnt", 1024, true);
  if (!mounted_) GTEST_SKIP() << "cannot mount a read-only tmpfs here (not root?): the EROFS case is untested";
  r = run("plan '" + scenario() + "' --out '" + dir_ + "/mnt'");
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_HAS(r.err, "mnt: output folder is not writable");
  EXPECT_TRUE(filesUnder(dir_ + "/mnt").empty());
}

TEST_F(Hardening, FullDiskWhileWritingThePlanLeavesNothing) {
  // 48 KiB: plan.csv (52 KB) does not fit
  mounted_ = mountTmpfs(dir_ + "/mnt", 48);
  if (!mounted_) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  const CliResult r = run("plan '" + scenario() + "' --out '" + dir_ + "/mnt'");
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_HAS(r.err, "mnt/plan.csv: write failed (disk full or I/O error)");
  EXPECT_TRUE(filesUnder(dir_ + "/mnt").empty());
}

TEST_F(Hardening, FullDiskDuringTheVideoKeepsOnlyCompleteFiles) {
  // a real ENOSPC: a tmpfs that holds plan.csv, sim.csv and summary.json (~270 KB) but not a
  // lossless video (~1 MB)
  mounted_ = mountTmpfs(dir_ + "/mnt", 420);
  if (!mounted_) GTEST_SKIP() << "cannot mount a tmpfs here (not root?): cli_run_test's file-size limit covers it";
  const std::string sc = scenario("", "render:\n  width: 320\n  height: 180\n  fps: 10\n");
  const CliResult r = run("run '" + sc + "' --out '" + dir_ + "/mnt' --crf 0 --no-figures");
  ASSERT_EQ(r.code, 5) << r.err;
  EXPECT_HAS(r.err, "transition.mp4");
  EXPECT_HAS(r.err, "(disk full)");
  const auto files = filesUnder(dir_ + "/mnt");
  EXPECT_FALSE(anyTemporary(files));
  EXPECT_EQ(files, (std::set<std::string>{"plan.csv", "sim.csv", "summary.json"}));
}

// ---- SIGINT ----

// starts the binary, sends SIGINT once `ready` appears on its stderr (or after `delay`), waits
CliResult interrupt(const std::string& args, const std::string& log, const std::string& ready,
                    std::chrono::milliseconds delay) {
  const std::string cmd = "exec '" + kBinary + "' " + args + " >/dev/null 2>'" + log + "'";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!ready.empty() && slurp(log).find(ready) == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(delay);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(log)};
}

TEST_F(Hardening, SigintStopsPlanningWith130AndNoFile) {
  // paper_backward plans for several seconds; the signal lands in P1 or in IPOPT's P2 iterations
  const CliResult r = interrupt("plan '" + kSource + "/scenarios/paper_backward.yaml' --out '" + out_ + "'",
                                dir_ + "/stderr.txt", "[plan] mesh:", std::chrono::milliseconds(300));
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_HAS(r.err, "tiltwing plan: interrupted by SIGINT during the ");
  EXPECT_HAS(r.err, "complete files kept, no partial file left");
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(Hardening, SigintStopsTheSimulationWith130AndKeepsThePlansFiles) {
  fs::create_directories(out_);
  fs::copy_file(plan(), out_ + "/plan.csv");
  fs::copy_file(fs::path(plan()).parent_path() / "summary.json", out_ + "/summary.json");
  const std::string summary = slurp(out_ + "/summary.json");
  // an hour of flight: the TVLQR design and the steps take far longer than the signal's delay
  const std::string sc =
      scenario("", "sim:\n  extra_time_s: 3000\n  max_deviation_m: 1.0e7\n  max_airspeed_mps: 1.0e4\n");
  const CliResult r =
      interrupt("sim '" + sc + "' --out '" + out_ + "'", dir_ + "/stderr.txt", "", std::chrono::milliseconds(1500));
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_HAS(r.err, "tiltwing sim: interrupted by SIGINT during the ");
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv", "summary.json"}));
  EXPECT_EQ(slurp(out_ + "/summary.json"), summary) << "the plan's summary must be untouched";
}

TEST_F(Hardening, SigintStopsABatchWith130AndNoFile) {
  // many samples on every core: the signal lands while they fly
  const CliResult r = interrupt("batch '" + scenario("", kBatch) + "' --samples 100000 --out '" + out_ + "'",
                                dir_ + "/stderr.txt", "[batch] flying", std::chrono::milliseconds(500));
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_HAS(r.err, "tiltwing batch: interrupted by SIGINT during the ");
  EXPECT_TRUE(filesUnder(out_).empty());
}

// ---- reproducibility ----

TEST_F(Hardening, TwoRunsGiveByteIdenticalPlanAndSimCsv) {
  // with turbulence (seeded) and a gust, so that the random streams are exercised too
  const std::string sc = scenario("",
                                  "wind:\n  - model: dryden\n    intensity: light\n    seed: 7\n"
                                  "  - model: one_minus_cosine\n    amplitude_mps: 3\n    start_m: 40\n");
  for (const char* d : {"/a", "/b"}) {
    const CliResult p = run("plan '" + sc + "' --out '" + dir_ + d + "'");
    ASSERT_EQ(p.code, 0) << p.err;
    const CliResult s = run("sim '" + sc + "' --out '" + dir_ + d + "'");
    ASSERT_EQ(s.code, 0) << s.err;
  }
  for (const char* f : {"/plan.csv", "/sim.csv"}) {
    const std::string a = slurp(dir_ + "/a" + f), b = slurp(dir_ + "/b" + f);
    EXPECT_GT(a.size(), 1000u) << f;
    EXPECT_TRUE(a == b) << f << " differs between two runs of the same scenario";
  }
}

TEST_F(Hardening, TwoBatchesGiveByteIdenticalBatchCsv) {
  // gusts, turbulence and model errors drawn from the seed; two threads, so the order varies
  const std::string sc = scenario("", kBatch);
  for (const char* d : {"/a", "/b"}) {
    const CliResult r = run("batch '" + sc + "' --samples 4 --threads 2 --no-figures --out '" + dir_ + d + "'");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string a = slurp(dir_ + "/a/batch.csv"), b = slurp(dir_ + "/b/batch.csv");
  EXPECT_GT(a.size(), 200u);
  EXPECT_TRUE(a == b) << "batch.csv differs between two runs of the same scenario";
  EXPECT_TRUE(slurp(dir_ + "/a/plan.csv") == slurp(dir_ + "/b/plan.csv"));
}

}  // namespace
}  // namespace tiltwing
