// `tiltwing run` end to end through the binary: the complete output folder of a passing CI scenario
// (MP4 and figures read back), a failing check (exit 1, JUnit read back), and every failure path:
// bad render settings and unknown metrics (2), planning (3), simulation (4), unwritable folder, full
// disk and OSMesa (5), interruption (130), each leaving complete files or none.
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <nlohmann/json.hpp>
#include <png.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "eval/run_report.h"
#include "planner/plan_csv.h"
#include "sim/sim_log.h"
#include "tests/support/cli_harness.h"
#include "tests/support/mp4_probe.h"

namespace tiltwing {
namespace {

namespace fs = std::filesystem;
using namespace test;

const std::string kBinary = TILTWING_BINARY;
const std::string kSource = TILTWING_SOURCE_DIR;
const std::string kModel = kSource + "/models/vahana.xml";

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);  // throws on a missing or half-written file
}

bool pngSize(const std::string& path, int* w, int* h) {
  png_image img;
  std::memset(&img, 0, sizeof(img));
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
  *w = static_cast<int>(img.width);
  *h = static_cast<int>(img.height);
  png_image_free(&img);
  return true;
}

// a JUnit file read back with libxml2: the suite's counts and, per test case, its failure message
struct Junit {
  bool parsed = false;
  std::string tests, failures, errors;
  std::vector<std::string> names, failure_messages, error_messages;
};

std::string prop(xmlNodePtr n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return s;
}

bool named(xmlNodePtr n, const char* name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

Junit readJunit(const std::string& path) {
  Junit j;
  xmlDocPtr doc = xmlReadFile(path.c_str(), nullptr, XML_PARSE_NONET);
  if (!doc) return j;
  xmlNodePtr root = xmlDocGetRootElement(doc);
  for (xmlNodePtr s = root ? root->children : nullptr; s; s = s->next) {
    if (!named(s, "testsuite")) continue;
    j.parsed = true;
    j.tests = prop(s, "tests");
    j.failures = prop(s, "failures");
    j.errors = prop(s, "errors");
    for (xmlNodePtr c = s->children; c; c = c->next) {
      if (!named(c, "testcase")) continue;
      j.names.push_back(prop(c, "name"));
      std::string failure, error;
      for (xmlNodePtr f = c->children; f; f = f->next) {
        if (named(f, "failure")) failure = prop(f, "message");
        if (named(f, "error")) error = prop(f, "message");
      }
      j.failure_messages.push_back(failure);
      j.error_messages.push_back(error);
    }
  }
  xmlFreeDoc(doc);
  return j;
}

class CliRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir(testScratchPath("cli_run_"));
    out_ = dir_ + "/out";
  }
  // runs the binary through the shell; `prefix` goes before it (environment, ulimit)
  CliResult run(const std::string& args, const std::string& prefix = "") {
    return runTiltwing(args, dir_ + "/stderr.txt", prefix);
  }
  // a short forward transition (120 m to 20 m/s: ~9 s of flight) with a small video
  std::string scenario(const std::string& extra = "", const std::string& length = "120") {
    const std::string file = dir_ + "/scenario.yaml";
    std::ofstream(file) << "name: short\naircraft: " << kModel << "\npath:\n  type: level\n  length_m: " << length
                        << "\nmesh:\n  steps: 240\nboundary:\n  V0_mps: 0.5\n  Vf_mps: 20\n  iw0_deg: 75\n"
                        << "render:\n  width: 320\n  height: 180\n  fps: 10\n  figure_size: [800, 500]\n"
                        << extra;
    return file;
  }
  std::string dir_, out_;
};

