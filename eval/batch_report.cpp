#include "eval/batch_report.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <map>

#include "eval/batch_metrics.h"
#include "eval/sim_stage.h"
#include "eval/summary.h"
#include "common/atomic_file.h"

namespace tiltwing {

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

std::string pct(double f) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f%%", 100 * f);
  return buf;
}

std::string short3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

// a CSV field: quoted when it holds a comma, a quote or a newline
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

// summary.json's `tracking` object of one run, which the checks read
nlohmann::json trackingOf(const SampleRun& run, const Scenario& sc) {
  SimResult r;
  r.status = run.status;
  r.message = run.message;
  r.metrics = run.metrics;
  return trackingSummary(r, sc, "plan.csv");
}

bool isPlannerCheck(const Check& c) { return c.metric.compare(0, 8, "planner.") == 0; }

}  // namespace

FailureCriteria failureCriteria(const Scenario& sc) {
  FailureCriteria f;
  for (const Check& c : sc.checks) (isPlannerCheck(c) ? f.plan_checks : f.checks).push_back(c);
  if (!sc.checks.empty()) {
    f.source = "scenario checks";
    return f;
  }
  // documented in docs/evaluation.md: 5 m of altitude, the paper's alpha_e bound (15 deg, Table I's
  // stall margin) where the wing carries load, and arriving within 1 m/s of V_f over the ground,
  // averaged over the last second
  f.source = "default thresholds";
  const nlohmann::json schema = {{"tracking", trackingSummary(SimResult(), sc, "plan.csv")}};
  const char* const defaults[] = {"max_alt_dev_m <= 5", "max_loaded_alpha_e_deg <= 15",
                                  "abs(final_ground_speed_err_mps) <= 1"};
  for (size_t i = 0; i < 3; ++i) {
    f.checks.push_back(parseCheck(defaults[i], "default", "batch failure[" + std::to_string(i) + "]", schema));
  }
  return f;
}

void judgeOutcome(const FailureCriteria& criteria, const Scenario& sc, ControllerOutcome* o) {
  const size_t n = o->runs.size();
  o->failed_checks.assign(n, {});
  o->failed.assign(n, false);
  for (size_t i = 0; i < n; ++i) {
    const SampleRun& run = o->runs[i];
    const nlohmann::json summary = {{"tracking", trackingOf(run, sc)}};
    for (size_t c = 0; c < criteria.checks.size(); ++c) {
      // an unfinished flight fails every check: its metrics cover part of the transition only
      if (run.status != SimStatus::Ok || !evaluateCheck(criteria.checks[c], summary).passed) {
        o->failed_checks[i].push_back(c);
      }
    }
    o->failed[i] = run.status != SimStatus::Ok || !o->failed_checks[i].empty();
  }
}

std::string batchCsvHeader() {
  std::string h =
      "sample,seed,controller,status,failed,failed_checks,gust_amplitude_mps,gust_gradient_length_m,gust_start_m,"
      "gust_direction_deg,turbulence_w20_mps,turbulence_seed,mass_factor,wing_inertia_factor,lift_factor,"
      "drag_factor,thrust_limit_factor";
  for (const BatchMetric& m : batchMetrics()) h += std::string(",") + m.name;
  return h + ",message";
}

void writeBatchCsv(const std::string& path, const BatchReport& r) {
  AtomicFile f(path);
  std::ostream& o = f.stream();
  o << batchCsvHeader() << "\n";
  for (size_t i = 0; i < r.samples.size(); ++i) {
    const BatchSample& s = r.samples[i];
    const GustSettings& g = s.wind.gust;
    const DrydenSettings& d = s.wind.dryden;
    const ModelPerturbation& p = s.perturbation;
    for (const ControllerOutcome& out : r.outcomes) {
      const SampleRun& run = out.runs[i];
      std::string failed;
      for (size_t c : out.failed_checks[i]) failed += (failed.empty() ? "" : ";") + r.criteria.checks[c].text;
      char seed[24];
      std::snprintf(seed, sizeof(seed), "%" PRIu64, s.seed);
      char tseed[24];
      std::snprintf(tseed, sizeof(tseed), "%" PRIu64, d.enabled ? d.seed : uint64_t{0});
      o << s.index << ',' << seed << ',' << out.controller << ',' << toString(run.status) << ','
        << (out.failed[i] ? 1 : 0) << ',' << csvField(failed) << ',' << num(g.enabled ? g.amplitude_mps : 0) << ','
        << num(g.enabled ? g.gradient_length_m : 0) << ',' << num(g.enabled ? g.start_m : 0) << ','
        << num(g.enabled ? g.direction_deg : 0) << ',' << num(d.enabled ? d.w20_mps : 0) << ',' << tseed << ','
        << num(p.mass) << ',' << num(p.wing_inertia) << ',' << num(p.lift) << ',' << num(p.drag) << ','
        << num(p.thrust_limit);
      for (const BatchMetric& m : batchMetrics()) o << ',' << num(m.value(run));
      o << ',' << csvField(run.message) << '\n';
    }
  }
  f.commit();
}

