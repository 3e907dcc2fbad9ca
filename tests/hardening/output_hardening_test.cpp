// The output side of hardening through the binary: one writer per output folder (flock), outputs
// that collide with inputs or each other, output paths checked before the work, bounded derived
// counts, signals other than INT and TERM, and stale outputs of an earlier run. Each case checks the
// exit code, the message, that no partial or foreign file is left, and that a previous complete
// run is intact (docs/hardening.md has the table).
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_harness.h"

namespace tiltwing {
namespace {

namespace fs = std::filesystem;
using namespace test;

const std::string kBinary = TILTWING_BINARY;
const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

#define EXPECT_HAS(text, part) \
  EXPECT_NE((text).find(part), std::string::npos) << "missing: " << (part) << "\n" << (text)

nlohmann::json readJson(const std::string& path) {
  return nlohmann::json::parse(slurp(path), nullptr, /*allow_exceptions=*/false);
}

// every file under `dir` with its bytes: a previous run must survive byte for byte
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> m;
  for (const std::string& f : filesUnder(dir)) m[f] = slurp(dir + "/" + f);
  return m;
}

// forks `bash -c cmd` (any shell syntax) and returns its pid
pid_t spawn(const std::string& cmd) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/bash", "bash", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// waits (at most a minute) until `log` holds `text`; false on time-out
bool waitFor(const std::string& log, const std::string& text) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (slurp(log).find(text) == std::string::npos) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

int exitCodeOf(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -2;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class OutputHardening : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir(testScratchPath("output_hardening_"));
    out_ = dir_ + "/out";
    log_ = dir_ + "/stderr.txt";
  }
  CliResult run(const std::string& args, const std::string& prefix = "") { return runTiltwing(args, log_, prefix); }
  // the short forward transition (120 m, 0.5 -> 20 m/s; ~2 s to plan), saved as `name`
  std::string scenario(const std::string& name = "scenario.yaml", const std::string& extra = "",
                       const std::string& vf = "20") {
    const std::string file = dir_ + "/" + name;
    std::ofstream(file) << "name: short\naircraft: " << kModel
                        << "\npath:\n  type: level\n  length_m: 120\nmesh:\n  steps: 240\nboundary:\n  V0_mps: 0.5\n"
                        << "  Vf_mps: " << vf << "\n  iw0_deg: 75\n"
                        << extra;
    return file;
  }
  // a complete earlier run in out_ (small video and the figures), returned file by file
  std::map<std::string, std::string> previousRun(const std::string& sc) {
    const CliResult r = run("run '" + sc + "' --out '" + out_ + "' --width 160 --height 96 --speed 4");
    EXPECT_EQ(r.code, 0) << r.err;
    const std::map<std::string, std::string> files = snapshot(out_);
    EXPECT_TRUE(files.count("transition.mp4") && files.count("figures/sim_vs_plan.png")) << r.err;
    return files;
  }
  // the short scenario with a batch section (for batch and tune)
  std::string batchScenario() {
    return scenario("batch.yaml", "batch:\n  controllers: [open_loop]\n  gust: {amplitude_mps: {uniform: [1, 2]}}\n");
  }
  std::string dir_, out_, log_;
};

// ---- 1. one writer per output folder ----

TEST_F(OutputHardening, ASecondWriterIntoALockedFolderIsRefusedWithExitFive) {
  const std::string sc = scenario();
  fs::create_directories(out_);
  std::ofstream(out_ + "/plan.csv") << "another writer's file\n";
  // another writer holds the folder's lock, as a running tiltwing does
  const int fd = ::open(out_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);  // not inherited by the children
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string batch_sc = batchScenario();
  for (const std::string& args : {"run '" + sc + "' --no-video --no-figures", "plan '" + sc + "'",
                                 "batch '" + batch_sc + "' --samples 1 --no-figures"}) {
    const CliResult r = run(args + " --out '" + out_ + "'");
    const std::string cmd = args.substr(0, args.find(' '));
    EXPECT_EQ(r.code, 5) << cmd << ": " << r.err;
    EXPECT_HAS(r.err, out_ + ": another tiltwing command is writing into this output folder");
    EXPECT_HAS(r.err, "--wait");
    EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv"})) << cmd;
    EXPECT_EQ(slurp(out_ + "/plan.csv"), "another writer's file\n");
  }
  // --wait waits for the other writer instead, then writes
  std::thread release([fd] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ::close(fd);
  });
  const CliResult w = run("run '" + sc + "' --out '" + out_ + "' --no-video --no-figures --wait");
  release.join();
  EXPECT_EQ(w.code, 0) << w.err;
  EXPECT_HAS(w.err, "[lock] waiting for the other tiltwing command writing into " + out_);
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv", "sim.csv", "report.html", "summary.json"}));
}

