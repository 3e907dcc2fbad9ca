// tiltwing batch and tiltwing tune: the batch and tune sections (strict, errors name the key), the
// include mechanism, the sampler's determinism, batch.csv identical for 1 and 2 threads and for
// sample ranges concatenated, the derivative-free minimiser on problems with known optima, and a
// real tuning that never worsens its cost and writes a controller a scenario can include.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "eval/batch_report.h"
#include "eval/batch_sampler.h"
#include "eval/derivative_free.h"
#include "eval/scenario.h"
#include "tests/support/cli_harness.h"

namespace tiltwing {
namespace {

using namespace test;

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

// a short forward transition (120 m up to 20 m/s, planned in under a second) with a batch section
std::string shortScenario(const std::string& batch, const std::string& extra = "") {
  return "name: short\naircraft: " + kModel +
         "\npath: {type: level, length_m: 120}\nmesh: {steps: 240}\n"
         "boundary: {V0_mps: 0.5, Vf_mps: 20, iw0_deg: 75}\n" +
         batch + extra;
}

const std::string kBatch =
    "batch:\n"
    "  controllers: [open_loop, tvlqr]\n"
    "  gust: {amplitude_mps: {uniform: [1, 4]}, start_m: {uniform: [10, 60]}, direction_deg: {choice: [-90, 90]}}\n"
    "  turbulence: {w20_mps: {uniform: [0, 7.7]}}\n"
    "  perturb: {mass: {uniform_pct: 10}, wing_inertia: {normal_pct: 3}, lift: {uniform_pct: 10},\n"
    "            drag: {uniform_pct: 10}, thrust_limit: {uniform_pct: 5}}\n";

std::string errorOf(const std::string& text, const std::string& file = "batch.yaml") {
  try {
    parseScenario(text, file);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// ---- the batch and tune sections ----

TEST(BatchSection, ReadsTheDistributions) {
  const Scenario sc = parseScenario(shortScenario(kBatch), "batch.yaml");
  const BatchSettings& b = sc.batch;
  ASSERT_TRUE(b.present);
  ASSERT_EQ(b.controllers.size(), 2u);
  EXPECT_EQ(b.gust.amplitude_mps.kind, Distribution::Kind::Uniform);
  EXPECT_EQ(b.gust.gradient_length_m.kind, Distribution::Kind::Fixed);  // the wind model's default
  EXPECT_EQ(b.gust.gradient_length_m.a, 30);
  EXPECT_EQ(b.gust.direction_deg.choices, (std::vector<double>{-90, 90}));
  EXPECT_NEAR(b.perturb.mass.a, 0.9, 1e-12);
  EXPECT_NEAR(b.perturb.mass.b, 1.1, 1e-12);
  EXPECT_EQ(b.perturb.wing_inertia.kind, Distribution::Kind::Normal);
  EXPECT_NEAR(b.perturb.wing_inertia.b, 0.03, 1e-12);
  EXPECT_TRUE(b.turbulence.seed_per_sample);
  EXPECT_FALSE(parseScenario(shortScenario(""), "plain.yaml").batch.present);
}

TEST(BatchSection, BadSettingsNameTheKey) {
  const struct {
    std::string batch, key;
  } cases[] = {
      {"batch: {perturb: {mass: {uniform_pct: 150}}}", "batch.perturb.mass.uniform_pct"},
      {"batch: {perturb: {lift: {normal: [1, 0.5]}}}", "batch.perturb.lift"},  // draws below 0.1
      {"batch: {perturb: {drag: 0}}", "batch.perturb.drag"},
      {"batch: {perturb: {mass: {uniform: [1.1, 0.9]}}}", "batch.perturb.mass.uniform"},
      {"batch: {gust: {start_m: 10}}", "batch.gust.amplitude_mps"},
      {"batch: {gust: {amplitude_mps: {unifrom: [1, 2]}}}", "batch.gust.amplitude_mps"},
      {"batch: {gust: {amplitude_mps: {uniform: [1, 2], normal: [1, 1]}}}", "batch.gust.amplitude_mps"},
      {"batch: {gust: {amplitude_mps: {uniform_pct: 10}}}", "batch.gust.amplitude_mps"},  // not a factor
      {"batch: {controllers: [tvlqr, pid]}", "batch.controllers"},
      {"batch: {controllers: [tvlqr, tvlqr]}", "batch.controllers"},
      {"batch: {samples: 0}", "batch.samples"},
      {"batch: {sampels: 10}", "batch.sampels"},
      {"batch: {turbulence: {seed: abc}}", "batch.turbulence.seed"},
      {"batch: {turbulence: {w20_mps: -1}}", "batch.turbulence.w20_mps"},
      {"batch: {tube_band_deg: -1}", "batch.tube_band_deg"},
      {"tune: {weights: [along_m, foo]}", "tune.weights"},
      {"tune: {cost: {bogus_metric: 1}}", "tune.cost.bogus_metric"},
      {"tune: {algorithm: nelder_mead}", "tune.algorithm"},
      // the judging settings of the tracking metrics
      {"sim: {alpha_e_min_dynamic_pressure_pa: -1}", "sim.alpha_e_min_dynamic_pressure_pa"},
      {"sim: {alpha_e_min_dynamic_pressure_pa: high}", "sim.alpha_e_min_dynamic_pressure_pa"},
      {"sim: {final_speed_window_s: 61}", "sim.final_speed_window_s"},
      {"sim: {final_speed_windows: 1}", "sim.final_speed_windows"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(shortScenario(c.batch + "\n"));
    EXPECT_NE(e.find("'" + c.key), std::string::npos) << c.batch << "\n -> " << e;
    EXPECT_NE(e.find("batch.yaml:"), std::string::npos) << e;
  }
}

// ---- include ----

class Include : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir(testScratchPath("include_")); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ + "/" + name) << text;
    return dir_ + "/" + name;
  }
  std::string dir_;
};

TEST_F(Include, MergesAControllerSection) {
  write("tuned.yaml", "# tuned\ncontroller:\n  type: tvlqr\n  weights: {along_m: 7, cross_m: 0.5}\n");
  const Scenario sc = loadScenario(write("s.yaml", shortScenario("include: tuned.yaml\n")));
  EXPECT_EQ(sc.controller.weights.along_m, 7);
  EXPECT_EQ(sc.controller.weights.cross_m, 0.5);
  EXPECT_EQ(sc.controller.weights.speed_mps, TrackingWeights().speed_mps);
  ASSERT_EQ(sc.includes.size(), 1u);
}

TEST_F(Include, IsStrict) {
  write("tuned.yaml", "controller:\n  type: tvlqr\n  weights: {along_m: 7}\n");
  write("typo.yaml", "controller:\n  wieghts: {along_m: 7}\n");
  write("scalar.yaml", "name: other\n");
  write("nested.yaml", "include: tuned.yaml\n");
  // given twice: both places named
  std::string e = errorOf(shortScenario("include: tuned.yaml\ncontroller: {type: open_loop}\n"), dir_ + "/s.yaml");
  EXPECT_NE(e.find("section 'controller' is also given"), std::string::npos) << e;
  EXPECT_NE(e.find("tuned.yaml:1"), std::string::npos) << e;
  // an error inside the included section names the included file
  e = errorOf(shortScenario("include: typo.yaml\n"), dir_ + "/s.yaml");
  EXPECT_NE(e.find("typo.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("controller.wieghts"), std::string::npos) << e;
  e = errorOf(shortScenario("include: scalar.yaml\n"), dir_ + "/s.yaml");
  EXPECT_NE(e.find("sections (mappings) only"), std::string::npos) << e;
  e = errorOf(shortScenario("include: nested.yaml\n"), dir_ + "/s.yaml");
  EXPECT_NE(e.find("cannot include others"), std::string::npos) << e;
  e = errorOf(shortScenario("include: missing.yaml\n"), dir_ + "/s.yaml");
  EXPECT_NE(e.find("cannot open included file"), std::string::npos) << e;
  e = errorOf(shortScenario("include: [tuned.yaml, tuned.yaml]\n"), dir_ + "/s.yaml");
  EXPECT_NE(e.find("also given"), std::string::npos) << e;
}

// ---- the sampler ----

TEST(BatchSampler, SamplesDependOnSeedAndIndexOnly) {
  const Scenario sc = parseScenario(shortScenario(kBatch), "batch.yaml");
  const BatchSample a = drawSample(sc.batch, sc.wind, 7, 3), b = drawSample(sc.batch, sc.wind, 7, 3);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.wind.gust.amplitude_mps, b.wind.gust.amplitude_mps);
  EXPECT_EQ(a.perturbation.mass, b.perturbation.mass);
  EXPECT_EQ(a.wind.dryden.seed, b.wind.dryden.seed);
  const BatchSample c = drawSample(sc.batch, sc.wind, 7, 4), d = drawSample(sc.batch, sc.wind, 8, 3);
  EXPECT_NE(a.seed, c.seed);
  EXPECT_NE(a.seed, d.seed);
  EXPECT_NE(a.wind.gust.amplitude_mps, c.wind.gust.amplitude_mps);
  // every draw within its distribution's support; the choice and the mean behave
  double mass_sum = 0;
  int up = 0;
  for (long i = 0; i < 2000; ++i) {
    const BatchSample s = drawSample(sc.batch, sc.wind, 1, i);
    ASSERT_TRUE(s.wind.gust.enabled && s.wind.dryden.enabled);
    EXPECT_GE(s.wind.gust.amplitude_mps, 1);
    EXPECT_LE(s.wind.gust.amplitude_mps, 4);
    EXPECT_TRUE(s.wind.gust.direction_deg == 90 || s.wind.gust.direction_deg == -90);
    up += s.wind.gust.direction_deg == 90;
    EXPECT_GE(s.perturbation.mass, 0.9);
    EXPECT_LE(s.perturbation.mass, 1.1);
    EXPECT_LE(std::abs(s.perturbation.wing_inertia - 1), 0.09 + 1e-12);  // 3 sigma
    mass_sum += s.perturbation.mass;
  }
  EXPECT_NEAR(mass_sum / 2000, 1.0, 0.005);
  EXPECT_NEAR(up / 2000.0, 0.5, 0.04);
}

TEST(BatchSampler, ChangingOneDistributionKeepsTheOthersDraws) {
  Scenario sc = parseScenario(shortScenario(kBatch), "batch.yaml");
  const BatchSample a = drawSample(sc.batch, sc.wind, 1, 5);
  sc.batch.perturb.mass = Distribution::fixed(1.2);
  const BatchSample b = drawSample(sc.batch, sc.wind, 1, 5);
  EXPECT_EQ(b.perturbation.mass, 1.2);
  EXPECT_EQ(a.wind.gust.amplitude_mps, b.wind.gust.amplitude_mps);
  EXPECT_EQ(a.perturbation.lift, b.perturbation.lift);
  EXPECT_EQ(a.wind.dryden.w20_mps, b.wind.dryden.w20_mps);
}

// ---- the minimiser ----

TEST(DerivativeFree, FindsTheOptimumOfAQuadratic) {
  const std::vector<double> c = {0.3, -0.7, 1.1};
  auto f = [&](const std::vector<double>& x) {
    double s = 0;
    for (size_t i = 0; i < x.size(); ++i) s += (i + 1) * (x[i] - c[i]) * (x[i] - c[i]);
    return s + 2;
  };
  for (const char* algo : {"bobyqa", "cobyla"}) {
    DfoSettings s;
    s.algorithm = algo;
    s.max_evaluations = 400;
    s.xtol_abs = 1e-7;
    s.xtol_rel = 1e-7;
    s.ftol_rel = 0;
    const DfoResult r = minimizeDerivativeFree(f, {0, 0, 0}, {-2, -2, -2}, {2, 2, 2}, s);
    EXPECT_NEAR(r.f, 2, 1e-6) << algo;
    for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(r.x[i], c[i], 1e-3) << algo;
    EXPECT_LT(r.f, r.f0);
    EXPECT_EQ(r.f0, f({0, 0, 0}));
    EXPECT_LE(r.evaluations, 400);
    EXPECT_EQ(static_cast<int>(r.history.size()), r.evaluations);
  }
}

TEST(DerivativeFree, FindsTheLqrGainOfAToyClosedLoop) {
  // x' = a x + b u + w, u = -k x, cost = mean of x^2 + r u^2 over fixed noise sequences (common
  // random numbers); the optimal static gain is the LQR gain of the scalar Riccati equation
  const double a = 1.05, b = 0.5, r = 0.2;
  double p = 1;
  for (int i = 0; i < 10000; ++i) p = 1 + a * a * p - (a * b * p) * (a * b * p) / (r + b * b * p);
  const double k_lqr = a * b * p / (r + b * b * p);
  std::vector<std::vector<double>> noise(8, std::vector<double>(4000));
  for (size_t s = 0; s < noise.size(); ++s) {
    for (size_t i = 0; i < noise[s].size(); ++i) {
      const double u1 = unitDraw(splitmix64(s), 2 * i), u2 = unitDraw(splitmix64(s), 2 * i + 1);
      noise[s][i] = std::sqrt(-2 * std::log1p(-u1)) * std::cos(2 * M_PI * u2);
    }
  }
  auto cost = [&](const std::vector<double>& kv) {
    double total = 0;
    for (const auto& w : noise) {
      double x = 0;
      for (double e : w) {
        const double u = -kv[0] * x;
        total += x * x + r * u * u;
        x = a * x + b * u + e;
      }
    }
    return total / (noise.size() * noise[0].size());
  };
  DfoSettings s;
  s.algorithm = "cobyla";  // one dimension
  s.max_evaluations = 80;
  s.xtol_abs = 1e-5;
  const DfoResult res = minimizeDerivativeFree(cost, {0.5}, {0.2}, {3.5}, s);
  EXPECT_LT(res.f, res.f0);
  EXPECT_NEAR(res.x[0], k_lqr, 0.05 * k_lqr) << "LQR gain " << k_lqr;
}

TEST(DerivativeFree, NeverReturnsWorseThanTheStart) {
  int calls = 0;
  auto f = [&](const std::vector<double>& x) {
    ++calls;
    return x[0] * x[0] + x[1] * x[1];  // the start is the optimum
  };
  DfoSettings s;
  s.max_evaluations = 10;
  const DfoResult r = minimizeDerivativeFree(f, {0, 0}, {-1, -1}, {1, 1}, s);
  EXPECT_EQ(r.f, 0);
  EXPECT_EQ(r.x, (std::vector<double>{0, 0}));
  EXPECT_LE(calls, 10);
  EXPECT_THROW(minimizeDerivativeFree(f, {2, 0}, {-1, -1}, {1, 1}, s), std::invalid_argument);
}

// ---- the failure criteria ----

TEST(BatchCriteria, JudgingSettingsAreRead) {
  const Scenario d = parseScenario(shortScenario(""), "plain.yaml");
  EXPECT_EQ(d.sim.metrics.alpha_e_min_q_pa, 20);
  EXPECT_EQ(d.sim.metrics.final_speed_window_s, 1);
  const Scenario sc =
      parseScenario(shortScenario("sim: {alpha_e_min_dynamic_pressure_pa: 0, final_speed_window_s: 2.5}\n"), "s.yaml");
  EXPECT_EQ(sc.sim.metrics.alpha_e_min_q_pa, 0);
  EXPECT_EQ(sc.sim.metrics.final_speed_window_s, 2.5);
}

// a finished flight with metrics that pass the default thresholds
SampleRun passingRun() {
  SampleRun r;
  r.metrics.max_alt_dev_m = 1;
  r.metrics.max_alpha_e_deg = r.metrics.max_loaded_alpha_e_deg = 10;
  r.metrics.final_speed_err_mps = r.metrics.final_ground_speed_err_mps = 0.2;
  return r;
}

TEST(BatchCriteria, DefaultsJudgeLoadedAlphaEAndTheMeanGroundSpeed) {
  const Scenario sc;
  const FailureCriteria f = failureCriteria(sc);
  EXPECT_EQ(f.source, "default thresholds");
  ASSERT_EQ(f.checks.size(), 3u);
  EXPECT_EQ(f.checks[1].metric, "tracking.max_loaded_alpha_e_deg");
  EXPECT_EQ(f.checks[2].metric, "tracking.final_ground_speed_err_mps");
  ControllerOutcome o;
  o.controller = "tvlqr";
  // a thrust cut at hover: 85 deg on an unloaded wing, 10 deg where it carries load: not a failure
  o.runs.push_back(passingRun());
  o.runs[0].metrics.max_alpha_e_deg = 85;
  // the same 85 deg on a loaded wing: a failure
  o.runs.push_back(passingRun());
  o.runs[1].metrics.max_alpha_e_deg = o.runs[1].metrics.max_loaded_alpha_e_deg = 85;
  // one gusty sample of air speed at the end, the ground speed on target: not a failure
  o.runs.push_back(passingRun());
  o.runs[2].metrics.final_speed_err_mps = 2.5;
  // arriving 1.5 m/s slow over the ground: a failure
  o.runs.push_back(passingRun());
  o.runs[3].metrics.final_ground_speed_err_mps = -1.5;
  judgeOutcome(f, sc, &o);
  EXPECT_EQ(o.failed, (std::vector<bool>{false, true, false, true}));
  EXPECT_EQ(o.failed_checks[1], (std::vector<size_t>{1}));
  EXPECT_EQ(o.failed_checks[3], (std::vector<size_t>{2}));
}

TEST(BatchCriteria, FailuresAreSplitByCheck) {
  Scenario sc;
  sc.name = "split";
  BatchReport r;
  r.scenario = &sc;
  r.criteria = failureCriteria(sc);
  r.samples.resize(4);
  for (size_t i = 0; i < r.samples.size(); ++i) r.samples[i].index = static_cast<long>(i);
  ControllerOutcome o;
  o.controller = "tvlqr";
  o.runs.assign(4, passingRun());
  o.runs[1].metrics.max_alt_dev_m = 7;                                  // altitude only
  o.runs[2].metrics.max_alt_dev_m = 6;                                  // altitude and alpha_e
  o.runs[2].metrics.max_loaded_alpha_e_deg = 20;
  o.runs[3].status = SimStatus::Diverged;                               // fails every check
  judgeOutcome(r.criteria, sc, &o);
  r.outcomes.push_back(o);

  const nlohmann::json b = batchSummary(r);
  const nlohmann::json& pc = b.at("per_controller").at("tvlqr");
  EXPECT_DOUBLE_EQ(pc.at("failure_rate").get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(pc.at("unfinished_rate").get<double>(), 0.25);
  const nlohmann::json& checks = pc.at("checks");
  ASSERT_EQ(checks.size(), 3u);
  EXPECT_EQ(checks[0].at("check"), "max_alt_dev_m <= 5");
  EXPECT_EQ(checks[0].at("failures"), 3);
  EXPECT_DOUBLE_EQ(checks[0].at("failure_rate").get<double>(), 0.75);
  EXPECT_EQ(checks[0].at("only_failure"), 1);  // sample 1; sample 2 failed alpha_e too, 3 did not finish
  EXPECT_EQ(checks[1].at("failures"), 2);
  EXPECT_EQ(checks[1].at("only_failure"), 0);
  EXPECT_EQ(checks[2].at("failures"), 1);
  EXPECT_DOUBLE_EQ(pc.at("metrics").at("max_loaded_alpha_e_deg").at("failure_rate").get<double>(), 0.5);

  const std::string t = comparisonTable(r);
  EXPECT_NE(t.find("| failure rate (default thresholds) | 75.0% |"), std::string::npos) << t;
  EXPECT_NE(t.find("| … did not finish | 25.0% |"), std::string::npos) << t;
  EXPECT_NE(t.find("| … fails max_alt_dev_m <= 5 | 75.0% |"), std::string::npos) << t;
  EXPECT_NE(t.find("| … fails max_loaded_alpha_e_deg <= 15 | 50.0% |"), std::string::npos) << t;
  EXPECT_NE(t.find("| … fails abs(final_ground_speed_err_mps) <= 1 | 25.0% |"), std::string::npos) << t;
}

// ---- the commands ----

class BatchCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // per process: ctest -j runs each case in its own process, and they would clear each other's folder
    dir_ = freshDir(::testing::TempDir() + "batch_cli_" + std::to_string(::getpid()));
    std::ofstream(dir_ + "/short.yaml") << shortScenario(kBatch);
    // plan once: every batch below flies this plan
    ASSERT_EQ(run("plan " + dir_ + "/short.yaml --out " + dir_ + "/plan").code, 0);
  }
  static CliResult run(const std::string& args) { return runTiltwing(args, dir_ + "/stderr.txt"); }
  static std::string batch(const std::string& out, const std::string& options) {
    return "batch " + dir_ + "/short.yaml --plan " + dir_ + "/plan/plan.csv --out " + dir_ + "/" + out + " " + options;
  }
  static std::string dir_;
};
std::string BatchCli::dir_;

TEST_F(BatchCli, SameSeedSameCsvWhateverTheThreadCount) {
  ASSERT_EQ(run(batch("t1", "--samples 6 --seed 3 --threads 1 --no-figures")).code, 0);
  const CliResult two = run(batch("t2", "--samples 6 --seed 3 --threads 2 --no-figures"));
  ASSERT_EQ(two.code, 0) << two.err;
  const std::string a = slurp(dir_ + "/t1/batch.csv"), b = slurp(dir_ + "/t2/batch.csv");
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 1 + 6 * 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(two.err.find("[batch] flying"), std::string::npos);  // the progress bar
  // another seed, other samples
  ASSERT_EQ(run(batch("t3", "--samples 6 --seed 4 --threads 2 --no-figures")).code, 0);
  EXPECT_NE(slurp(dir_ + "/t3/batch.csv"), a);
}

TEST_F(BatchCli, SampleRangesConcatenateIntoTheWholeBatch) {
  ASSERT_EQ(run(batch("all", "--samples 5 --no-figures --controllers tvlqr")).code, 0);
  ASSERT_EQ(run(batch("part0", "--samples 2 --no-figures --controllers tvlqr")).code, 0);
  ASSERT_EQ(run(batch("part1", "--samples 3 --first-sample 2 --no-figures --controllers tvlqr")).code, 0);
  const std::string p0 = slurp(dir_ + "/part0/batch.csv"), p1 = slurp(dir_ + "/part1/batch.csv");
  EXPECT_EQ(p0 + p1.substr(p1.find('\n') + 1), slurp(dir_ + "/all/batch.csv"));
  // the campaign's merge script (docs/evaluation.md) agrees, and catches a job run with another seed
  const std::string script = std::string(TILTWING_SOURCE_DIR) + "/scripts/merge_batch.py";
  const std::string parts = " " + dir_ + "/part1/batch.csv " + dir_ + "/part0/batch.csv";
  EXPECT_EQ(std::system(("python3 " + script + " " + dir_ + "/merged.csv" + parts + " --seed 1 >/dev/null").c_str()), 0);
  EXPECT_EQ(slurp(dir_ + "/merged.csv"), slurp(dir_ + "/all/batch.csv"));
  EXPECT_NE(std::system(("python3 " + script + " " + dir_ + "/merged.csv" + parts + " --seed 2 2>/dev/null").c_str()), 0);
}

TEST_F(BatchCli, SummaryReportsFailureRatesContainmentAndFigures) {
  const CliResult r = run(batch("full", "--samples 4 --threads 2"));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(slurp(dir_ + "/full/summary.json"));
  const nlohmann::json& b = s.at("batch");
  EXPECT_EQ(b.at("samples"), 4);
  EXPECT_EQ(b.at("failure_criteria").at("source"), "default thresholds");
  for (const char* c : {"open_loop", "tvlqr"}) {
    const nlohmann::json& pc = b.at("per_controller").at(c);
    const double rate = pc.at("failure_rate").get<double>();
    EXPECT_TRUE(rate >= 0 && rate <= 1) << rate;
    EXPECT_DOUBLE_EQ(4 * rate, std::round(4 * rate)) << "a failure rate over 4 samples is a multiple of 1/4";
    const nlohmann::json& t = pc.at("tube_containment");
    for (const char* k : {"literal_fraction", "band_fraction", "ground_band_fraction", "mean_time_inside_fraction"}) {
      EXPECT_TRUE(t.at(k).is_number()) << k;
    }
    const nlohmann::json& m = pc.at("metrics").at("max_alt_dev_m");
    EXPECT_LE(m.at("mean").get<double>(), m.at("max").get<double>());
    EXPECT_LE(m.at("p95").get<double>(), m.at("max").get<double>());
    EXPECT_TRUE(m.at("failure_rate").is_number());            // a default check is on it
    EXPECT_TRUE(pc.at("metrics").at("energy_J").at("failure_rate").is_null());  // none is
  }
  EXPECT_GT(b.at("timing").at("samples_per_s").get<double>(), 0);
  for (const char* f : {"batch_histograms", "batch_altitude_overlay", "batch_comparison"}) {
    struct stat st;
    EXPECT_EQ(::stat((dir_ + "/full/figures/" + f + ".png").c_str(), &st), 0) << f;
  }
  EXPECT_NE(slurp(dir_ + "/full/comparison.md").find("| failure rate"), std::string::npos);
  // report.html: written, listed, and about these samples (its content: batch_report_html_test.cpp)
  EXPECT_EQ(s.at("artifacts").at("report"), dir_ + "/full/report.html");
  EXPECT_NE(slurp(dir_ + "/full/report.html").find("<span id=\"samples\">4</span> samples"), std::string::npos);
  // the failures split by check, in the summary, the table and batch.csv
  for (const char* c : {"open_loop", "tvlqr"}) {
    const nlohmann::json& checks = b.at("per_controller").at(c).at("checks");
    ASSERT_EQ(checks.size(), 3u);
    for (const nlohmann::json& k : checks) EXPECT_TRUE(k.at("failure_rate").is_number()) << k;
  }
  const std::string table = slurp(dir_ + "/full/comparison.md");
  EXPECT_NE(table.find("| … fails max_loaded_alpha_e_deg <= 15 |"), std::string::npos) << table;
  EXPECT_NE(r.err.find("| … fails abs(final_ground_speed_err_mps) <= 1 |"), std::string::npos);  // printed
  const std::string csv = slurp(dir_ + "/full/batch.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const char* col : {"failed_checks", "max_ground_speed_err_mps", "max_loaded_alpha_e_deg", "low_q_fraction",
                          "final_ground_speed_err_mps"}) {
    EXPECT_NE(header.find(col), std::string::npos) << col;
  }
}

TEST_F(BatchCli, BadInputExitsTwoNamingTheKey) {
  std::ofstream(dir_ + "/bad.yaml") << shortScenario("batch:\n  perturb: {thrust_limit: {uniform_pct: 120}}\n");
  CliResult r = run("batch " + dir_ + "/bad.yaml --samples 2 --out " + dir_ + "/bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("batch.perturb.thrust_limit.uniform_pct"), std::string::npos) << r.err;
  std::ofstream(dir_ + "/none.yaml") << shortScenario("");
  r = run("batch " + dir_ + "/none.yaml --out " + dir_ + "/none");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'batch:' section"), std::string::npos) << r.err;
  r = run(batch("x", "--controllers tvlqr,pid"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--controllers"), std::string::npos) << r.err;
  r = run(batch("x", "--samples 0"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--samples"), std::string::npos) << r.err;
}

TEST_F(BatchCli, TuningNeverWorsensTheCostAndItsYamlIsIncluded) {
  const std::string yaml = dir_ + "/tuned.yaml";
  const CliResult r = run("tune " + dir_ + "/short.yaml --plan " + dir_ + "/plan/plan.csv --samples 2 --max-evals 6 "
                          "--validation-samples 0 --out " + yaml);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = slurp(yaml);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("tuned on: before ([0-9.e+-]+), after ([0-9.e+-]+)"))) << text;
  const double before = std::stod(m[1]), after = std::stod(m[2]);
  EXPECT_GT(before, 0);
  EXPECT_LE(after, before);
  // the file is a controller section: a scenario includes it and flies the tuned weights
  std::ofstream(dir_ + "/with_tuned.yaml") << shortScenario(kBatch, "include: tuned.yaml\n");
  const Scenario sc = loadScenario(dir_ + "/with_tuned.yaml");
  const YAML::Node y = YAML::LoadFile(yaml);
  EXPECT_EQ(sc.controller.type, ControllerType{"tvlqr"});
  EXPECT_DOUBLE_EQ(sc.controller.weights.along_m, y["controller"]["weights"]["along_m"].as<double>());
  EXPECT_DOUBLE_EQ(sc.controller.weights.torque_Nm, y["controller"]["weights"]["torque_Nm"].as<double>());
}

}  // namespace
}  // namespace tiltwing
