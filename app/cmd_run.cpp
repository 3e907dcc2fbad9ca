// tiltwing run SCENARIO [--out DIR] [--controller NAME] [--junit FILE] [render options]
//
// The main job: plan, simulate, render the video and the figures, evaluate the checks, summarise.
// Every file is written atomically into a staging folder inside the output folder (DIR/.staging.PID),
// which is moved into place when the run ends: the folder never mixes two runs. A failing stage
// writes summary.json naming the failed stage and exits with that stage's code (docs/run.md); its
// complete files replace the folder's contents only if the folder did not hold a complete earlier
// run, which a failed or interrupted run leaves as it was.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <unistd.h>

#include "common/decimal_number.h"
#include "eval/checks.h"
#include "app/cli.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/output_paths.h"
#include "eval/junit_report.h"
#include "eval/run_report.h"
#include "eval/plan_stage.h"
#include "eval/sim_stage.h"
#include "sim/plugin_controller.h"
#include "eval/summary.h"
#include "common/atomic_file.h"
#include "common/cancellation.h"
#include "common/output_lock.h"
#include "planner/plan_csv.h"
#include "render/figures.h"
#include "render/gl_context.h"
#include "render/video_renderer.h"
#include "sim/aircraft_loader.h"
#include "sim/controller_registry.h"

namespace tiltwing {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

// ---- command-line overrides of the render section ----

// CLI option for each field validateVideoSettings() may name
const char* optionFor(const std::string& field) {
  if (field == "width") return "--width";
  if (field == "height") return "--height";
  if (field == "fps") return "--fps";
  if (field == "camera") return "--camera";
  if (field == "speed") return "--speed";
  if (field == "max_duration_s") return "--video-seconds";
  if (field == "crf") return "--crf";
  if (field == "samples") return "--samples";
  return nullptr;
}

void applyRenderOptions(const CliArgs& cli, RenderSettings* r) {
  VideoSettings& v = r->video_settings;
  if (cli.has("--no-video")) r->video = false;
  if (cli.has("--no-figures")) r->figures = false;
  // wide limits here; validateVideoSettings() below holds the real ranges
  constexpr long kAny = 1000000000L;
  v.width = static_cast<int>(cli.integer("--width", v.width, -kAny, kAny));
  v.height = static_cast<int>(cli.integer("--height", v.height, -kAny, kAny));
  v.fps = static_cast<int>(cli.integer("--fps", v.fps, -kAny, kAny));
  v.crf = static_cast<int>(cli.integer("--crf", v.crf, -kAny, kAny));
  v.samples = static_cast<int>(cli.integer("--samples", v.samples, -kAny, kAny));
  if (cli.has("--fxaa") && cli.has("--no-fxaa")) throw UsageError("options --fxaa and --no-fxaa contradict each other");
  if (cli.has("--fxaa")) v.fxaa = true;
  if (cli.has("--no-fxaa")) v.fxaa = false;
  v.camera = cli.value("--camera", v.camera);
  if (cli.has("--speed")) {
    const std::string text = cli.value("--speed");
    double f = 0;
    if (text != "auto" && (parseDecimal(text, &f) != DecimalStatus::Ok || !(f > 0))) {
      throw UsageError("option --speed expects 'auto' or a positive playback factor (2 = twice real time), got '" +
                       text + "'");
    }
    v.speed = f;  // 0: auto; the upper limit is validateVideoSettings()'s
  }
  v.max_duration_s = cli.number("--video-seconds", v.max_duration_s, -1e12, 1e12);
  try {
    validateVideoSettings(v);
  } catch (const RenderSettingsError& e) {
    const std::string msg = e.what();
    const size_t colon = msg.find(": ");
    const bool named = msg.compare(0, 7, "render.") == 0 && colon != std::string::npos;
    const std::string field = named ? msg.substr(7, colon - 7) : "";
    const char* opt = optionFor(field);
    if (opt && cli.has(opt)) throw UsageError("option " + std::string(opt) + ": " + msg);
    throw;  // the scenario's own values were validated when it was read
  }
}

// ---- one run ----

std::vector<IterationPoint> toIterationPoints(const std::vector<IterationRecord>& records) {
  std::vector<IterationPoint> out;
  for (const IterationRecord& r : records) out.push_back({r.outer, r.inner, r.objective, r.tube_width_max_deg});
  return out;
}

/// A stage's own outcome that ends the run with `code` (planning or simulation failed).
struct StageFailure : std::runtime_error {
  StageFailure(int c, const std::string& m) : std::runtime_error(m), code(c) {}
  int code;
};

/// The state of one `tiltwing run`: what has been written, how long each stage took, and how to
/// record a failure.
class Run {
 public:
  Run(const Scenario& sc, const std::string& out, const std::string& junit, const ControllerSettings& controller,
      const RenderSettings& render, const std::string& speed_name)
      : sc_(sc), out_(out), junit_(junit), controller_(controller), render_(render), speed_name_(speed_name) {
    summary_["scenario"] = sc.name;
    summary_["scenario_file"] = sc.file;
    artifacts_ = nlohmann::json::object();
    stages_ = nlohmann::json::array();
    staging_ = (fs::path(out_) / (".staging." + std::to_string(::getpid()))).string();
  }
  ~Run() { discardStaging(); }
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  /// The whole run, holding the output folder's lock (`wait`: for another writer to finish).
  int execute(bool wait);