TEST_F(OutputHardening, TwoRunsIntoOneFolderDoNotMix) {
  const std::string sc = scenario();
  // the first run renders a video; the second starts while it is busy with it
  const pid_t first = spawn("exec '" + kBinary + "' run '" + sc + "' --out '" + out_ +
                            "' --width 320 --height 192 --no-figures >/dev/null 2>'" + dir_ + "/first.txt'");
  ASSERT_TRUE(waitFor(dir_ + "/first.txt", "render ")) << slurp(dir_ + "/first.txt");
  const CliResult second = run("run '" + scenario("other.yaml", "", "19") + "' --out '" + out_ + "' --no-video");
  EXPECT_EQ(second.code, 5) << second.err;
  EXPECT_HAS(second.err, "another tiltwing command is writing into this output folder");
  EXPECT_EQ(second.err.find("[plan]"), std::string::npos) << "refused before planning";
  ASSERT_EQ(exitCodeOf(first), 0) << slurp(dir_ + "/first.txt");
  // the folder holds the first run, whole and alone
  EXPECT_EQ(filesUnder(out_),
            (std::set<std::string>{"plan.csv", "sim.csv", "transition.mp4", "report.html", "summary.json"}));
  const nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("scenario_file"), sc);
  EXPECT_EQ(j.at("run").at("status"), "ok");
}

// ---- 2. outputs that collide with inputs or with each other ----

TEST_F(OutputHardening, OutputsThatAreInputsOrOtherOutputsAreRefusedBeforeAnyWork) {
  const std::string sc = scenario();
  const auto before = previousRun(sc);
  const std::string sc_text = slurp(sc);
  fs::create_symlink(sc, dir_ + "/link.yaml");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"run '" + sc + "' --out '" + out_ + "' --junit '" + out_ + "/plan.csv'",
       "--junit '" + out_ + "/plan.csv' is the same file as the run's output plan.csv"},
      {"run '" + sc + "' --out '" + out_ + "' --junit '" + out_ + "/transition.mp4'", "the run's output transition.mp4"},
      {"run '" + sc + "' --out '" + out_ + "' --junit '" + out_ + "/summary.json'", "the run's output summary.json"},
      {"run '" + sc + "' --out '" + out_ + "' --junit '" + sc + "'", "is the scenario file"},
      {"run '" + sc + "' --out '" + out_ + "' --junit '" + dir_ + "/link.yaml'", "is the scenario file"},  // a symlink
      {"run '" + sc + "' --out '" + out_ + "' --junit '" + kModel + "'", "is the scenario's model"},
      {"sim '" + sc + "' --out '" + out_ + "' --plan '" + out_ + "/sim.csv'", "the simulation's output sim.csv"},
  };
  for (const Case& c : cases) {
    const CliResult r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    if (!c.message.empty()) {
      EXPECT_HAS(r.err, c.message);
    }
    EXPECT_EQ(r.err.find("[plan]"), std::string::npos) << "refused before any work: " << c.args;
    EXPECT_EQ(snapshot(out_), before) << c.args;
    EXPECT_EQ(slurp(sc), sc_text);
  }
  // tune --out onto its own scenario, and batch --plan onto its own output
  const std::string batch_sc = batchScenario();
  const std::string batch_text = slurp(batch_sc);
  CliResult r = run("tune '" + batch_sc + "' --out '" + batch_sc + "' --samples 1 --max-evals 1");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "--out '" + batch_sc + "' is the scenario file");
  EXPECT_EQ(slurp(batch_sc), batch_text);
  r = run("batch '" + batch_sc + "' --out '" + out_ + "' --plan '" + out_ + "/plan.csv' --samples 1");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "the batch's output plan.csv '" + out_ + "/plan.csv' is --plan");
  EXPECT_EQ(snapshot(out_), before);
  // the batch's report page is one of its outputs too
  r = run("batch '" + batch_sc + "' --out '" + out_ + "' --plan '" + out_ + "/report.html' --samples 1");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "the batch's output report.html '" + out_ + "/report.html' is --plan");
  EXPECT_EQ(snapshot(out_), before);
}

