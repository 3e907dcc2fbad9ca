// The sections of `tiltwing batch` and `tiltwing tune` (docs/evaluation.md). Every key is optional
// unless marked; a distribution (DIST) is a number or one of {uniform: [lo, hi]}, {normal: [mean,
// sigma]} (truncated at 3 sigma), {choice: [a, b, ...]}, and for factors also {uniform_pct: P} and
// {normal_pct: P} (around 1):
//
//   batch: {samples, seed, controllers: [open_loop, tvlqr], tube_band_deg, tube_min_speed_mps, trace_hz,
//           gust: {amplitude_mps: DIST (required), gradient_length_m: DIST, start_m: DIST, direction_deg: DIST},
//           turbulence: {w20_mps: DIST | intensity: light | moderate | severe, seed: per_sample | N},
//           perturb: {mass: DIST, wing_inertia: DIST, lift: DIST, drag: DIST, thrust_limit: DIST}}
//   tune:  {samples, seed, validation_samples, algorithm: bobyqa | cobyla, max_evaluations,
//           range_factor, weights: [along_m, ...], cost: {METRIC: scale, ...}, failure_cost}
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "common/decimal_number.h"
#include "eval/batch_metrics.h"
#include "eval/scenario.h"
#include "sim/controller_registry.h"

namespace tiltwing {

namespace {

constexpr long kMaxSeed = 9007199254740991L;  // 2^53 - 1: exact in YAML's numbers

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

// a DIST at `key` whose every possible draw lies in [lo, hi]; `factor` allows the *_pct forms
Distribution readDistribution(YamlMap& m, const char* key, const Distribution& def, double lo, double hi,
                              bool factor) {
  if (!m.has(key)) return def;
  if (!m.isMap(key)) return Distribution::fixed(m.number(key, def.a, lo, hi));
  YamlMap d = *m.map(key);
  const char* const kinds[] = {"uniform", "normal", "choice", "uniform_pct", "normal_pct"};
  const size_t n_kinds = factor ? 5 : 3;
  std::string given, expected;
  int count = 0;
  for (size_t i = 0; i < n_kinds; ++i) {
    expected += (i ? ", " : "") + std::string(kinds[i]);
    if (d.has(kinds[i])) {
      ++count;
      given = kinds[i];
    }
  }
  if (count == 0) {
    d.fail(nullptr, std::string("expected a number or a distribution, one of: ") + expected +
                        " (e.g. {uniform: [lo, hi]}" + (factor ? " or {uniform_pct: 10}" : "") + ")");
  }
  if (count > 1) d.fail(nullptr, "give one distribution, not several");
  Distribution r;
  if (given == "uniform") {
    const auto v = d.numbers("uniform", {}, 2, -1e12, 1e12);
    if (!(v[0] <= v[1])) d.fail("uniform", "needs lower <= upper, got [" + num(v[0]) + ", " + num(v[1]) + "]");
    r = {Distribution::Kind::Uniform, v[0], v[1], {}};
  } else if (given == "normal") {
    const auto v = d.numbers("normal", {}, 2, -1e12, 1e12);
    if (!(v[1] >= 0)) d.fail("normal", "needs [mean, sigma] with sigma >= 0, got sigma " + num(v[1]));
    r = {Distribution::Kind::Normal, v[0], v[1], {}};
  } else if (given == "choice") {
    const auto v = d.numbers("choice", {}, 0, -1e12, 1e12);
    r = {Distribution::Kind::Choice, v[0], v[0], v};
  } else if (given == "uniform_pct") {
    const double p = d.number("uniform_pct", 0, 0, 99);
    r = {Distribution::Kind::Uniform, 1 - p / 100, 1 + p / 100, {}};
  } else {
    const double p = d.number("normal_pct", 0, 0, 33);
    r = {Distribution::Kind::Normal, 1, p / 100, {}};
  }
  d.finish();
  if (r.lowest() < lo || r.highest() > hi) {
    m.fail(key, r.describe() + " can draw values outside [" + num(lo) + ", " + num(hi) + "] (draws span [" +
                    num(r.lowest()) + ", " + num(r.highest()) + "])");
  }
  return r;
}

void readGust(YamlMap m, const WindSettings& wind, GustDistribution* g) {
  g->enabled = true;
  // defaults: the scenario's own gust, if it has one, else the wind model's defaults
  const GustSettings base = wind.gust;
  if (!m.has("amplitude_mps")) m.fail(nullptr, "missing required key '" + m.path() + ".amplitude_mps'");
  g->amplitude_mps = readDistribution(m, "amplitude_mps", Distribution::fixed(base.amplitude_mps), -100, 100, false);
  g->gradient_length_m =
      readDistribution(m, "gradient_length_m", Distribution::fixed(base.gradient_length_m), 0.1, 1e4, false);
  g->start_m = readDistribution(m, "start_m", Distribution::fixed(base.start_m), -1e6, 1e6, false);
  g->direction_deg = readDistribution(m, "direction_deg", Distribution::fixed(base.direction_deg), -360, 360, false);
  m.finish();
}

void readTurbulence(YamlMap m, const WindSettings& wind, TurbulenceDistribution* t) {
  t->enabled = true;
  if (m.has("intensity") && m.has("w20_mps")) m.fail("w20_mps", "give either 'intensity' or 'w20_mps', not both");
  double w20 = wind.dryden.enabled ? wind.dryden.w20_mps : DrydenSettings().w20_mps;
  if (m.has("intensity")) {
    // MIL-F-8785C: W20 = 15, 30, 45 kt
    const std::string level = m.string("intensity", "light", {"light", "moderate", "severe"});
    w20 = (level == "light" ? 15 : level == "moderate" ? 30 : 45) * 0.514444;
  }
  t->w20_mps = readDistribution(m, "w20_mps", Distribution::fixed(w20), 0, 100, false);
  const std::string seed = m.string("seed", "per_sample");
  if (seed != "per_sample") {
    // a decimal whole number (std::stoll alone took " 5" and "+5"); below 2^53 a double holds it exactly
    double v = -1;
    if (parseDecimal(seed, &v) != DecimalStatus::Ok || v != std::floor(v) || v < 0 || v > double(kMaxSeed)) {
      m.fail("seed", "expected 'per_sample' or a whole number in [0, 2^53), got '" + seed + "'");
    }
    t->seed_per_sample = false;
    t->seed = static_cast<uint64_t>(v);
  }
  m.finish();
}

void readPerturb(YamlMap m, PerturbationDistribution* p) {
  // factors on the nominal aircraft: positive, and within a factor of 10
  p->mass = readDistribution(m, "mass", p->mass, 0.1, 10, true);
  p->wing_inertia = readDistribution(m, "wing_inertia", p->wing_inertia, 0.1, 10, true);
  p->lift = readDistribution(m, "lift", p->lift, 0.1, 10, true);
  p->drag = readDistribution(m, "drag", p->drag, 0.1, 10, true);
  p->thrust_limit = readDistribution(m, "thrust_limit", p->thrust_limit, 0.1, 10, true);
  m.finish();
}

void readBatch(YamlMap m, const WindSettings& wind, BatchSettings* b) {
  b->present = true;
  b->samples = m.integer("samples", b->samples, 1, 100000000);
  b->seed = static_cast<uint64_t>(m.integer("seed", static_cast<long>(b->seed), 0, kMaxSeed));
  std::set<std::string> seen;
  for (const LocatedString& c : m.stringList("controllers")) {
    ControllerType t;
    if (!parseControllerType(c.value, &t)) {
      throw ScenarioError(c.where + ": key '" + m.path() + ".controllers': unknown controller '" + c.value +
                          "' (expected one of: " + controllerNames() + ")");
    }
    if (!seen.insert(c.value).second) {
      throw ScenarioError(c.where + ": key '" + m.path() + ".controllers': controller '" + c.value + "' given twice");
    }
    b->controllers.push_back(t);
  }
  b->tube_band_deg = m.number("tube_band_deg", b->tube_band_deg, 0, 90);
  b->tube_min_speed_mps = m.number("tube_min_speed_mps", b->tube_min_speed_mps, 0, 1000);
  b->trace_hz = m.number("trace_hz", b->trace_hz, 0, 1000);
  if (auto s = m.map("gust")) readGust(*s, wind, &b->gust);
  if (auto s = m.map("turbulence")) readTurbulence(*s, wind, &b->turbulence);
  if (auto s = m.map("perturb")) readPerturb(*s, &b->perturb);
  m.finish();
}

void readTune(YamlMap m, TuneSettings* t) {
  t->samples = m.integer("samples", t->samples, 1, 100000);
  t->seed = static_cast<uint64_t>(m.integer("seed", static_cast<long>(t->seed), 0, kMaxSeed));
  t->validation_samples = m.integer("validation_samples", t->validation_samples, 0, 100000);
  t->algorithm = m.string("algorithm", t->algorithm, {"bobyqa", "cobyla"});
  t->max_evaluations = static_cast<int>(m.integer("max_evaluations", t->max_evaluations, 1, 100000));
  t->range_factor = m.number("range_factor", t->range_factor, 1.01, 1e4);
  if (m.has("weights")) {
    t->weights.clear();
    std::set<std::string> seen;
    for (const LocatedString& w : m.stringList("weights")) {
      TrackingWeights probe;
      if (!trackingWeight(&probe, w.value)) {
        std::string list;
        for (const std::string& n : trackingWeightNames()) list += (list.empty() ? "" : ", ") + n;
        throw ScenarioError(w.where + ": key '" + m.path() + ".weights': unknown weight '" + w.value +
                            "' (expected some of: " + list + ")");
      }
      if (!seen.insert(w.value).second) {
        throw ScenarioError(w.where + ": key '" + m.path() + ".weights': weight '" + w.value + "' given twice");
      }
      t->weights.push_back(w.value);
    }
    if (t->weights.empty()) m.fail("weights", "needs at least one weight to tune");
  }
  if (auto c = m.map("cost")) {
    // every metric of batch.csv may be a cost term; unknown names are caught by finish()
    t->cost.clear();
    for (const BatchMetric& bm : batchMetrics()) {
      if (c->has(bm.name)) t->cost[bm.name] = c->number(bm.name, 1, 1e-9, 1e9);
    }
    c->finish();
    if (t->cost.empty()) m.fail("cost", "needs at least one METRIC: scale term");
  }
  t->failure_cost = m.number("failure_cost", t->failure_cost, 0, 1e12);
  m.finish();
}

}  // namespace

void parseBatchSections(YamlMap& root, Scenario* sc) {
  if (auto s = root.map("batch")) readBatch(*s, sc->wind, &sc->batch);
  if (auto s = root.map("tune")) readTune(*s, &sc->tune);
}

}  // namespace tiltwing
