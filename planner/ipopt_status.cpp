#include "planner/ipopt_status.h"

namespace tiltwing {

SolveStatus ipoptStatus(Ipopt::ApplicationReturnStatus st, const std::string& section, std::string* msg) {
  using A = Ipopt::ApplicationReturnStatus;
  switch (st) {
    case A::Solve_Succeeded:
      return SolveStatus::Solved;
    case A::Solved_To_Acceptable_Level:
    case A::Feasible_Point_Found:
      *msg = "IPOPT: solved to the acceptable tolerance only";
      return SolveStatus::Inaccurate;
    case A::Infeasible_Problem_Detected:
      *msg = "IPOPT: converged to a point of local infeasibility";
      return SolveStatus::Infeasible;
    case A::Maximum_Iterations_Exceeded:
      *msg = "IPOPT: iteration limit reached (raise " + section + ".max_iter)";
      return SolveStatus::IterationLimit;
    case A::Maximum_CpuTime_Exceeded:
      *msg = "IPOPT: CPU time limit reached";
      return SolveStatus::IterationLimit;
    case A::Search_Direction_Becomes_Too_Small:
      *msg = "IPOPT: search direction became too small (" + section + ".tol may be too tight)";
      return SolveStatus::NumericalError;
    case A::Restoration_Failed:
      *msg = "IPOPT: restoration phase failed (often an infeasible problem)";
      return SolveStatus::NumericalError;
    case A::Diverging_Iterates:
      *msg = "IPOPT: iterates diverged";
      return SolveStatus::NumericalError;
    case A::Invalid_Number_Detected:
      *msg = "IPOPT: NaN or Inf in a function evaluation";
      return SolveStatus::NumericalError;
    case A::Error_In_Step_Computation:
      *msg = "IPOPT: error in the step computation";
      return SolveStatus::NumericalError;
    case A::Not_Enough_Degrees_Of_Freedom:
      *msg = "IPOPT: not enough degrees of freedom (too many fixed variables?)";
      return SolveStatus::NumericalError;
    default:
      *msg = "IPOPT: failed with return status " + std::to_string(static_cast<int>(st));
      return SolveStatus::NumericalError;
  }
}

}  // namespace tiltwing