TEST_F(CliRun, ForwardCiWritesEveryArtifactAndPasses) {
  const CliResult r = run("run " + kSource + "/scenarios/forward_ci.yaml --out " + out_ + " --junit " + out_ + "/junit.xml");
  ASSERT_EQ(r.code, 0) << r.err;
  // one line per stage with its time, and the render's progress bar
  for (const char* s : {"[run] plan ", "[run] sim ", "[run] video ", "[run] figures ", "render ", "100% 82/82",
                        "verdict: PASS (all 10 checks passed)", "[run] done in "}) {
    EXPECT_NE(r.err.find(s), std::string::npos) << s << "\n" << r.err;
  }
  const std::set<std::string> expected = {"plan.csv",
                                          "sim.csv",
                                          "transition.mp4",
                                          "report.html",
                                          "summary.json",
                                          "junit.xml",
                                          "figures/fig3_time_histories.png",
                                          "figures/fig4_path_thrust.png",
                                          "figures/fig5_tube.png",
                                          "figures/fig6_objective.png",
                                          "figures/sim_vs_plan.png"};
  EXPECT_EQ(filesUnder(out_), expected);

  const nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("scenario"), "forward_ci");
  EXPECT_EQ(j.at("planner").at("status"), "solved");
  EXPECT_EQ(j.at("tracking").at("status"), "ok");
  EXPECT_EQ(j.at("tracking").at("controller"), "tvlqr");
  const auto& run_obj = j.at("run");
  EXPECT_EQ(run_obj.at("status"), "ok");
  EXPECT_EQ(run_obj.at("exit_code"), 0);
  EXPECT_TRUE(run_obj.at("failed_stage").is_null());
  std::vector<std::string> stages;
  for (const auto& s : run_obj.at("stages")) {
    stages.push_back(s.at("stage"));
    EXPECT_EQ(s.at("status"), "ok");
    EXPECT_GT(s.at("wall_s").get<double>(), 0) << s.at("stage");
    // the plan stage's wall time includes the planner's own
    if (s.at("stage") == "plan") {
      EXPECT_GE(s.at("wall_s").get<double>(), j.at("planner").at("time_s").at("total").get<double>() * (1 - 1e-9));
    }
  }
  EXPECT_EQ(stages, (std::vector<std::string>{"plan", "sim", "video", "figures", "report", "summary"}));
  EXPECT_EQ(j.at("checks").at("verdict"), "pass");
  EXPECT_EQ(j.at("checks").at("total"), 10);

  // the artifacts object lists exactly the files in the folder, with paths that exist
  std::set<std::string> listed;
  const auto& a = j.at("artifacts");
  for (const char* k : {"plan_csv", "sim_csv", "video", "report", "summary", "junit"}) {
    ASSERT_TRUE(a.contains(k)) << k;
    listed.insert(fs::relative(a.at(k).get<std::string>(), out_).string());
  }
  ASSERT_EQ(a.at("figures").size(), 5u);
  for (const auto& f : a.at("figures").items()) {
    const std::string path = f.value();
    EXPECT_EQ(fs::path(path).stem().string(), f.key());
    listed.insert(fs::relative(path, out_).string());
    int w = 0, h = 0;
    ASSERT_TRUE(pngSize(path, &w, &h)) << path;
    EXPECT_EQ(w, 1200);  // render.figure_size of forward_ci.yaml
    EXPECT_EQ(h, 750);
  }
  EXPECT_EQ(listed, expected);

  // the report embeds that very video, and names the verdict
  {
    std::ifstream rf(out_ + "/report.html", std::ios::binary), vf(out_ + "/transition.mp4", std::ios::binary);
    const std::string report((std::istreambuf_iterator<char>(rf)), std::istreambuf_iterator<char>());
    const std::string video((std::istreambuf_iterator<char>(vf)), std::istreambuf_iterator<char>());
    const std::string tag = "src=\"data:video/mp4;base64,";
    const size_t at = report.find(tag);
    ASSERT_NE(at, std::string::npos);
    const size_t end = report.find('"', at + tag.size());
    EXPECT_EQ(end - at - tag.size(), (video.size() + 2) / 3 * 4);  // base64 length of the whole file
    EXPECT_EQ(report.substr(at + tag.size(), 8), base64Encode(video.substr(0, 6)));
    EXPECT_NE(report.find("<span class=\"verdict pass\">PASS</span>"), std::string::npos);
  }

  // the video: H.264 at the scenario's size; frames = flight time / playback speed * fps, both ends
  const test::Mp4Probe p = test::probeMp4(out_ + "/transition.mp4");
  EXPECT_EQ(p.codec, AV_CODEC_ID_H264);
  EXPECT_EQ(p.width, 960);
  EXPECT_EQ(p.height, 540);
  const auto& v = j.at("video");
  EXPECT_EQ(p.packets, v.at("frames").get<int>());
  EXPECT_DOUBLE_EQ(v.at("playback_speed").get<double>(), 4);
  const double flight_s = j.at("tracking").at("duration_s").get<double>();
  EXPECT_NEAR(p.packets, flight_s / 4 * 15 + 1, 2);
  EXPECT_NEAR(p.duration_s, p.packets / 15.0, 1e-6);

  // plan.csv and sim.csv read back completely
  const Plan plan = readPlanCsv(out_ + "/plan.csv");
  EXPECT_NEAR(plan.v.back(), 40, 1e-6);
  const SimLog log = readSimCsv(out_ + "/sim.csv");
  EXPECT_NEAR(log.t.back(), flight_s, 0.02);

  const Junit ju = readJunit(out_ + "/junit.xml");
  ASSERT_TRUE(ju.parsed);
  EXPECT_EQ(ju.tests, "10");
  EXPECT_EQ(ju.failures, "0");
  EXPECT_EQ(ju.names.size(), 10u);
}