// ---- 3. output paths checked before the work ----

TEST_F(OutputHardening, UnusableOutputPathsAreNamedBeforeTheWork) {
  const std::string sc = scenario();
  const std::string batch_sc = batchScenario();
  fs::create_directories(dir_ + "/a_folder");
  std::ofstream(dir_ + "/a_file") << "x\n";
  fs::create_symlink(dir_ + "/nowhere/out", dir_ + "/dangling");
  struct Case {
    std::string args;
    int code;
    std::string message;
  };
  const std::string run_sc = "run '" + sc + "' ";
  const Case cases[] = {
      {run_sc + "--out ''", 2, "option --out needs a folder, got an empty string"},
      {run_sc + "--out '" + out_ + "' --junit ''", 2, "option --junit needs a file name, got an empty string"},
      {run_sc + "--out '" + out_ + "' --junit '" + dir_ + "/a_folder'", 5,
       dir_ + "/a_folder: --junit must be a file name, but this is a folder"},
      {run_sc + "--out '" + out_ + "' --junit /dev/null", 5, "--junit must be a regular file, but this is a device"},
      {run_sc + "--out '" + dir_ + "/a_file'", 5, dir_ + "/a_file: --out must be a folder, but this is an existing file"},
      {run_sc + "--out '" + dir_ + "/dangling'", 5,
       dir_ + "/dangling: --out is a symbolic link to '" + dir_ + "/nowhere/out', which does not exist"},
      {run_sc + "--out '" + out_ + "' --junit '" + dir_ + "/dangling'", 5, "--junit is a symbolic link to"},
      {run_sc + "--out '" + dir_ + "/a_file/out'", 5, "cannot create output folder: Not a directory ('" + dir_ + "/a_file' is a file)"},
      {"plan '" + sc + "' --out ''", 2, "option --out needs a folder, got an empty string"},
      {"plan '" + sc + "' --out '" + dir_ + "/a_file'", 5, "--out must be a folder, but this is an existing file"},
      {"sim '" + sc + "' --out '" + dir_ + "/dangling'", 5, "--out is a symbolic link to"},
      {"tune '" + batch_sc + "' --out '" + dir_ + "/a_folder'", 5, "--out must be a file name, but this is a folder"},
      {"tune '" + batch_sc + "' --out ''", 2, "option --out needs a file name, got an empty string"},
      {"batch '" + batch_sc + "' --out '" + dir_ + "/a_file'", 5, "--out must be a folder, but this is an existing file"},
      {"batch '" + batch_sc + "' --out ''", 2, "option --out needs a folder, got an empty string"},
  };
  for (const Case& c : cases) {
    const CliResult r = run(c.args);
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.err;
    EXPECT_HAS(r.err, c.message);
    EXPECT_EQ(r.err.find("File exists"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("[plan]"), std::string::npos) << "found before the work: " << c.args;
  }
  // nothing was written anywhere
  EXPECT_EQ(filesUnder(dir_), (std::set<std::string>{"a_file", "batch.yaml", "scenario.yaml", "stderr.txt"}));
  EXPECT_FALSE(fs::exists(out_));
  EXPECT_FALSE(fs::exists(dir_ + "/nowhere"));
}

// ---- 4. bounded derived counts ----

TEST_F(OutputHardening, TinyPlaybackSpeedsAreBoundedNamingTheOption) {
  const std::string sc = scenario();
  for (const char* speed : {"1e-9", "1e-5"}) {
    const CliResult r = run("run '" + sc + "' --out '" + out_ + "' --no-figures --speed " + speed);
    EXPECT_EQ(r.code, 2) << speed << ": " << r.err;
    EXPECT_HAS(r.err, "option --speed: a playback speed of " + std::string(speed == std::string("1e-9") ? "1e-09" : "1e-05"));
    EXPECT_HAS(r.err, "more than the limit of 108000 (an hour at 30 fps)");
    EXPECT_HAS(r.err, "--video-seconds");
    EXPECT_EQ(r.err.find("[sim]"), std::string::npos) << "bounded before the simulation";
    EXPECT_FALSE(fs::exists(out_)) << "bad input leaves no folder";
  }
  // the scenario's own render.speed is named as the key; --video-seconds shortens the video enough
  const std::string yaml_sc = scenario("slow.yaml", "render:\n  speed: 0.0001\n");
  CliResult r = run("run '" + yaml_sc + "' --out '" + out_ + "' --no-figures");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "render.speed: a playback speed of 0.0001 makes the video");
  r = run("run '" + yaml_sc + "' --out '" + out_ + "' --no-figures --width 64 --height 48 --video-seconds 1");
  EXPECT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("video").at("frames"), 31);  // 1 s at 30 fps, both ends included
}