namespace {

struct Containment {
  double literal = 0;        // share of samples with gamma inside the tube at every row
  double time_inside = 0;    // mean share of rows inside the tube
  double band_air = 0;       // share of samples within the tube +- band, air-relative gamma
  double band_ground = 0;    // the same with the flight-path angle over the ground
};

Containment containment(const ControllerOutcome& o, double band) {
  Containment c;
  const double n = static_cast<double>(std::max<size_t>(o.runs.size(), 1));
  for (const SampleRun& r : o.runs) {
    // an unfinished flight was not contained
    const bool ok = r.status == SimStatus::Ok;
    c.literal += ok && r.metrics.tube_exit_fraction == 0;
    c.time_inside += ok ? 1 - r.metrics.tube_exit_fraction : 0;
    c.band_air += ok && r.tube.max_air_deg <= band;
    c.band_ground += ok && r.tube.max_ground_deg <= band;
  }
  c.literal /= n, c.time_inside /= n, c.band_air /= n, c.band_ground /= n;
  return c;
}

double failureRate(const ControllerOutcome& o) {
  long f = 0;
  for (bool b : o.failed) f += b;
  return o.failed.empty() ? 0 : static_cast<double>(f) / static_cast<double>(o.failed.size());
}

// share of samples that failed check k (an unfinished flight fails every check)
double checkFailureRate(const ControllerOutcome& o, size_t k) {
  long f = 0;
  for (const auto& fc : o.failed_checks) f += std::find(fc.begin(), fc.end(), k) != fc.end();
  return o.failed_checks.empty() ? 0 : static_cast<double>(f) / static_cast<double>(o.failed_checks.size());
}

double unfinishedRate(const ControllerOutcome& o) {
  long f = 0;
  for (const SampleRun& r : o.runs) f += r.status != SimStatus::Ok;
  return o.runs.empty() ? 0 : static_cast<double>(f) / static_cast<double>(o.runs.size());
}

nlohmann::json distributionJson(const BatchSettings& b) {
  nlohmann::json j = nlohmann::json::object();
  if (b.gust.enabled) {
    j["gust"] = {{"amplitude_mps", b.gust.amplitude_mps.describe()},
                 {"gradient_length_m", b.gust.gradient_length_m.describe()},
                 {"start_m", b.gust.start_m.describe()},
                 {"direction_deg", b.gust.direction_deg.describe()}};
  }
  if (b.turbulence.enabled) {
    j["turbulence"] = {{"w20_mps", b.turbulence.w20_mps.describe()},
                       {"seed", b.turbulence.seed_per_sample ? nlohmann::json("per_sample")
                                                             : nlohmann::json(b.turbulence.seed)}};
  }
  const PerturbationDistribution& p = b.perturb;
  j["perturb"] = {{"mass", p.mass.describe()},
                  {"wing_inertia", p.wing_inertia.describe()},
                  {"lift", p.lift.describe()},
                  {"drag", p.drag.describe()},
                  {"thrust_limit", p.thrust_limit.describe()}};
  return j;
}

}  // namespace