TEST_F(CliRun, FailedCheckExitsOneWithATableAndAJunitReport) {
  const std::string junit = dir_ + "/reports/junit.xml";  // the folder does not exist yet
  const CliResult r = run("run " + kSource + "/scenarios/ci_failing.yaml --out " + out_ + " --junit " + junit);
  ASSERT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("FAIL   tracking.max_alt_dev_m <= 0.5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("PASS   planner.duration_s <= 30"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("verdict: FAIL (3 of 5 checks failed)"), std::string::npos) << r.err;
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv", "sim.csv", "report.html", "summary.json"}));  // render off

  const nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("run").at("status"), "checks_failed");
  EXPECT_EQ(j.at("run").at("exit_code"), 1);
  EXPECT_TRUE(j.at("run").at("failed_stage").is_null()) << "every stage succeeded";
  const auto& c = j.at("checks");
  EXPECT_EQ(c.at("verdict"), "fail");
  EXPECT_EQ(c.at("failed"), 3);
  const double alt_dev = j.at("tracking").at("max_alt_dev_m");
  EXPECT_GT(alt_dev, 0.5);
  EXPECT_DOUBLE_EQ(c.at("results")[0].at("value").get<double>(), alt_dev);
  EXPECT_EQ(j.at("artifacts").at("junit"), junit);

  const Junit ju = readJunit(junit);
  ASSERT_TRUE(ju.parsed) << slurp(junit);
  EXPECT_EQ(ju.tests, "5");
  EXPECT_EQ(ju.failures, "3");
  EXPECT_EQ(ju.errors, "0");
  ASSERT_EQ(ju.names.size(), 5u);
  EXPECT_EQ(ju.names[0], "max_alt_dev_m <= 0.5 [tracking.max_alt_dev_m]");
  char measured[64];
  std::snprintf(measured, sizeof(measured), "tracking.max_alt_dev_m: %.6g > 0.5", alt_dev);
  EXPECT_EQ(ju.failure_messages[0], measured);
  EXPECT_EQ(ju.failure_messages[3], "");  // abs(final_speed_err_mps) <= 1 passes
  EXPECT_EQ(ju.failure_messages[4], "");
}

TEST_F(CliRun, BadRenderSettingsAreExitTwoNamingTheKey) {
  CliResult r = run("run " + scenario("  camera: drone\n") + " --out " + out_);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("scenario.yaml:17: key 'render.camera': unknown camera 'drone'"), std::string::npos) << r.err;
  r = run("run " + scenario("  crf: 60\n") + " --out " + out_);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("key 'render.crf': must be in [0, 51], got 60"), std::string::npos) << r.err;
  // the command line's overrides name their option
  r = run("run " + scenario() + " --out " + out_ + " --width 333");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("option --width: render.width: must be even"), std::string::npos) << r.err;
  r = run("run " + scenario() + " --out " + out_ + " --fps 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("option --fps: render.fps"), std::string::npos) << r.err;
  r = run("run " + scenario() + " --out " + out_ + " --video-seconds -3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("option --video-seconds: render.max_duration_s"), std::string::npos) << r.err;
  r = run("run " + scenario() + " --out " + out_ + " --speed 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("option --speed expects 'auto' or a positive playback factor"), std::string::npos) << r.err;
  r = run("run " + scenario() + " --out " + out_ + " --camera top");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("option --camera: render.camera: unknown camera 'top'"), std::string::npos) << r.err;
  r = run("run " + scenario() + " --out " + out_ + " --samples 32");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("option --samples: render.samples: must be in [0, 16], got 32"), std::string::npos) << r.err;
  r = run("run " + scenario() + " --out " + out_ + " --fxaa --no-fxaa");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("options --fxaa and --no-fxaa contradict each other"), std::string::npos) << r.err;
  r = run("run " + scenario("  fxaa: maybe\n") + " --out " + out_);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("key 'render.fxaa'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out_)) << "bad input must not create the output folder";
}