TEST_F(OutputHardening, BatchAndTuneSizesAreBoundedNamingTheOptions) {
  const std::string sc = batchScenario();
  const std::string planned = dir_ + "/planned";
  ASSERT_EQ(run("plan '" + sc + "' --out '" + planned + "'").code, 0);
  const std::string plan = " --plan '" + planned + "/plan.csv'";
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      // 1e8 flights of ~10 s at the model's 2 ms step: 5e11 steps
      {"batch '" + sc + "' --out '" + out_ + "' --samples 100000000" + plan,
       "--samples 100000000 x 1 controller(s) flights of "},
      // 1e6 flights are 5e9 steps, but 1e8 trace points at 10 Hz
      {"batch '" + sc + "' --out '" + out_ + "' --samples 1000000" + plan, "altitude-trace points, more than the limit of 5e+07"},
      {"tune '" + sc + "' --out '" + dir_ + "/tuned.yaml' --samples 100000 --max-evals 100000" + plan,
       "--samples 100000 x (--max-evals 100000 + 2)"},
  };
  for (const Case& c : cases) {
    const CliResult r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_HAS(r.err, c.message);
    EXPECT_EQ(r.err.find("[batch] flying"), std::string::npos) << "refused before flying";
    EXPECT_TRUE(filesUnder(out_).empty());
    EXPECT_FALSE(fs::exists(dir_ + "/tuned.yaml"));
  }
}

// ---- 5. signals other than INT and TERM ----

TEST_F(OutputHardening, HangupPipeAndFileSizeLimitLeaveThePreviousRunComplete) {
  const std::string sc = scenario();
  const auto before = previousRun(sc);
  // SIGHUP during the video of a second run: a stop like SIGTERM
  fs::remove(log_);
  const pid_t pid = spawn("exec '" + kBinary + "' run '" + sc + "' --out '" + out_ +
                          "' --width 640 --height 360 --speed 0.5 >/dev/null 2>'" + log_ + "'");
  ASSERT_TRUE(waitFor(log_, "render ")) << slurp(log_);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, SIGHUP);
  EXPECT_EQ(exitCodeOf(pid), 130) << slurp(log_);
  EXPECT_HAS(slurp(log_), "tiltwing run: interrupted by SIGHUP during the video");
  EXPECT_HAS(slurp(log_), "the complete earlier run in " + out_ + " is kept as it was");
  EXPECT_EQ(snapshot(out_), before) << "the previous run, byte for byte, and nothing else (no temporary)";

  // stderr into a pipe whose reader goes away (`| head`): EPIPE is a clean stop
  const pid_t piped = spawn("set -o pipefail; '" + kBinary + "' run '" + sc + "' --out '" + out_ +
                            "' 2>&1 >/dev/null | head -c 40 >/dev/null; echo ${PIPESTATUS[0]} >'" + dir_ + "/rc.txt'");
  EXPECT_EQ(exitCodeOf(piped), 0);
  EXPECT_EQ(slurp(dir_ + "/rc.txt"), "130\n") << "tiltwing's own exit code";
  EXPECT_EQ(snapshot(out_), before);

  // a file-size limit (ulimit -f) with SIGXFSZ at its default: a write failure, not a killed process
  // 400 KiB hold plan.csv (~52 KB) and sim.csv (~210 KB) but not the lossless 720p video
  const CliResult r = run("run '" + sc + "' --out '" + out_ + "' --crf 0 --no-figures", "ulimit -f 400; exec ");
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_HAS(r.err, "transition.mp4");
  EXPECT_EQ(snapshot(out_), before);
}