nlohmann::json batchSummary(const BatchReport& r) {
  const Scenario& sc = *r.scenario;
  const double band = sc.batch.tube_band_deg;
  nlohmann::json j;
  j["samples"] = r.samples.size();
  j["first_sample"] = r.first_sample;
  j["seed"] = r.seed;
  j["threads"] = r.threads;
  j["plan"] = r.plan_source;
  nlohmann::json names = nlohmann::json::array();
  long steps = 0;
  for (const ControllerOutcome& o : r.outcomes) {
    names.push_back(o.controller);
    for (const SampleRun& run : o.runs) steps += run.metrics.steps;
  }
  j["controllers"] = names;
  const double n = static_cast<double>(r.samples.size());
  j["timing"] = {{"flight_wall_s", jsonNumber(r.flight_wall_s)},
                 {"design_wall_s", jsonNumber(r.design_wall_s)},
                 {"samples_per_s", jsonNumber(r.flight_wall_s > 0 ? n / r.flight_wall_s : 0)},
                 {"simulations_per_s",
                  jsonNumber(r.flight_wall_s > 0 ? n * static_cast<double>(r.outcomes.size()) / r.flight_wall_s : 0)},
                 {"physics_steps_per_s", jsonNumber(r.flight_wall_s > 0 ? static_cast<double>(steps) / r.flight_wall_s : 0)}};
  j["distributions"] = distributionJson(sc.batch);

  nlohmann::json crit;
  crit["source"] = r.criteria.source;
  nlohmann::json list = nlohmann::json::array();
  for (const Check& c : r.criteria.checks) list.push_back(c.text);
  crit["checks"] = list;
  crit["also"] = "a flight that does not finish (status other than ok) fails every check";
  if (!r.criteria.plan_checks.empty()) {
    nlohmann::json pc;
    if (!r.plan_check_results.empty()) {
      pc = checksSummary(r.criteria.plan_checks, r.plan_check_results, "");
    } else {
      pc = checksSummary(r.criteria.plan_checks, {}, r.plan_checks_note.empty() ? "not evaluated" : r.plan_checks_note);
    }
    crit["plan_checks"] = pc;
  }
  j["failure_criteria"] = crit;
  j["tube_band_deg"] = band;
  j["tube_min_speed_mps"] = sc.batch.tube_min_speed_mps;

  nlohmann::json per = nlohmann::json::object();
  for (const ControllerOutcome& o : r.outcomes) {
    nlohmann::json c;
    long failures = 0, completed = 0;
    nlohmann::json status = nlohmann::json::object();
    for (size_t i = 0; i < o.runs.size(); ++i) {
      failures += o.failed[i];
      completed += o.runs[i].status == SimStatus::Ok;
      const std::string s = toString(o.runs[i].status);
      status[s] = status.value(s, 0) + 1;
    }
    c["samples"] = o.runs.size();
    c["completed"] = completed;
    c["failures"] = failures;
    c["failure_rate"] = jsonNumber(failureRate(o));
    c["unfinished_rate"] = jsonNumber(unfinishedRate(o));
    c["status"] = status;
    // per check, and per metric (the checks on it)
    nlohmann::json checks = nlohmann::json::array();
    std::map<std::string, std::vector<size_t>> by_metric;
    for (size_t k = 0; k < r.criteria.checks.size(); ++k) {
      long f = 0, only = 0;
      for (size_t i = 0; i < o.failed_checks.size(); ++i) {
        const std::vector<size_t>& fc = o.failed_checks[i];
        const bool in = std::find(fc.begin(), fc.end(), k) != fc.end();
        f += in;
        // finished, and failed this check and no other
        only += in && fc.size() == 1 && o.runs[i].status == SimStatus::Ok;
      }
      checks.push_back({{"check", r.criteria.checks[k].text},
                        {"failures", f},
                        {"failure_rate", jsonNumber(checkFailureRate(o, k))},
                        {"only_failure", only}});
      const std::string& metric = r.criteria.checks[k].metric;
      by_metric[metric.substr(metric.find('.') + 1)].push_back(k);
    }
    c["checks"] = checks;
    const Containment t = containment(o, band);
    c["tube_containment"] = {
        {"literal_fraction", jsonNumber(t.literal)},
        {"literal_definition", "samples whose air-relative gamma stayed inside the planned tube at every logged row"},
        {"mean_time_inside_fraction", jsonNumber(t.time_inside)},
        {"band_deg", band},
        {"band_min_speed_mps", sc.batch.tube_min_speed_mps},
        {"band_fraction", jsonNumber(t.band_air)},
        {"ground_band_fraction", jsonNumber(t.band_ground)},
        {"band_definition", "finished samples whose gamma stayed within the planned tube widened by +-band_deg at "
                            "every row where the planned speed is at least band_min_speed_mps (band_fraction: "
                            "air-relative gamma; ground_band_fraction: gamma over the ground)"}};
    nlohmann::json metrics = nlohmann::json::object();
    for (const BatchMetric& m : batchMetrics()) {
      // statistics over the finished flights: an unfinished one's metrics cover part of the flight
      std::vector<double> v;
      for (const SampleRun& run : o.runs) {
        if (run.status == SimStatus::Ok) v.push_back(m.value(run));
      }
      const MetricStats s = metricStats(v);
      nlohmann::json e = {{"mean", jsonNumber(s.mean)}, {"p95", jsonNumber(s.p95)}, {"max", jsonNumber(s.max)},
                          {"min", jsonNumber(s.min)}, {"n", s.n}};
      auto it = by_metric.find(m.name);
      if (it == by_metric.end()) {
        e["failure_rate"] = nullptr;  // no check on this metric
      } else {
        long f = 0;
        for (size_t i = 0; i < o.runs.size(); ++i) {
          bool any = false;
          for (size_t k : it->second) {
            any = any || std::find(o.failed_checks[i].begin(), o.failed_checks[i].end(), k) != o.failed_checks[i].end();
          }
          f += any;
        }
        e["failure_rate"] = jsonNumber(o.runs.empty() ? 0 : double(f) / o.runs.size());
      }
      metrics[m.name] = e;
    }
    c["metrics"] = metrics;
    nlohmann::json first = nlohmann::json::array();
    for (size_t i = 0; i < o.runs.size() && first.size() < 5; ++i) {
      if (o.runs[i].status != SimStatus::Ok) {
        first.push_back({{"sample", r.samples[i].index}, {"status", toString(o.runs[i].status)},
                         {"message", o.runs[i].message}});
      }
    }
    c["unfinished_examples"] = first;
    per[o.controller] = c;
  }
  j["per_controller"] = per;
  return j;
}

