// Tuning the tvlqr weights on closed-loop flights: each candidate set of weights is designed on the
// nominal model and flown through the same gust samples (common random numbers, so the objective is
// a deterministic function of the weights), and NLopt searches the weights in log space.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "eval/batch_runner.h"
#include "eval/batch_settings.h"
#include "eval/derivative_free.h"
#include "eval/scenario.h"

namespace tiltwing {

/// The cost of one flight: sum over the cost terms of (metric / scale)^2, or failure_cost when
/// the flight did not finish (or a metric is not finite).
double flightCost(const TuneSettings& t, const SampleRun& run);

/// The closed-loop cost of a set of flights: the mean of their flight costs.
double closedLoopCost(const TuneSettings& t, const std::vector<SampleRun>& runs);

/// What the tuner flies.
struct TuneProblem {
  const mjModel* nominal = nullptr;
  AircraftParams params;                 // nominal
  const Plan* plan = nullptr;
  const Scenario* scenario = nullptr;    // sim settings and the controller to start from
  std::vector<BatchSample> samples;      // the objective's samples
  int threads = 0;                       // 0: all cores
};

/// Cost of the tvlqr `controller` on the problem's samples; a design that fails costs failure_cost.
double evaluateController(const TuneProblem& p, const TuneSettings& t, const ControllerSettings& controller,
                          std::vector<SampleRun>* runs = nullptr);

/// Outcome of a tuning.
struct TuneResult {
  ControllerSettings before, after;      // the scenario's controller (as tvlqr) and the tuned one
  double cost_before = 0, cost_after = 0;
  DfoResult search;                      // NLopt's record (x: log factors of the tuned weights)
};

/// Tunes `t.weights` of the scenario's controller (as tvlqr), each within [w / f, w f] for
/// f = t.range_factor. `on_evaluation(k, cost, best)` is called after each evaluation.
TuneResult tuneController(const TuneProblem& p, const TuneSettings& t,
                          const std::function<void(int, double, double)>& on_evaluation = {});

/// The weights of `c` after applying log factors x to the named weights (x[i] for names[i]).
ControllerSettings withLogFactors(const ControllerSettings& c, const std::vector<std::string>& names,
                                  const std::vector<double>& x);

/// The tuned controller as a scenario section a scenario can `include:` (complete: type, rate,
/// linearise_every and every weight), after `comment` lines (each prefixed with "# ").
std::string controllerYaml(const ControllerSettings& c, const std::vector<std::string>& comment);

}  // namespace tiltwing
