// P1-dagger solved by the structured interior point (structured_ipm.h) on the same TNLP as IPOPT.
//
// Stage layout: stage k < N holds (tau_k, E_k) in slots (0, 1), stage N only E_N in slot 1. Row k (the
// dynamics, an equality) and row N + k (the acceleration limit, an inequality) belong to stage k and reach
// E_k, tau_k and E_{k+1}: stages k and k + 1. The Hessian is diagonal in E. So each stage has two
// variables and one equality row, and the KKT matrix is block tridiagonal with 3 x 3 blocks.
#include <string>
#include <utility>
#include <vector>

#include "common/cancellation.h"
#include "planner/speed_profile_internal.h"
#include "planner/speed_profile_nlp.h"
#include "planner/structured_ipm.h"
#include "planner/tnlp_stage_program.h"

namespace tiltwing {
namespace p1 {
namespace {

/// The TNLP's stage program with its objective multiplied by `scale`, as IPOPT's obj_scaling_factor:
/// the energy gradient delta_k / P_bar is ~1e-6, and the dual tolerance must see it at O(1).
class ScaledStageProgram : public TnlpStageProgram {
 public:
  ScaledStageProgram(Ipopt::TNLP& nlp, double scale, int stages, std::vector<int> var_stage,
                     std::vector<int> var_slot, std::vector<int> row_stage)
      : TnlpStageProgram(nlp, stages, std::move(var_stage), std::move(var_slot), std::move(row_stage)),
        scale_(scale) {}
  bool objective(const double* x, double* f) override {
    if (!TnlpStageProgram::objective(x, f)) return false;
    *f *= scale_;
    return true;
  }
  bool gradient(const double* x, double* grad) override {
    if (!TnlpStageProgram::gradient(x, grad)) return false;
    for (int i = 0; i < numVars(); ++i) grad[i] *= scale_;
    return true;
  }
  bool hessianValues(const double* x, double obj_factor, const double* lambda, double* values) override {
    return TnlpStageProgram::hessianValues(x, obj_factor * scale_, lambda, values);
  }

 private:
  double scale_;
};

}  // namespace

void solveStructured(const Data& dt, const SpeedProfileSettings& s, SpeedProfileResult* r) {
  r->solver = "structured";
  const int n = dt.n;
  std::vector<double> x0;
  startingPoint(dt, &x0);
  Ipopt::SmartPtr<SpeedProfileNlp> nlp = new SpeedProfileNlp(dt, std::move(x0));
  std::vector<int> var_stage(dt.numVars()), var_slot(dt.numVars()), row_stage(dt.numRows());
  for (int k = 0; k < n; ++k) {
    var_stage[dt.tauIndex(k)] = k;
    var_slot[dt.tauIndex(k)] = 0;
    row_stage[k] = row_stage[n + k] = k;
  }
  for (int k = 0; k <= n; ++k) {
    var_stage[dt.energyIndex(k)] = k;
    var_slot[dt.energyIndex(k)] = 1;
  }
  ScaledStageProgram prog(*nlp, dt.obj_scale, n + 1, std::move(var_stage), std::move(var_slot),
                          std::move(row_stage));
  StructuredIpmSettings is;
  is.max_iter = s.max_iter;
  is.tol = s.tol;
  StructuredIpm<2, 1> ipm(is);
  std::string err;
  if (!ipm.setup(prog, &err)) {
    r->status = SolveStatus::NumericalError;
    r->message = "structured IPM: " + err;
    return;
  }
  IpmPoint pt;
  const StructuredIpmResult out = ipm.solve(prog, &pt, false);
  if (out.cancelled) throwIfCancelled("the P1 speed profile (structured IPM)");
  r->status = out.status;
  r->iterations = out.iterations;
  switch (out.status) {
    case SolveStatus::Solved: break;
    case SolveStatus::Inaccurate: r->message = "structured IPM: solved to the acceptable tolerance only"; break;
    case SolveStatus::IterationLimit: r->message = "structured IPM: iteration limit reached (raise p1.max_iter)"; break;
    default: r->message = "structured IPM: " + out.message; break;
  }
  if (pt.valid()) fillResult(dt, pt.x, r);
}

}  // namespace p1
}  // namespace tiltwing
