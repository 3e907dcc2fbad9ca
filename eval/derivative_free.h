// Bound-constrained derivative-free minimisation through NLopt (LN_BOBYQA or LN_COBYLA), for
// objectives that are simulations: no gradients, and noise-free only with common random numbers.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace tiltwing {

/// Settings of a derivative-free minimisation.
struct DfoSettings {
  std::string algorithm = "bobyqa";  // bobyqa (LN_BOBYQA) | cobyla (LN_COBYLA)
  int max_evaluations = 60;          // objective evaluations, the starting point included
  double xtol_rel = 1e-4;            // stop when a step changes every coordinate by less (relative)
  double xtol_abs = 1e-4;            // ... or by less than this (absolute; x near 0)
  double ftol_rel = 1e-6;            // stop when the objective changes by less (relative)
  double initial_step = 0;           // first step in every coordinate; 0: NLopt's default
};

/// Outcome of a minimisation: the best point evaluated, never worse than the start.
struct DfoResult {
  std::vector<double> x;             // best point
  double f = 0;                      // objective there
  double f0 = 0;                     // objective at the starting point
  int evaluations = 0;
  std::string status;                // NLopt's outcome, e.g. "xtol_reached", "maxeval_reached"
  std::vector<double> history;       // objective of every evaluation, in order
};

/// Minimises f over the box [lo, hi] from x0 (inside it). The starting point is evaluated first, and
/// the best evaluated point is returned whatever NLopt's outcome (e.g. roundoff-limited). One
/// dimension uses COBYLA (BOBYQA needs two). Throws std::invalid_argument for inconsistent sizes or
/// bounds and an unknown algorithm; an exception in f stops the search and is rethrown.
DfoResult minimizeDerivativeFree(const std::function<double(const std::vector<double>&)>& f,
                                 const std::vector<double>& x0, const std::vector<double>& lo,
                                 const std::vector<double>& hi, const DfoSettings& s);

}  // namespace tiltwing