TEST_F(OutputHardening, ATermAfterTheLastFileIsCompleteIsASuccess) {
  const std::string sc = scenario();
  // SIGTERM while the figures (which do not poll for a stop) are drawn: they are the last files
  const pid_t pid = spawn("exec '" + kBinary + "' run '" + sc + "' --out '" + out_ +
                          "' --width 64 --height 48 --speed 4 >/dev/null 2>'" + log_ + "'");
  ASSERT_TRUE(waitFor(log_, "[run] video ")) << slurp(log_);
  ::kill(pid, SIGTERM);
  const int code = exitCodeOf(pid);
  const std::string err = slurp(log_);
  EXPECT_EQ(code, 0) << err;
  EXPECT_EQ(err.find("interrupted during summary"), std::string::npos) << err;
  const nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("run").at("status"), "ok");
  EXPECT_EQ(filesUnder(out_).size(), 10u) << "plan, sim, video, 5 figures, report, summary";
}

// ---- 9. stale outputs of an earlier, different run ----

TEST_F(OutputHardening, StaleOutputsOfAnEarlierRunAreRemovedOrRefused) {
  const std::string a = scenario("a.yaml");
  CliResult r = run("run '" + a + "' --out '" + out_ + "' --no-video");
  ASSERT_EQ(r.code, 0) << r.err;
  // a new plan makes the simulation, the video and the figures of the earlier run stale
  const std::string b = scenario("b.yaml", "", "19");
  r = run("plan '" + b + "' --out '" + out_ + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv", "summary.json"}));
  nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("scenario_file"), b);
  EXPECT_FALSE(j.contains("tracking") || j.contains("run") || j.contains("checks"));
  const std::string b_plan = slurp(out_ + "/plan.csv");

  // a simulation of another plan into this folder would put sim.csv beside a plan it did not fly
  const std::string elsewhere = dir_ + "/elsewhere";
  r = run("plan '" + a + "' --out '" + elsewhere + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("sim '" + a + "' --plan '" + elsewhere + "/plan.csv' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "holds plan.csv of another run, not the plan flown");
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv", "summary.json"}));

  // the folder's own plan flown under its own scenario: the planner object stays beside the new
  // tracking one
  r = run("sim '" + b + "' --out '" + out_ + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("scenario_file"), b);
  EXPECT_TRUE(j.contains("planner") && j.contains("tracking"));
  EXPECT_FALSE(j.contains("run"));
  EXPECT_EQ(slurp(out_ + "/plan.csv"), b_plan);
  // ... and under another scenario file: the summary is that scenario's alone
  const std::string c = scenario("c.yaml", "", "19");
  r = run("sim '" + c + "' --out '" + out_ + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("scenario_file"), c);
  EXPECT_FALSE(j.contains("planner")) << "b.yaml's planner object is not c.yaml's";
  EXPECT_EQ(j.at("tracking").at("plan"), out_ + "/plan.csv");
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv", "sim.csv", "summary.json"}));
}

}  // namespace
}  // namespace tiltwing
