// tiltwing tune SCENARIO [--samples N] [--seed S] [--out FILE.yaml] [--threads T] [--max-evals N]
//                        [--algorithm bobyqa|cobyla] [--validation-samples N] [--plan FILE]
//
// Tunes the tvlqr weights with NLopt on a closed-loop cost over a fixed set of the batch section's
// samples, reports the cost before and after (and on fresh validation samples), and writes the tuned
// controller section as YAML that a scenario includes with `include: FILE.yaml`.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "eval/batch_stage.h"
#include "app/cli.h"
#include "app/commands.h"
#include "eval/controller_tuner.h"
#include "app/exit_codes.h"
#include "app/output_paths.h"
#include "common/atomic_file.h"
#include "sim/aircraft_loader.h"

namespace tiltwing {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

}  // namespace

int runTune(const CliArgs& cli) {
  const auto start = std::chrono::steady_clock::now();
  const Scenario sc = loadScenario(cli.positional()[0]);
  if (!sc.batch.present) {
    throw ScenarioError(sc.file + ": tiltwing tune draws its gust samples from the 'batch:' section, which this "
                        "scenario does not have (docs/evaluation.md)");
  }
  TuneSettings t = sc.tune;
  t.samples = cli.integer("--samples", t.samples, 1, 100000);
  t.seed = static_cast<uint64_t>(cli.integer("--seed", static_cast<long>(t.seed), 0, 9007199254740991L));
  t.max_evaluations = static_cast<int>(cli.integer("--max-evals", t.max_evaluations, 1, 100000));
  t.validation_samples = cli.integer("--validation-samples", t.validation_samples, 0, 100000);
  if (cli.has("--algorithm")) {
    t.algorithm = cli.value("--algorithm");
    if (t.algorithm != "bobyqa" && t.algorithm != "cobyla") {
      throw UsageError("option --algorithm: expected bobyqa or cobyla, got '" + t.algorithm + "'");
    }
  }
  const int threads = static_cast<int>(cli.integer("--threads", 0, 0, 1024));
  const std::string out = cli.value("--out", sc.output.dir + "/tuned.yaml");
  std::vector<NamedPath> inputs = scenarioInputs(sc.file, sc.includes, sc.aircraft);
  if (cli.has("--plan")) inputs.push_back({cli.value("--plan"), "--plan"});
  refuseCollisions(inputs, {{out, "--out"}});
  checkOutputFile(out, "--out");

  const UniqueMjModel model = loadModel(sc.aircraft);
  const AircraftParams params = readAircraftParams(model.get(), sc.aircraft);
  const std::filesystem::path parent = std::filesystem::path(out).parent_path();
  ensureOutputDir(parent.empty() ? "." : parent.string());
  const std::optional<NominalPlan> plan = nominalPlan(sc, params, cli.value("--plan"));
  if (!plan) return kExitPlanFailed;
  // each evaluation flies every sample; the costs before and after, and the validation, fly more
  const double flights = static_cast<double>(t.samples) * (t.max_evaluations + 2) + 2.0 * t.validation_samples;
  checkBatchSize(sc, plan->plan, model->opt.timestep, flights,
                 "--samples " + std::to_string(t.samples) + " x (--max-evals " + std::to_string(t.max_evaluations) +
                     " + 2) + 2 x --validation-samples " + std::to_string(t.validation_samples),
                 false);

  TuneProblem p;
  p.nominal = model.get();
  p.params = params;
  p.plan = &plan->plan;
  p.scenario = &sc;
  p.threads = threads;
  // the objective's samples are batch samples 0..N-1; the validation ones follow them
  p.samples = drawSamples(sc, t.seed, 0, t.samples);
  std::string tuned;
  for (const std::string& w : t.weights) tuned += (tuned.empty() ? "" : ", ") + w;
  std::cerr << "[tune] " << sc.name << ": LN_" << (t.algorithm == "bobyqa" ? "BOBYQA" : "COBYLA") << " on "
            << t.weights.size() << " tvlqr weights (" << tuned << "), each within x/" << t.range_factor << " .. x"
            << t.range_factor << ", " << t.samples << " samples of seed " << t.seed << ", at most " << t.max_evaluations
            << " evaluations" << std::endl;

  const TuneResult r = tuneController(p, t, [&](int k, double c, double best) {
    std::cerr << "[tune] evaluation " << k << "/" << t.max_evaluations << ": cost " << fmt("%.5g", c) << " (best "
              << fmt("%.5g", best) << ")" << std::endl;
  });
  const double change = r.cost_before > 0 ? 100 * (r.cost_after / r.cost_before - 1) : 0;
  std::cerr << "[tune] " << r.search.status << " after " << r.search.evaluations << " evaluations: cost "
            << fmt("%.5g", r.cost_before) << " -> " << fmt("%.5g", r.cost_after) << " (" << fmt("%+.1f", change)
            << "%)" << std::endl;

  // fresh samples: does the improvement hold beyond the samples it was tuned on?
  double val_before = NAN, val_after = NAN;
  if (t.validation_samples > 0) {
    TuneProblem v = p;
    v.samples = drawSamples(sc, t.seed, t.samples, t.validation_samples);
    val_before = evaluateController(v, t, r.before);
    val_after = evaluateController(v, t, r.after);
    std::cerr << "[tune] on " << t.validation_samples << " validation samples: cost " << fmt("%.5g", val_before)
              << " -> " << fmt("%.5g", val_after) << " (" << fmt("%+.1f", 100 * (val_after / val_before - 1)) << "%)"
              << std::endl;
  }

  std::string terms;
  for (const auto& [name, scale] : t.cost) terms += (terms.empty() ? "" : " + ") + ("(" + name + "/" + fmt("%g", scale) + ")^2");
  std::vector<std::string> comment = {
      "Tuned by `tiltwing tune " + sc.file + "`: LN_" + (t.algorithm == "bobyqa" ? "BOBYQA" : "COBYLA") + ", " +
          std::to_string(r.search.evaluations) + " evaluations (" + r.search.status + "), " +
          std::to_string(t.samples) + " samples of batch seed " + std::to_string(t.seed) + ".",
      "Closed-loop cost, the mean over the samples of " + terms + " (" + fmt("%g", t.failure_cost) +
          " for an unfinished flight):",
      "  tuned on: before " + fmt("%.6g", r.cost_before) + ", after " + fmt("%.6g", r.cost_after) + " (" +
          fmt("%+.1f", change) + "%)",
  };
  if (t.validation_samples > 0) {
    comment.push_back("  on " + std::to_string(t.validation_samples) + " fresh samples: before " +
                      fmt("%.6g", val_before) + ", after " + fmt("%.6g", val_after));
  }
  comment.push_back("Use it with `include: " + std::filesystem::path(out).filename().string() +
                    "` in a scenario without its own controller section (docs/evaluation.md).");
  writeFileAtomic(out, controllerYaml(r.after, comment));
  std::cerr << "[tune] wrote " << out << " in " << fmt("%.1f", std::chrono::duration<double>(
                                                                 std::chrono::steady_clock::now() - start).count())
            << " s" << std::endl;
  return kExitOk;
}

}  // namespace tiltwing