  /// Every file the run may write or remove (its outputs, the JUnit file last), for the collision check.
  std::vector<NamedPath> outputs() const;

 private:
  // final names (recorded in summary.json) and the staging names they are written to
  std::string file(const std::string& name) const { return (fs::path(out_) / name).string(); }
  std::string staged(const std::string& name) const { return (fs::path(staging_) / name).string(); }
  std::string figureFile(const std::string& stem) const { return file("figures/" + stem + ".png"); }
  /// The run's outputs inside the folder, relative to it; summary.json last.
  static std::vector<std::string> folderOutputs();
  /// Whether the folder holds a complete earlier output (a summary.json not marking a failed run).
  bool previousComplete() const;
  /// Removes what killed runs left: staging folders and temporaries of the run's outputs.
  void removeLeftovers();
  /// Moves the staged files into the folder, removing the earlier run's files this run did not make.
  void publish();
  void discardStaging();
  /// Starts a stage; `persist` also writes the summary so far to disk, marked incomplete.
  void beginStage(const char* name, bool persist);
  void endStage(const std::string& detail);
  nlohmann::json runObject(const std::string& status, int code, const std::string& message,
                           const nlohmann::json& extra_stage = nlohmann::json()) const;
  /// Runs a stage's body; a failure is recorded (fail()) and its exit code returned, else -1.
  template <class Body>
  int guarded(Body&& body);
  int fail(int code, const std::string& message);
  void writeJunitIfAsked();
  void renderVideoStage(const mjModel* model, const Plan& plan, const FlightLog& log);
  void figuresStage(const PlanResult& plan, const FlightLog& log);
  void reportStage(const Plan& plan, const FlightLog& log);

  const Scenario& sc_;
  std::string out_, junit_;
  ControllerSettings controller_;
  RenderSettings render_;
  std::string speed_name_;  // "option --speed" or "render.speed", for the frame-count bound
  std::string staging_;     // DIR/.staging.PID
  bool keep_previous_ = false;  // a failure leaves the earlier complete run in place
  Clock::time_point start_ = Clock::now(), stage_start_;
  std::string stage_;
  nlohmann::json summary_, artifacts_, stages_;
  std::vector<CheckResult> results_;
  bool evaluated_ = false;
};

std::vector<std::string> Run::folderOutputs() { return runFolderFiles(); }

std::vector<NamedPath> Run::outputs() const {
  std::vector<NamedPath> v;
  for (const std::string& f : folderOutputs()) v.push_back({file(f), "the run's output " + f});
  if (!junit_.empty()) v.push_back({junit_, "--junit"});
  return v;
}

bool Run::previousComplete() const {
  const nlohmann::json j = readSummary(out_);
  if (j.empty()) return false;  // none, or not a summary
  if (!j.contains("run")) return true;  // written by `tiltwing plan` or `tiltwing sim`
  const nlohmann::json& r = j["run"];
  return r.is_object() && r.contains("status") && (r["status"] == "ok" || r["status"] == "checks_failed");
}

// we hold the folder's lock, so any staging folder or temporary here is a killed run's (SIGKILL,
// power loss)
void Run::removeLeftovers() {
  std::vector<std::string> stale;
  for (const std::string& dir : {out_, file("figures")}) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      const bool is_dir = it->is_directory(ec);
      if (dir == out_ && is_dir && name.compare(0, 9, ".staging.") == 0) {
        stale.push_back(it->path().string());
        continue;
      }
      const size_t tmp = name.find(".tmp.");
      if (tmp == std::string::npos || name.find_first_not_of("0123456789", tmp + 5) != std::string::npos) continue;
      for (const std::string& f : folderOutputs()) {
        if (fs::path(file(f)).parent_path() == it->path().parent_path() && fs::path(f).filename() == name.substr(0, tmp)) {
          stale.push_back(it->path().string());
        }
      }
    }
  }
  for (const std::string& f : stale) {
    std::error_code ec;
    fs::remove_all(f, ec);
    if (ec) throw OutputError(f + ": cannot remove a killed run's leftover: " + ec.message());
  }
}