TEST_F(CliRun, UnknownCheckMetricIsExitTwoBeforePlanning) {
  const CliResult r = run("run " + scenario("checks:\n  - max_alt_dev_m <= 5\n  - max_alpha_e <= 15\n") + " --out " +
                          out_ + " --junit " + dir_ + "/junit.xml");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("scenario.yaml:19: key 'checks[1]': check 'max_alpha_e <= 15': unknown metric 'max_alpha_e'"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean tracking.max_alpha_e_deg?"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("[plan]"), std::string::npos) << "the scenario must be refused at load time";
  EXPECT_FALSE(fs::exists(out_));
  EXPECT_FALSE(fs::exists(dir_ + "/junit.xml"));
}

TEST_F(CliRun, UnwritableOutputFolderIsExitFiveWithNothingWritten) {
  std::ofstream(dir_ + "/blocker") << "a file where the output folder should go\n";
  CliResult r = run("run " + scenario() + " --out " + dir_ + "/blocker/out");
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_NE(r.err.find("blocker/out: cannot create output folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("[plan]"), std::string::npos) << "refused before planning";
  EXPECT_EQ(filesUnder(dir_), (std::set<std::string>{"blocker", "scenario.yaml", "stderr.txt"}));
  // a JUnit file that cannot be written is refused up front too
  r = run("run " + scenario() + " --out " + out_ + " --junit " + dir_ + "/blocker/junit.xml");
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_TRUE(filesUnder(out_).empty());
  if (::geteuid() != 0) {  // root writes into read-only folders
    fs::create_directories(dir_ + "/ro");
    fs::permissions(dir_ + "/ro", fs::perms::owner_read | fs::perms::owner_exec);
    r = run("run " + scenario() + " --out " + dir_ + "/ro");
    EXPECT_EQ(r.code, 5) << r.err;
    EXPECT_NE(r.err.find("not writable"), std::string::npos) << r.err;
    EXPECT_TRUE(filesUnder(dir_ + "/ro").empty());
  }
}

TEST_F(CliRun, FullDiskDuringTheVideoKeepsOnlyCompleteFiles) {
  // a file size limit stands in for a full disk: with SIGXFSZ ignored, writes beyond it fail (EFBIG).
  // 400 KiB holds plan.csv (~52 KB) and sim.csv (~210 KB) but not the lossless video (~930 KB).
  const CliResult r = run("run " + scenario() + " --out " + out_ + " --crf 0 --no-figures",
                          "trap '' XFSZ; ulimit -f 400; exec ");
  ASSERT_EQ(r.code, 5) << r.err;
  EXPECT_NE(r.err.find("transition.mp4"), std::string::npos) << r.err;
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv", "sim.csv", "summary.json"}));
  const nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("run").at("status"), "failed");
  EXPECT_EQ(j.at("run").at("failed_stage"), "video");
  EXPECT_EQ(j.at("run").at("exit_code"), 5);
  EXPECT_FALSE(j.at("artifacts").contains("video"));
  EXPECT_TRUE(j.at("artifacts").contains("sim_csv"));
  // what was kept is complete
  EXPECT_NO_THROW(readPlanCsv(out_ + "/plan.csv"));
  EXPECT_NO_THROW(readSimCsv(out_ + "/sim.csv"));
}

TEST_F(CliRun, PlanningFailureIsExitThreeAndTheSummarySaysSo) {
  // 0.5 -> 20 m/s at 0.3 g needs 68 m: a 50 m path cannot be planned
  const CliResult r = run("run " + scenario("checks:\n  - max_alt_dev_m <= 5\n", "50") + " --out " + out_ +
                          " --junit " + out_ + "/junit.xml");
  ASSERT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"summary.json", "junit.xml"}));
  const nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("run").at("failed_stage"), "plan");
  EXPECT_EQ(j.at("run").at("exit_code"), 3);
  EXPECT_NE(j.at("planner").at("status"), "solved");
  EXPECT_EQ(j.at("checks").at("verdict"), "not_evaluated");
  const Junit ju = readJunit(out_ + "/junit.xml");
  ASSERT_TRUE(ju.parsed);
  EXPECT_EQ(ju.errors, "1");
  EXPECT_EQ(ju.error_messages.at(0), "not evaluated: the run stopped in its plan stage");
}

TEST_F(CliRun, SimulationFailureIsExitFourAndLeavesNoFileOfAnEarlierRun) {
  // a previous run's files must not survive next to this run's
  fs::create_directories(out_ + "/figures");
  for (const char* f : {"sim.csv", "transition.mp4", "figures/sim_vs_plan.png", "summary.json"}) {
    std::ofstream(out_ + "/" + f) << "stale\n";
  }
  std::ofstream(out_ + "/notes.txt") << "not ours\n";
  const CliResult r = run("run " + scenario("sim:\n  max_deviation_m: 1\n") + " --out " + out_);
  ASSERT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("simulation failed (diverged)"), std::string::npos) << r.err;
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv", "summary.json", "notes.txt"}));
  const nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("run").at("failed_stage"), "sim");
  EXPECT_EQ(j.at("run").at("exit_code"), 4);
  EXPECT_EQ(j.at("tracking").at("status"), "diverged");
  EXPECT_EQ(j.at("artifacts").at("plan_csv"), out_ + "/plan.csv");
  EXPECT_NO_THROW(readPlanCsv(out_ + "/plan.csv"));
}

