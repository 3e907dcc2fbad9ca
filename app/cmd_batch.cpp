// tiltwing batch SCENARIO [--samples N] [--seed S] [--out DIR] [--threads T] [--controllers A,B]
//                         [--first-sample K] [--plan FILE] [--no-figures] [--max-failure-rate R]
//
// Monte Carlo robustness: plans once, then flies N samples of the scenario's `batch` distributions
// (gusts, turbulence, model error) under each controller, on all cores. Writes DIR/batch.csv,
// DIR/summary.json (its `batch` object), DIR/plan.csv, DIR/comparison.md, DIR/report.html and
// DIR/figures/batch_*.png.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "eval/batch_metrics.h"
#include "eval/batch_report.h"
#include "eval/batch_report_html.h"
#include "eval/batch_runner.h"
#include "eval/batch_stage.h"
#include "app/cli.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/output_paths.h"
#include "eval/summary.h"
#include "common/atomic_file.h"
#include "common/output_lock.h"
#include "planner/plan_csv.h"
#include "render/batch_figures.h"
#include "render/gl_context.h"
#include "render/progress_bar.h"
#include "sim/aircraft_loader.h"
#include "sim/controller_registry.h"

namespace tiltwing {

namespace {

// parses "open_loop,tvlqr"; throws UsageError naming `option` for an unknown or repeated name
std::vector<ControllerType> parseControllerList(const std::string& list, const std::string& option) {
  std::vector<ControllerType> out;
  std::set<std::string> seen;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    ControllerType t;
    if (!parseControllerType(name, &t)) {
      throw UsageError("option " + option + ": unknown controller '" + name + "' (expected a comma-separated list of: " +
                       controllerNames() + ")");
    }
    if (!seen.insert(name).second) throw UsageError("option " + option + ": controller '" + name + "' given twice");
    out.push_back(t);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}



namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// the key metrics' panels, with the threshold of a check on the same metric (if exactly one)
std::vector<BatchPanel> panelsOf(const BatchReport& r) {
  std::vector<BatchPanel> panels;
  for (const BatchMetric& m : batchMetrics()) {
    if (!m.key) continue;
    BatchPanel p;
    p.title = m.label;
    p.name = m.name;
    int found = 0;
    for (const Check& c : r.criteria.checks) {
      if (c.metric == std::string("tracking.") + m.name) {
        p.threshold = c.threshold * m.display_scale;
        p.threshold_both_signs = c.absolute;
        ++found;
      }
    }
    if (found != 1) p.threshold = NAN;
    for (const ControllerOutcome& o : r.outcomes) {
      BatchSeries s;
      s.controller = o.controller;
      for (const SampleRun& run : o.runs) {
        if (run.status == SimStatus::Ok) s.values.push_back(m.value(run) * m.display_scale);
      }
      p.series.push_back(std::move(s));
    }
    panels.push_back(std::move(p));
  }
  return panels;
}

}  // namespace

int runBatch(const CliArgs& cli) {
  const auto start = Clock::now();
  const Scenario sc = loadScenario(cli.positional()[0]);
  if (!sc.batch.present) {
    throw ScenarioError(sc.file + ": tiltwing batch needs a 'batch:' section with the distributions to sample "
                        "(docs/evaluation.md)");
  }
  const long samples = cli.integer("--samples", sc.batch.samples, 1, 100000000);
  const uint64_t seed = static_cast<uint64_t>(cli.integer("--seed", static_cast<long>(sc.batch.seed), 0,
                                                          9007199254740991L));
  const long first = cli.integer("--first-sample", 0, 0, 9007199254740991L - samples);
  const int threads = static_cast<int>(cli.integer("--threads", 0, 0, 1024));
  const double max_failure = cli.number("--max-failure-rate", 1, 0, 1);
  const std::string out = cli.value("--out", sc.output.dir + "/batch");
  checkOutputFolder(out, "--out");
  const std::vector<ControllerType> types =
      batchControllers(sc, cli.has("--controllers") ? parseControllerList(cli.value("--controllers"), "--controllers")
                                                    : std::vector<ControllerType>{});
  const bool figures = !cli.has("--no-figures") && sc.render.figures;
  // every file the batch may write (or remove as an earlier batch's), checked against the inputs
  const std::vector<std::string> kFiles = {"plan.csv", "batch.csv", "comparison.md", "report.html",
                                           "figures/batch_histograms.png",
                                           "figures/batch_altitude_overlay.png", "figures/batch_comparison.png",
                                           "summary.json"};
  std::vector<NamedPath> inputs = scenarioInputs(sc.file, sc.includes, sc.aircraft);
  if (cli.has("--plan")) inputs.push_back({cli.value("--plan"), "--plan"});
  std::vector<NamedPath> outputs;
  for (const std::string& f : kFiles) outputs.push_back({out + "/" + f, "the batch's output " + f});
  refuseCollisions(inputs, outputs);

  // input first: nothing is written for bad input
  const UniqueMjModel model = loadModel(sc.aircraft);
  const AircraftParams params = readAircraftParams(model.get(), sc.aircraft);
  ensureOutputDir(out);
  const OutputLock lock(out, cli.has("--wait"));

  std::cerr << "[batch] " << sc.name << ": samples " << first << ".." << first + samples - 1 << ", seed " << seed
            << ", " << workerCount(threads, static_cast<size_t>(samples)) << " threads, controllers";
  for (ControllerType t : types) std::cerr << " " << toString(t);
  std::cerr << " -> " << out << std::endl;

  const std::optional<NominalPlan> plan = nominalPlan(sc, params, cli.value("--plan"));
  if (!plan) return kExitPlanFailed;
  checkBatchSize(sc, plan->plan, model->opt.timestep, static_cast<double>(samples) * static_cast<double>(types.size()),
                 "--samples " + std::to_string(samples) + " x " + std::to_string(types.size()) + " controller(s)", true);

  BatchFlights flights;
  flights.nominal = model.get();
  flights.params = params;
  flights.plan = &plan->plan;
  flights.planner = plan->planner;
  flights.plan_source = plan->source;
  flights.controllers = types;
  flights.seed = seed;
  flights.first = first;
  flights.samples = samples;
  flights.threads = threads;
  BatchReport report;
  std::string error;
  bool flown = false;
  {
    ProgressBar bar("[batch] flying", samples);
    flown = flyBatch(sc, flights, &report, &error, [&](long done, long) { bar.update(done); });
  }
  if (!flown) {
    std::cerr << "error: " << error << "\n";
    return kExitSimFailed;
  }

  // ---- outputs: each file atomic; summary.json last, listing the others ----
  nlohmann::json artifacts = nlohmann::json::object();
  if (plan->source == "planned") {
    writePlanCsv(plan->plan, out + "/plan.csv");
    artifacts["plan_csv"] = out + "/plan.csv";
  }
  writeBatchCsv(out + "/batch.csv", report);
  artifacts["batch_csv"] = out + "/batch.csv";
  const std::string table = comparisonTable(report);
  writeFileAtomic(out + "/comparison.md", "# " + sc.name + ": " + std::to_string(samples) + " samples (seed " +
                                              std::to_string(seed) + ", first " + std::to_string(first) + ")\n\n" +
                                              table);
  artifacts["comparison"] = out + "/comparison.md";
  writeBatchReport(out + "/report.html", report);
  artifacts["report"] = out + "/report.html";
  if (figures) {
    BatchFigureData fd;
    fd.title = sc.name + ", " + std::to_string(samples) + " samples";
    fd.plan = &plan->plan;
    fd.panels = panelsOf(report);
    for (const ControllerOutcome& o : report.outcomes) {
      fd.controllers.push_back(o.controller);
      std::vector<AltitudeTrace> traces;
      for (const SampleRun& r : o.runs) traces.push_back({r.trace_t, r.trace_alt});
      fd.traces.push_back(std::move(traces));
    }
    try {
      nlohmann::json figs = nlohmann::json::object();
      for (const std::string& p : writeBatchFigures(fd, out + "/figures", sc.render.figure_settings)) {
        figs[fs::path(p).stem().string()] = p;
      }
      artifacts["figures"] = figs;
    } catch (const GlError& e) {
      throw OutputError(std::string(e.what()) + " (the figures need Mesa's off-screen renderer, libosmesa6; "
                                                "--no-figures skips them)");
    }
  }
  nlohmann::json summary = nlohmann::json::object();
  summary["scenario"] = sc.name;
  summary["scenario_file"] = sc.file;
  if (!plan->planner.is_null()) summary["planner"] = plan->planner;
  nlohmann::json b = batchSummary(report);
  b["wall_s"] = jsonNumber(since(start));
  summary["batch"] = b;
  artifacts["summary"] = out + "/summary.json";
  summary["artifacts"] = artifacts;
  writeSummary(out, summary);
  // an earlier batch's files that this one did not rewrite (its plan.csv when this one was given
  // --plan, its figures under --no-figures) describe another batch
  std::vector<std::string> stale;
  for (const std::string& f : kFiles) {
    if (!fs::exists(out + "/" + f) || f == "summary.json") continue;
    bool written = false;
    for (const auto& a : artifacts.items()) {
      if (a.value().is_string()) written = written || a.value() == out + "/" + f;
      if (a.value().is_object()) {
        for (const auto& g : a.value()) written = written || g == out + "/" + f;
      }
    }
    if (!written) stale.push_back(f);
  }
  removeStaleOutputs(out, stale);

  std::cerr << "\n" << table << "\n";
  char line[256];
  std::snprintf(line, sizeof(line),
                "[batch] %ld samples x %zu controllers in %.1f s: %.2f samples/s (%.2f simulations/s) on %d threads; "
                "designs %.2f s",
                samples, types.size(), report.flight_wall_s, samples / report.flight_wall_s,
                samples * static_cast<double>(types.size()) / report.flight_wall_s, report.threads, report.design_wall_s);
  std::cerr << line << "\n[batch] wrote " << out << "/batch.csv, summary.json, comparison.md, report.html"
            << (figures ? ", figures/" : "") << "\n";
  int code = kExitOk;
  for (const ControllerOutcome& o : report.outcomes) {
    long f = 0;
    for (bool x : o.failed) f += x;
    if (static_cast<double>(f) > max_failure * static_cast<double>(o.failed.size())) {
      std::cerr << "[batch] " << o.controller << ": failure rate " << static_cast<double>(f) / o.failed.size()
                << " exceeds --max-failure-rate " << max_failure << "\n";
      code = kExitChecksFailed;
    }
  }
  return code;
}

}  // namespace tiltwing