std::string comparisonTable(const BatchReport& r) {
  const double band = r.scenario->batch.tube_band_deg;
  std::string head = "| |", rule = "|---|";
  for (const ControllerOutcome& o : r.outcomes) head += " " + o.controller + " |", rule += "---|";
  std::string t = head + "\n" + rule + "\n";
  auto row = [&](const std::string& name, auto cell) {
    t += "| " + name + " |";
    for (const ControllerOutcome& o : r.outcomes) t += " " + cell(o) + " |";
    t += "\n";
  };
  row("failure rate (" + r.criteria.source + ")", [](const ControllerOutcome& o) { return pct(failureRate(o)); });
  // the failures split by criterion: a sample can fail several, so these need not add up
  row("… did not finish", [](const ControllerOutcome& o) { return pct(unfinishedRate(o)); });
  for (size_t k = 0; k < r.criteria.checks.size(); ++k) {
    row("… fails " + r.criteria.checks[k].text, [&](const ControllerOutcome& o) { return pct(checkFailureRate(o, k)); });
  }
  row("γ inside the planned tube, every row (literal)",
      [&](const ControllerOutcome& o) { return pct(containment(o, band).literal); });
  row("mean share of rows inside the tube", [&](const ControllerOutcome& o) { return pct(containment(o, band).time_inside); });
  char b[160];
  const double vmin = r.scenario->batch.tube_min_speed_mps;
  std::snprintf(b, sizeof(b), "γ within tube ± %g° where V_ref ≥ %g m/s (air-relative)", band, vmin);
  row(b, [&](const ControllerOutcome& o) { return pct(containment(o, band).band_air); });
  std::snprintf(b, sizeof(b), "γ within tube ± %g° where V_ref ≥ %g m/s (over the ground)", band, vmin);
  row(b, [&](const ControllerOutcome& o) { return pct(containment(o, band).band_ground); });
  for (const BatchMetric& m : batchMetrics()) {
    if (!m.key) continue;
    row(std::string(m.name) + " mean / p95 / max", [&](const ControllerOutcome& o) {
      std::vector<double> v;
      for (const SampleRun& run : o.runs) {
        if (run.status == SimStatus::Ok) v.push_back(m.value(run));
      }
      const MetricStats s = metricStats(v);
      return s.n ? short3(s.mean) + " / " + short3(s.p95) + " / " + short3(s.max) : std::string("n/a");
    });
  }
  return t;
}

}  // namespace tiltwing