// each rename is atomic; summary.json, the index of the folder, goes last
void Run::publish() {
  for (const std::string& f : folderOutputs()) {
    std::error_code ec;
    if (fs::exists(staged(f), ec)) {
      if (f.compare(0, 8, "figures/") == 0) ensureOutputDir(file("figures"));
      commitRename(staged(f), file(f));
    } else {
      fs::remove(file(f), ec);  // the earlier run's: it must not sit beside this run's files
      if (ec) throw OutputError(file(f) + ": cannot remove the previous run's file: " + ec.message());
    }
  }
  std::error_code ec;
  fs::remove(file("figures"), ec);  // only if empty: it may hold the user's files
  discardStaging();
}

void Run::discardStaging() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void Run::beginStage(const char* name, bool persist) {
  stage_ = name;
  stage_start_ = Clock::now();
  // a stop requested during a stage that does not poll (the figures) is honoured here; but once
  // every file of the flight is complete, only the report page (made from them in milliseconds) and
  // the summary are left, and the run finishes them and succeeds
  if (stage_ != "summary" && stage_ != "report") throwIfCancelled(name);
  if (!persist) return;
  // on disk between stages, so that even a crash (or kill -9) leaves a summary saying how far it got
  nlohmann::json s = summary_;
  s["run"] = runObject("incomplete", 0,
                       "the run had not finished: it was in its " + stage_ + " stage when this was written");
  s["checks"] = checksSummary(sc_.checks, results_, evaluated_ ? "" : "the run had not finished");
  nlohmann::json a = artifacts_;
  a["summary"] = file("summary.json");
  s["artifacts"] = a;
  writeSummary(staging_, s);
}

void Run::endStage(const std::string& detail) {
  const double s = seconds(stage_start_);
  stages_.push_back({{"stage", stage_}, {"status", "ok"}, {"wall_s", jsonNumber(s)}});
  char line[512];
  std::snprintf(line, sizeof(line), "[run] %-8s %7.2f s  %s", stage_.c_str(), s, detail.c_str());
  std::cerr << line << std::endl;
}

nlohmann::json Run::runObject(const std::string& status, int code, const std::string& message,
                              const nlohmann::json& extra_stage) const {
  nlohmann::json r;
  r["status"] = status;
  r["exit_code"] = status == "incomplete" ? nlohmann::json() : nlohmann::json(code);  // not exited yet
  const bool stopped = status == "failed" || status == "interrupted";
  r["failed_stage"] = stopped ? nlohmann::json(stage_) : nlohmann::json();
  if (status == "incomplete") r["current_stage"] = stage_;
  if (!message.empty()) r["message"] = message;
  r["controller"] = toString(controller_.type);
  r["stages"] = stages_;
  if (!extra_stage.is_null()) r["stages"].push_back(extra_stage);
  if (status != "incomplete") r["wall_s"] = jsonNumber(seconds(start_));
  return r;
}

void Run::writeJunitIfAsked() {
  if (junit_.empty()) return;
  JunitRun j;
  j.suite = "tiltwing." + sc_.name;
  j.scenario_file = sc_.file;
  j.controller = toString(controller_.type);
  j.time_s = seconds(start_);
  if (!evaluated_) j.not_evaluated = "the run stopped in its " + stage_ + " stage";
  writeJunit(junit_, j, sc_.checks, results_);
  artifacts_["junit"] = junit_;
}

