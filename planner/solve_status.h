// Solver outcome as a status, apart from errors in the user's input (OSQP style).
#pragma once

#include <string>

namespace tiltwing {

/// Outcome of one optimisation solve.
enum class SolveStatus {
  Solved,          // converged to the requested tolerance
  Inaccurate,      // converged to an acceptable, looser tolerance
  Infeasible,      // the solver proved or detected infeasibility
  IterationLimit,  // stopped at the iteration or time limit
  NumericalError,  // the solver failed (restoration failure, NaN, ...)
};

/// Lower-case name used in logs and summary.json.
inline const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Solved: return "solved";
    case SolveStatus::Inaccurate: return "inaccurate";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::IterationLimit: return "iteration_limit";
    case SolveStatus::NumericalError: return "numerical_error";
  }
  return "unknown";
}

/// True for solved and inaccurate: the result can be used.
inline bool usable(SolveStatus s) { return s == SolveStatus::Solved || s == SolveStatus::Inaccurate; }

}  // namespace tiltwing