TEST_F(CliRun, GlContextFailureIsExitFiveNamingOsmesa) {
  const CliResult r = run("run " + scenario() + " --out " + out_, "LD_PRELOAD='" + std::string(TILTWING_FAKE_OSMESA) + "' ");
  ASSERT_EQ(r.code, 5) << r.err;
  EXPECT_NE(r.err.find("error: OSMesa: OSMesaCreateContextExt failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--no-video --no-figures skips them"), std::string::npos) << r.err;
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv", "sim.csv", "summary.json"}));
  const nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("run").at("failed_stage"), "video");
  EXPECT_NE(j.at("run").at("message").get<std::string>().find("OSMesa"), std::string::npos);
}

// starts a slow render (720p at half speed) and sends `sig` once a few frames are encoded; returns
// the wait status
int signalDuringTheVideo(const std::string& scenario, const std::string& out, const std::string& log, int sig) {
  const std::string cmd = "exec '" + kBinary + "' run '" + scenario + "' --out '" + out +
                          "' --width 1280 --height 720 --speed 0.5 --no-figures >/dev/null 2>'" + log + "'";
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // the render's progress bar, then a few frames
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (slurp(log).find("render ") == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ::kill(pid, sig);
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  return status;
}

TEST_F(CliRun, InterruptDuringTheVideoExits130WithoutPartialFiles) {
  const std::string log = dir_ + "/stderr.txt";
  const int status = signalDuringTheVideo(scenario(), out_, log, SIGINT);
  const std::string err = slurp(log);
  ASSERT_TRUE(WIFEXITED(status)) << err;
  EXPECT_EQ(WEXITSTATUS(status), 130) << err;
  EXPECT_NE(err.find("tiltwing run: interrupted by SIGINT during the video"), std::string::npos) << err;
  const std::set<std::string> files = filesUnder(out_);
  EXPECT_FALSE(anyTemporary(files));
  EXPECT_EQ(files, (std::set<std::string>{"plan.csv", "sim.csv", "summary.json"}));
  const nlohmann::json j = readJson(out_ + "/summary.json");
  EXPECT_EQ(j.at("run").at("status"), "interrupted");
  EXPECT_EQ(j.at("run").at("failed_stage"), "video");
  EXPECT_EQ(j.at("run").at("exit_code"), 130);
  EXPECT_FALSE(j.at("artifacts").contains("video"));
}

TEST_F(CliRun, KilledRunLeavesAnIncompleteSummaryAndTheNextRunClearsItsTemporary) {
  const std::string log = dir_ + "/stderr.txt";
  const int status = signalDuringTheVideo(scenario(), out_, log, SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status)) << slurp(log);
  // nothing can clean up after SIGKILL: the run's staging folder stays, with the video's temporary
  // under its temporary name; nothing of it was moved into the output folder itself
  std::string staging;
  for (const auto& e : fs::directory_iterator(out_)) {
    EXPECT_EQ(e.path().filename().string().compare(0, 9, ".staging."), 0) << e.path();
    staging = e.path().filename().string();
  }
  ASSERT_FALSE(staging.empty());
  std::set<std::string> files = filesUnder(out_ + "/" + staging);
  EXPECT_TRUE(anyTemporary(files));
  EXPECT_TRUE(files.count("plan.csv") && files.count("sim.csv") && files.count("summary.json"));
  EXPECT_FALSE(files.count("transition.mp4"));
  const nlohmann::json j = readJson(out_ + "/" + staging + "/summary.json");
  EXPECT_EQ(j.at("run").at("status"), "incomplete");
  EXPECT_EQ(j.at("run").at("current_stage"), "video");
  EXPECT_TRUE(j.at("run").at("exit_code").is_null());
  // the next run into the folder removes it
  const CliResult r = run("run " + scenario() + " --out " + out_ + " --no-video --no-figures");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(filesUnder(out_), (std::set<std::string>{"plan.csv", "sim.csv", "report.html", "summary.json"}));
  EXPECT_FALSE(fs::exists(out_ + "/" + staging));
}

}  // namespace
}  // namespace tiltwing