// records the failure of the current stage in summary.json (best effort) and returns `code`
int Run::fail(int code, const std::string& message) {
  const char* outcome = code == kExitInterrupted ? "interrupted" : "failed";
  stages_.push_back({{"stage", stage_}, {"status", outcome}, {"wall_s", jsonNumber(seconds(stage_start_))}});
  std::cerr << (code == kExitInterrupted ? "tiltwing run: " : "error: ") << message << "\n";
  if (evaluated_) printCheckTable(results_, std::cerr);
  try {
    writeJunitIfAsked();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
  const bool stopped = code == kExitInterrupted;
  summary_["run"] = runObject(stopped ? "interrupted" : "failed", code, message);
  summary_["checks"] = checksSummary(sc_.checks, results_,
                                     evaluated_ ? "" : "the run " + std::string(stopped ? "was interrupted in" : "failed in") +
                                                           " its " + stage_ + " stage");
  artifacts_["summary"] = file("summary.json");
  summary_["artifacts"] = artifacts_;
  try {
    ensureOutputDir(staging_);
    writeSummary(staging_, summary_);
    if (keep_previous_) {
      discardStaging();
      std::cerr << "[run] " << stage_ << (stopped ? " interrupted" : " failed") << " (exit " << code
                << "); the complete earlier run in " << out_ << " is kept as it was, this run's files are discarded\n";
    } else {
      publish();
      std::cerr << "[run] " << stage_ << (stopped ? " interrupted" : " failed") << " (exit " << code
                << "); kept the complete files of earlier stages; " << file("summary.json") << " records it\n";
    }
  } catch (const std::exception& e) {
    discardStaging();
    std::cerr << "error: " << e.what() << " (no summary.json)\n";
  }
  return code;
}

void Run::renderVideoStage(const mjModel* model, const Plan& plan, const FlightLog& log) {
  beginStage("video", true);
  VideoSettings vs = render_.video_settings;
  vs.controller = toString(controller_.type);
  const std::string path = file("transition.mp4");
  const VideoReport v = renderVideo(model, plan, log, vs, staged("transition.mp4"));
  artifacts_["video"] = path;
  summary_["video"] = {{"path", path},
                       {"frames", v.frames},
                       {"duration_s", jsonNumber(v.duration_s)},
                       {"playback_speed", jsonNumber(v.speed)},
                       {"width", vs.width},
                       {"height", vs.height},
                       {"fps", vs.fps},
                       {"camera", vs.camera},
                       {"crf", vs.crf},
                       {"samples", vs.samples},
                       {"fxaa", vs.fxaa},
                       {"render_fps", jsonNumber(v.fps)},
                       {"wall_s", jsonNumber(v.wall_s)}};
  endStage(std::to_string(v.frames) + " frames, " + fmt("%.1f", v.duration_s) + " s of video at " +
           fmt("%g", v.speed) + "x (" + fmt("%.1f", v.fps) + " frames/s) -> " + path);
}

void Run::figuresStage(const PlanResult& r, const FlightLog& log) {
  beginStage("figures", true);
  const std::string dir = file("figures");
  nlohmann::json figs = nlohmann::json::object();
  std::vector<std::string> written;
  try {
    written = writeFigures(r.plan, toIterationPoints(r.iterations), log, staged("figures"), render_.figure_settings);
  } catch (...) {
    // each figure is atomic: list those that were completed before the failure
    for (const std::string& f : folderOutputs()) {
      if (f.compare(0, 8, "figures/") != 0 || !fs::exists(staged(f))) continue;
      figs[fs::path(f).stem().string()] = file(f);
    }
    if (!figs.empty()) artifacts_["figures"] = figs;
    throw;
  }
  for (const std::string& w : written) {
    const std::string stem = fs::path(w).stem().string();
    figs[stem] = figureFile(stem);
  }
  artifacts_["figures"] = figs;
  endStage(std::to_string(written.size()) + " PNG figures -> " + dir + "/");
}

void Run::reportStage(const Plan& plan, const FlightLog& log) {
  beginStage("report", true);
  RunReportInput in;
  in.summary = &summary_;
  in.plan = &plan;
  in.log = &log;
  if (render_.video) in.video_file = staged("transition.mp4");
  in.video_name = file("transition.mp4");
  writeRunReport(staged("report.html"), in);
  artifacts_["report"] = file("report.html");
  endStage(std::string("self-contained page") + (render_.video ? " with the video" : "") + " -> " + file("report.html"));
}

template <class Body>
int Run::guarded(Body&& body) {
  try {
    body();
    return -1;
  } catch (const StageFailure& e) {
    return fail(e.code, e.what());
  } catch (const RenderSettingsError& e) {
    return fail(kExitBadInput, e.what());
  } catch (const ScenarioError& e) {  // settings only the simulator checks
    return fail(kExitBadInput, e.what());
  } catch (const ModelError& e) {
    return fail(kExitBadInput, e.what());
  } catch (const GlError& e) {
    return fail(kExitOutputFailed, std::string(e.what()) +
                                       " (the video and figures need Mesa's off-screen renderer, libosmesa6; "
                                       "--no-video --no-figures skips them)");
  } catch (const OutputError& e) {
    return fail(kExitOutputFailed, e.what());
  } catch (const PluginError& e) {
    return fail(kExitPluginFailed, e.what());
  } catch (const std::exception& e) {
    return fail(kExitInternal, std::string("internal error: ") + e.what());
  } catch (const Cancelled& c) {  // not a std::exception (common/cancellation.h)
    return fail(kExitInterrupted, std::string("interrupted") + bySignal(cancelSignal()) + " during " + c.where() + "; complete files kept, no partial file left");
  }
}

int Run::execute(bool wait) {
  // input first: a bad model is bad input, and nothing is written for bad input
  const UniqueMjModel model = loadModel(sc_.aircraft);
  const AircraftParams params = readAircraftParams(model.get(), sc_.aircraft);
  std::error_code ec;
  const bool created = !fs::exists(out_, ec);
  ensureOutputDir(out_);
  std::unique_ptr<OutputLock> lock;
  try {
    lock = std::make_unique<OutputLock>(out_, wait);
  } catch (...) {
    if (created) fs::remove(out_, ec);
    throw;
  }
  if (!junit_.empty()) {
    const fs::path parent = fs::path(junit_).parent_path();
    ensureOutputDir(parent.empty() ? "." : parent.string());
  }
  keep_previous_ = previousComplete();

  const VideoSettings& vs = render_.video_settings;
  std::cerr << "[run] " << sc_.name << " (" << sc_.file << ") -> " << out_ << ": plan, sim ("
            << toString(controller_.type) << "), "
            << (render_.video ? "video " + std::to_string(vs.width) + "x" + std::to_string(vs.height) + " " +
                                    std::to_string(vs.fps) + " fps " + vs.camera + ", "
                              : std::string("no video, "))
            << (render_.figures ? "figures, " : "no figures, ") << sc_.checks.size() << " checks" << std::endl;

  // ---- plan: bad input (PlannerInputError) or a stop (Cancelled) leaves the folder untouched ----
  beginStage("plan", false);
  PlanResult plan;
  try {
    plan = runPlanStage(sc_, params);
  } catch (...) {  // bad input or a stop: a folder this run created goes again
    if (created) fs::remove(out_, ec);
    throw;
  }
  // the video's frame count follows from the flight's length: bounded before anything is written
  if (render_.video && usable(plan.status)) {
    try {
      checkVideoFrames(render_.video_settings, plan.duration + sc_.sim.extra_time_s, speed_name_);
    } catch (const RenderSettingsError& e) {
      if (created) fs::remove(out_, ec);  // bad input leaves no folder behind (only if still empty)
      throw UsageError(e.what());
    }
  }
  summary_["planner"] = plannerSummary(plan, sc_);
  int code = guarded([&] {
    removeLeftovers();
    ensureOutputDir(staging_);
    if (!usable(plan.status)) throw StageFailure(kExitPlanFailed, planFailureMessage(plan, sc_));
    writePlanCsv(plan.plan, staged("plan.csv"));
    artifacts_["plan_csv"] = file("plan.csv");
    endStage(std::string(toString(plan.status)) + ", " + std::to_string(plan.plan.size()) + " points, t_f " +
             fmt("%.2f", plan.duration) + " s -> " + file("plan.csv"));
  });
  if (code >= 0) return code;

  // ---- sim; the checks need only the planner and tracking objects: evaluated here, reported last ----
  SimResult sim;
  code = guarded([&] {
    beginStage("sim", true);
    sim = runSimStage(sc_, plan.plan, controller_);
    summary_["tracking"] = trackingSummary(sim, sc_, file("plan.csv"));
    if (sim.status != SimStatus::Ok) {
      throw StageFailure(kExitSimFailed, sc_.file + ": simulation failed (" + toString(sim.status) + "): " +
                                             sim.message + "; sim.csv not written");
    }
    writeSimCsv(sim.log, staged("sim.csv"));
    artifacts_["sim_csv"] = file("sim.csv");
    for (const Check& c : sc_.checks) results_.push_back(evaluateCheck(c, summary_));
    evaluated_ = true;
    summary_["checks"] = checksSummary(sc_.checks, results_, "");
    endStage(std::string(toString(sim.status)) + ", " + std::to_string(sim.log.size()) + " rows, " +
             fmt("%.2f", sim.metrics.duration_s) + " s simulated, max alt dev " +
             fmt("%.2f", sim.metrics.max_alt_dev_m) + " m -> " + file("sim.csv"));
  });
  if (code >= 0) return code;

  // ---- video, then figures (render's FlightLog is the simulator's SimLog) ----
  const FlightLog& log = sim.log;
  if (render_.video) {
    code = guarded([&] { renderVideoStage(model.get(), plan.plan, log); });
    if (code >= 0) return code;
  }
  if (render_.figures) {
    code = guarded([&] { figuresStage(plan, log); });
    if (code >= 0) return code;
  }
  code = guarded([&] { reportStage(plan.plan, log); });
  if (code >= 0) return code;

  // ---- summary: junit first, so that summary.json lists it; summary.json last ----
  const bool failed_check =
      std::any_of(results_.begin(), results_.end(), [](const CheckResult& r) { return !r.passed; });
  code = failed_check ? kExitChecksFailed : kExitOk;
  const int failure = guarded([&] {
    beginStage("summary", false);
    writeJunitIfAsked();
    artifacts_["summary"] = file("summary.json");
    summary_["run"] = runObject(code == kExitOk ? "ok" : "checks_failed", code, "",
                                {{"stage", "summary"}, {"status", "ok"}, {"wall_s", jsonNumber(seconds(stage_start_))}});
    summary_["artifacts"] = artifacts_;
    writeSummary(staging_, summary_);
  });
  if (failure >= 0) return failure;
  try {
    publish();
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitOutputFailed;
  }
  if (cancelRequested()) {
    std::cerr << "[run] a stop" << bySignal(cancelSignal()) << " came after the last file was complete: the run "
              << "finished\n";
  }
  stages_.push_back({{"stage", "summary"}, {"status", "ok"}, {"wall_s", jsonNumber(seconds(stage_start_))}});
  printCheckTable(results_, std::cerr);
  std::string times;
  for (const auto& st : stages_) {
    times += (times.empty() ? "" : ", ") + st.at("stage").get<std::string>() + " " +
             fmt("%.2f", st.at("wall_s").get<double>()) + " s";
  }
  size_t files = 0;
  for (const auto& a : artifacts_) files += a.is_object() ? a.size() : 1;
  std::cerr << "[run] done in " << fmt("%.1f", seconds(start_)) << " s (" << times << "); " << file("summary.json")
            << " lists the " << files << " files written" << (failed_check ? "; exit 1: a check failed" : "") << "\n";
  return code;
}

}  // namespace

int runRun(const CliArgs& cli) {
  const Scenario sc = loadScenario(cli.positional()[0]);
  RenderSettings render = sc.render;
  applyRenderOptions(cli, &render);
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
  const std::string out = cli.value("--out", sc.output.dir);
  const std::string junit = cli.value("--junit");
  // every output checked before any work: usable, and none an input or another output
  if (cli.has("--out") && out.empty()) throw UsageError("option --out needs a folder, got an empty string");
  if (cli.has("--junit") && junit.empty()) throw UsageError("option --junit needs a file name, got an empty string");
  Run run(sc, out, junit, controller, render, cli.has("--speed") ? "option --speed" : "render.speed");
  refuseCollisions(scenarioInputs(sc.file, sc.includes, sc.aircraft), run.outputs());
  checkOutputFolder(out, cli.has("--out") ? "--out" : "output.dir");
  if (!junit.empty()) checkOutputFile(junit, "--junit");
  return run.execute(cli.has("--wait"));
}

}  // namespace tiltwing
