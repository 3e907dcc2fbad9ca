// A primal-dual interior-point method for smooth convex programs with stage-wise structure, factorising
// its KKT system block-tridiagonally in O(stages).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planner/solve_status.h"

namespace tiltwing {

/// A smooth convex program  min f(x)  s.t.  g_l <= g(x) <= g_u,  x_l <= x <= x_u  (|bound| >= 1e19: none),
/// its variables and rows grouped in stages 0 .. K-1: a row of stage k depends only on variables of stages
/// k and k+1, and the Hessian couples only variables of the same or neighbouring stages. Rows with
/// g_l = g_u are equalities and must be affine; a row bounded below only must be concave, above only
/// convex, on both sides affine; f convex. The callbacks follow IPOPT's TNLP (lower-triangular Hessian of
/// obj_factor f + sum_r lambda_r g_r), so that one formulation serves both solvers. With the `nonconvex`
/// setting the rows and f may be any smooth functions; then there is no line search (the step is cut only
/// by the fraction to the boundary), so it needs a start from which the Newton steps make progress, as the
/// refinement's start from Algorithm 1's plan does; otherwise it ends at the iteration limit, never solved.
/// A few global variables may couple every stage: varStage() = -1, varSlot() their index 0 .. NB-1;
/// they border the block-tridiagonal KKT matrix and are eliminated by a Schur complement.
class StageProgram {
 public:
  virtual ~StageProgram() = default;
  virtual int numVars() = 0;
  virtual int numRows() = 0;
  virtual int numStages() = 0;
  /// Stage and slot (0 .. vars per stage - 1) of variable i; stage of row r.
  virtual int varStage(int i) = 0;
  virtual int varSlot(int i) = 0;
  virtual int rowStage(int r) = 0;
  virtual bool bounds(double* xl, double* xu, double* gl, double* gu) = 0;
  virtual bool startingPoint(double* x) = 0;
  virtual bool objective(const double* x, double* f) = 0;
  virtual bool gradient(const double* x, double* grad) = 0;
  virtual bool rows(const double* x, double* g) = 0;
  virtual int jacobianNonzeros() = 0;
  virtual bool jacobianStructure(int* row, int* col) = 0;
  virtual bool jacobianValues(const double* x, double* values) = 0;
  virtual int hessianNonzeros() = 0;
  virtual bool hessianStructure(int* row, int* col) = 0;
  virtual bool hessianValues(const double* x, double obj_factor, const double* lambda, double* values) = 0;
  /// Polled once per iteration: true stops the solve (cancellation).
  virtual bool stopRequested() { return false; }
};

/// Settings of the structured interior-point method.
struct StructuredIpmSettings {
  int max_iter = 200;          // iterations per solve
  double tol = 1e-9;           // dual infeasibility and complementarity, scaled as IPOPT does (s_max = 100)
  double feas_tol = 1e-10;     // absolute violation of the rows (and of g(x) = slack)
  double acceptable_factor = 1e3;  // at the iteration limit, within factor x the tolerances: inaccurate
  double bound_push = 1e-2;    // cold start: distance into the bounds, relative to max(1, |bound|)
  double warm_push = 1e-9;     // warm start: the same, for the previous solution
  double warm_mu = 1e-9;       // warm start: complementarity products raised to at least this (the smaller
                               // of slack and multiplier rises); 1e-7 .. 1e-9 measured alike on P2
  double warm_mu_inactive = 3e-8;  // warm start: a bound or row whose slack is at least warm_inactive_slack
  double warm_inactive_slack = 1e-3;  // gets its multiplier raised to warm_mu_inactive / slack (its slack stays),
                               // so that the primal block keeps some curvature where nothing is active; not
                               // in the nonconvex mode (unmeasured there). 0: off
  double reg_primal = 1e-11;   // static regularisation of the primal block of the KKT matrix
  double reg_dual = 1e-11;     // and of the equality rows' block (quasi-definite)
  int refinement_steps = 2;    // iterative refinement against the unregularised KKT matrix, at most
  double refinement_tol = 1e-10;  // refinement stops once the residual is below this times the right-hand side
  double infeasible_dual = 1e8;  // multipliers beyond this (relative) trigger the infeasibility test
  double slack_reset = 0.9;    // an inequality row's slack jumps to g(x) where g(x) lies inside the bounds at
                               // no less than this fraction of the slack's distance to them (0: never). Not
                               // in the nonconvex mode, where it cost the refinement 3 iterations (63 vs 60)
  int print_level = 0;         // > 0: one line per iteration on stderr
  bool nonconvex = false;      // a nonconvex program (nonlinear equality rows, indefinite Hessian): IPOPT's
                               // inertia correction and monotone barrier, without its filter line search
};

/// Primal-dual point, in IPOPT's conventions: bound multipliers z >= 0, row multipliers lambda with
/// Lagrangian f + lambda^T g - z_lower^T (x - x_l) + z_upper^T (x - x_u).
struct IpmPoint {
  std::vector<double> x, z_lower, z_upper, lambda;
  bool valid() const { return !x.empty(); }
};

/// Outcome of one solve.
struct StructuredIpmResult {
  SolveStatus status = SolveStatus::NumericalError;
  int iterations = 0;
  double objective = 0;
  double primal_infeasibility = 0, dual_infeasibility = 0, complementarity = 0;
  int worst_row = -1;          // the most violated row when not solved (-1: none)
  double worst_violation = 0;
  std::string message;
  bool cancelled = false;      // stopRequested() returned true
};

/// Timing of the last solve's linear algebra (for the benchmarks).
struct StructuredIpmTiming {
  double factor_s = 0, solve_s = 0, assemble_s = 0, eval_s = 0;
  int factorizations = 0;
  int solves = 0;              // block-tridiagonal solves (directions and refinement steps)
};

/// Mehrotra predictor-corrector (the `nonconvex` setting: a monotone barrier) for StageProgram with up to
/// NX variables and NE equality rows per stage. Inequality rows and bounds are condensed into the primal
/// block, so the KKT matrix has blocks of NX + NE per stage, factorised by BlockTridiagonalLdlt and
/// bordered by the global variables. setup() sizes every buffer once; solve() allocates nothing while it
/// iterates.
template <int NX, int NE>
class StructuredIpm {
 public:
  explicit StructuredIpm(StructuredIpmSettings s = {});
  ~StructuredIpm();
  StructuredIpm(const StructuredIpm&) = delete;
  StructuredIpm& operator=(const StructuredIpm&) = delete;

  /// Reads the structure of `prog`; false (with `error`) if it is not stage-wise as declared.
  bool setup(StageProgram& prog, std::string* error);
  /// Re-reads the bounds of the program set up (a receding horizon's change between solves); false (with
  /// `error`) if a bound appeared, vanished or changed kind, which needs setup() again.
  bool refreshBounds(StageProgram& prog, std::string* error);
  /// Solves from `point` if it is valid and `warm`, else from prog.startingPoint(); `point` returns the
  /// final primal-dual point.
  StructuredIpmResult solve(StageProgram& prog, IpmPoint* point, bool warm);
  const StructuredIpmTiming& timing() const { return timing_; }
  StructuredIpmSettings& settings() { return s_; }

 private:
  struct Work;
  StructuredIpmSettings s_;
  std::unique_ptr<Work> w_;
  StructuredIpmTiming timing_;
};

}  // namespace tiltwing
