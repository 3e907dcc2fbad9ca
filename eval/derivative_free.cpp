#include "eval/derivative_free.h"

#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include <nlopt.hpp>

namespace tiltwing {

namespace {

const char* resultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval_reached";
    case nlopt::FTOL_REACHED: return "ftol_reached";
    case nlopt::XTOL_REACHED: return "xtol_reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval_reached";
    case nlopt::MAXTIME_REACHED: return "maxtime_reached";
    default: return "failure";
  }
}

// what NLopt calls: records every evaluation and the best one
struct Search {
  const std::function<double(const std::vector<double>&)>* f = nullptr;
  DfoResult* result = nullptr;
  int budget = 0;
  std::exception_ptr error;
  nlopt::opt* opt = nullptr;
  std::vector<double> x0;
  bool start_reused = false;  // NLopt's own first call at x0 is answered from the record

  double evaluate(const std::vector<double>& x) {
    if (static_cast<int>(result->history.size()) >= budget) {
      if (opt) opt->force_stop();
      return result->f;
    }
    double v = (*f)(x);
    if (!std::isfinite(v)) v = std::numeric_limits<double>::max();  // NLopt needs a number
    result->history.push_back(v);
    if (result->history.size() == 1 || v < result->f) {
      result->f = v;
      result->x = x;
    }
    return v;
  }
};

double trampoline(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  Search* s = static_cast<Search*>(data);
  if (!s->start_reused && x == s->x0) {
    s->start_reused = true;
    return s->result->f0;
  }
  try {
    return s->evaluate(x);
  } catch (...) {
    s->error = std::current_exception();
    s->opt->force_stop();
    return 0;
  }
}

}  // namespace

DfoResult minimizeDerivativeFree(const std::function<double(const std::vector<double>&)>& f,
                                 const std::vector<double>& x0, const std::vector<double>& lo,
                                 const std::vector<double>& hi, const DfoSettings& s) {
  const size_t n = x0.size();
  if (n == 0 || lo.size() != n || hi.size() != n) throw std::invalid_argument("minimizeDerivativeFree: sizes differ");
  for (size_t i = 0; i < n; ++i) {
    if (!(lo[i] <= x0[i] && x0[i] <= hi[i])) throw std::invalid_argument("minimizeDerivativeFree: x0 outside the bounds");
  }
  if (s.algorithm != "bobyqa" && s.algorithm != "cobyla") {
    throw std::invalid_argument("minimizeDerivativeFree: unknown algorithm '" + s.algorithm + "'");
  }
  if (s.max_evaluations < 1) throw std::invalid_argument("minimizeDerivativeFree: max_evaluations must be >= 1");
  DfoResult r;
  Search search;
  search.f = &f;
  search.result = &r;
  search.budget = s.max_evaluations;
  search.x0 = x0;
  // the start first, so the result can never be worse than it
  search.evaluate(x0);
  r.f0 = r.f;
  if (s.max_evaluations == 1) {
    r.status = "maxeval_reached";
    r.evaluations = 1;
    return r;
  }
  const nlopt::algorithm algo = s.algorithm == "bobyqa" && n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA;
  nlopt::opt opt(algo, static_cast<unsigned>(n));
  search.opt = &opt;
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(trampoline, &search);
  // NLopt counts its first call, at x0, answered from the record: max_evaluations calls in all
  opt.set_maxeval(s.max_evaluations);
  opt.set_xtol_rel(s.xtol_rel);
  opt.set_xtol_abs(s.xtol_abs);
  opt.set_ftol_rel(s.ftol_rel);
  if (s.initial_step > 0) opt.set_initial_step(std::vector<double>(n, s.initial_step));
  std::vector<double> x = x0;
  double fx = 0;
  try {
    r.status = resultName(opt.optimize(x, fx));
  } catch (const nlopt::forced_stop&) {
    r.status = search.error ? "error" : "maxeval_reached";
  } catch (const nlopt::roundoff_limited&) {
    r.status = "roundoff_limited";
  } catch (const std::runtime_error& e) {
    if (search.error) std::rethrow_exception(search.error);
    r.status = std::string("failure: ") + e.what();
  }
  if (search.error) std::rethrow_exception(search.error);
  r.evaluations = static_cast<int>(r.history.size());
  return r;
}

}  // namespace tiltwing
