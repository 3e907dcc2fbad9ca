#include "eval/controller_tuner.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include "eval/batch_metrics.h"
#include "eval/batch_stage.h"

namespace tiltwing {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);  // the YAML reloads to the tuned weights
  return buf;
}

}  // namespace

double flightCost(const TuneSettings& t, const SampleRun& run) {
  if (run.status != SimStatus::Ok) return t.failure_cost;
  double c = 0;
  for (const auto& [name, scale] : t.cost) {
    const BatchMetric* m = findBatchMetric(name);
    const double v = m ? m->value(run) : NAN;
    if (!std::isfinite(v)) return t.failure_cost;
    c += (v / scale) * (v / scale);
  }
  return c;
}

double closedLoopCost(const TuneSettings& t, const std::vector<SampleRun>& runs) {
  if (runs.empty()) return 0;
  double sum = 0;
  for (const SampleRun& r : runs) sum += flightCost(t, r);
  return sum / static_cast<double>(runs.size());
}

double evaluateController(const TuneProblem& p, const TuneSettings& t, const ControllerSettings& controller,
                          std::vector<SampleRun>* runs_out) {
  const std::unique_ptr<TrackingDesign> design =
      designController(p.nominal, p.params, *p.plan, *p.scenario, controller);
  if (design->status() != SimStatus::Ok) {
    if (runs_out) runs_out->clear();
    return t.failure_cost;
  }
  FlightJob job;
  job.nominal = p.nominal;
  job.params = p.params;
  job.sim = p.scenario->sim;
  job.designs = {design.get()};
  job.samples = &p.samples;
  job.threads = p.threads;
  job.trace_hz = 0;
  std::vector<std::vector<SampleRun>> runs = flySamples(job);
  const double cost = closedLoopCost(t, runs[0]);
  if (runs_out) *runs_out = std::move(runs[0]);
  return cost;
}

ControllerSettings withLogFactors(const ControllerSettings& c, const std::vector<std::string>& names,
                                  const std::vector<double>& x) {
  ControllerSettings out = c;
  for (size_t i = 0; i < names.size() && i < x.size(); ++i) {
    double* w = trackingWeight(&out.weights, names[i]);
    if (w) *w *= std::exp(x[i]);
  }
  return out;
}

TuneResult tuneController(const TuneProblem& p, const TuneSettings& t,
                          const std::function<void(int, double, double)>& on_evaluation) {
  TuneResult r;
  r.before = p.scenario->controller;
  r.before.type = ControllerType{"tvlqr"};
  const size_t n = t.weights.size();
  const double span = std::log(t.range_factor);
  const std::vector<double> x0(n, 0.0), lo(n, -span), hi(n, span);
  DfoSettings s;
  s.algorithm = t.algorithm;
  s.max_evaluations = t.max_evaluations;
  // a first step of a quarter of the range: a factor 1.8 for the default range of 10
  s.initial_step = span / 4;
  int k = 0;
  double best = 0;
  auto objective = [&](const std::vector<double>& x) {
    const double c = evaluateController(p, t, withLogFactors(r.before, t.weights, x));
    best = k == 0 ? c : std::min(best, c);
    ++k;
    if (on_evaluation) on_evaluation(k, c, best);
    return c;
  };
  r.search = minimizeDerivativeFree(objective, x0, lo, hi, s);
  r.cost_before = r.search.f0;
  r.cost_after = r.search.f;
  r.after = withLogFactors(r.before, t.weights, r.search.x);
  return r;
}

std::string controllerYaml(const ControllerSettings& c, const std::vector<std::string>& comment) {
  std::string y;
  for (const std::string& line : comment) y += "# " + line + "\n";
  y += "controller:\n";
  y += std::string("  type: ") + toString(c.type) + "\n";
  y += "  rate_hz: " + num(c.rate_hz) + "\n";
  y += "  linearise_every: " + std::to_string(c.linearise_every) + "\n";
  y += "  weights:\n";
  TrackingWeights w = c.weights;
  for (const std::string& name : trackingWeightNames()) y += "    " + name + ": " + num(*trackingWeight(&w, name)) + "\n";
  return y;
}

}  // namespace tiltwing
