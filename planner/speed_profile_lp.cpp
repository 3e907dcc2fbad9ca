// P1-dagger as an LP (time_weight = 0): CLP dual simplex and GLPK simplex backends.
#include <glpk.h>

#include <ClpSimplex.hpp>
#include <CoinTypes.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "planner/speed_profile_internal.h"

namespace tiltwing {
namespace p1 {

static_assert(std::is_same<CoinBigIndex, int>::value, "LpMatrix::start is passed to CLP as CoinBigIndex");

void buildLpMatrix(const Data& dt, LpMatrix* lp) {
  const int n = dt.n;
  lp->start.resize(dt.numVars() + 1);
  lp->row.resize(5 * n);
  lp->value.resize(5 * n);
  lp->row_lo.resize(dt.numRows());
  lp->row_hi.resize(dt.numRows());
  int nz = 0;
  // tau_k enters its dynamics row only
  for (int k = 0; k < n; ++k) {
    lp->start[dt.tauIndex(k)] = nz;
    lp->row[nz] = k;
    lp->value[nz++] = -dt.h[k];
  }
  // E_k enters dynamics and acceleration rows of steps k-1 (as E_{k+1}) and k (as E_k); rows sorted
  for (int k = 0; k <= n; ++k) {
    lp->start[dt.energyIndex(k)] = nz;
    if (k >= 1) {
      lp->row[nz] = k - 1;
      lp->value[nz++] = 1.0;
    }
    if (k < n) {
      lp->row[nz] = k;
      lp->value[nz++] = dt.h[k] * dt.c[k] - 1.0;
    }
    if (k >= 1) {
      lp->row[nz] = n + k - 1;
      lp->value[nz++] = 1.0;
    }
    if (k < n) {
      lp->row[nz] = n + k;
      lp->value[nz++] = -1.0;
    }
  }
  lp->start[dt.numVars()] = nz;
  for (int k = 0; k < n; ++k) {
    lp->row_lo[k] = lp->row_hi[k] = -dt.h[k] * dt.d[k];
    lp->row_lo[n + k] = 2 * dt.delta[k] * dt.accel_lo[k];
    lp->row_hi[n + k] = 2 * dt.delta[k] * dt.accel_hi[k];
  }
}

namespace {

// Column bounds and the scaled objective (energy term only) of the LP; size 2N+1.
void lpColumns(const Data& dt, std::vector<double>* lo, std::vector<double>* hi, std::vector<double>* obj) {
  const int nv = dt.numVars();
  lo->resize(nv);
  hi->resize(nv);
  obj->assign(nv, 0.0);
  for (int k = 0; k < dt.n; ++k) {
    (*lo)[dt.tauIndex(k)] = dt.tau_lo[k];
    (*hi)[dt.tauIndex(k)] = dt.tau_hi[k];
    (*obj)[dt.tauIndex(k)] = dt.obj_scale * dt.delta[k] / dt.power_max;
  }
  for (int k = 0; k <= dt.n; ++k) {
    (*lo)[dt.energyIndex(k)] = dt.e_lo[k];
    (*hi)[dt.energyIndex(k)] = dt.e_hi[k];
  }
}

// Deleter so that the GLPK problem is freed on every path out of solveGlpk.
struct GlpProbDeleter {
  void operator()(glp_prob* lp) const { glp_delete_prob(lp); }
};
using GlpProbPtr = std::unique_ptr<glp_prob, GlpProbDeleter>;

// Turns GLPK's (thread-local) terminal output off and restores the previous setting.
class TermOutGuard {
 public:
  TermOutGuard() : previous_(glp_term_out(GLP_OFF)) {}
  ~TermOutGuard() { glp_term_out(previous_); }
  TermOutGuard(const TermOutGuard&) = delete;
  TermOutGuard& operator=(const TermOutGuard&) = delete;

 private:
  int previous_;
};

const char* glpkReturnText(int ret) {
  switch (ret) {
    case GLP_EBADB: return "invalid initial basis";
    case GLP_ESING: return "singular basis matrix";
    case GLP_ECOND: return "ill-conditioned basis matrix";
    case GLP_EBOUND: return "inconsistent double bounds";
    case GLP_EFAIL: return "solver failure";
    case GLP_EOBJLL: return "objective lower limit reached";
    case GLP_EOBJUL: return "objective upper limit reached";
    case GLP_EITLIM: return "iteration limit exceeded";
    case GLP_ETMLIM: return "time limit exceeded";
    case GLP_ENOPFS: return "no primal feasible solution (presolver)";
    case GLP_ENODFS: return "no dual feasible solution (presolver)";
  }
  return "unknown return code";
}

}  // namespace

void solveClp(const Data& dt, const SpeedProfileSettings& /*s*/, SpeedProfileResult* r) {
  r->solver = "clp";
  LpMatrix lp;
  buildLpMatrix(dt, &lp);
  std::vector<double> col_lo, col_hi, obj;
  lpColumns(dt, &col_lo, &col_hi, &obj);

  ClpSimplex model;  // owns its data; freed on scope exit
  model.setLogLevel(0);
  model.loadProblem(dt.numVars(), dt.numRows(), lp.start.data(), lp.row.data(), lp.value.data(), col_lo.data(),
                    col_hi.data(), obj.data(), lp.row_lo.data(), lp.row_hi.data());
  model.setOptimizationDirection(1);
  // a dual crash basis cuts the iterations from the all-slack start ~4x (N = 8000, forward: 16644 -> 4495)
  model.crash(1000, 1);
  model.dual();
  r->iterations = model.numberIterations();
  const int st = model.status();
  char buf[256];
  switch (st) {
    case 0: r->status = SolveStatus::Solved; break;
    case 1:
      r->status = SolveStatus::Infeasible;
      std::snprintf(buf, sizeof buf, "CLP: primal infeasible (sum of primal infeasibilities %.3g)",
                    model.sumPrimalInfeasibilities());
      r->message = buf;
      break;
    case 2:
      r->status = SolveStatus::NumericalError;
      r->message = "CLP: dual infeasible (unbounded), which a bounded P1 cannot be: numerical trouble";
      break;
    case 3:
      r->status = SolveStatus::IterationLimit;
      r->message = "CLP: stopped at the iteration limit";
      break;
    default:
      r->status = SolveStatus::NumericalError;
      std::snprintf(buf, sizeof buf, "CLP: stopped with status %d, secondary status %d", st, model.secondaryStatus());
      r->message = buf;
  }
  const double* x = model.primalColumnSolution();
  fillResult(dt, std::vector<double>(x, x + dt.numVars()), r);
}

void solveGlpk(const Data& dt, const SpeedProfileSettings& /*s*/, SpeedProfileResult* r) {
  r->solver = "glpk";
  LpMatrix lp;
  buildLpMatrix(dt, &lp);
  std::vector<double> col_lo, col_hi, obj;
  lpColumns(dt, &col_lo, &col_hi, &obj);

  GlpProbPtr prob(glp_create_prob());
  glp_prob* g = prob.get();
  glp_set_obj_dir(g, GLP_MIN);
  const int nv = dt.numVars(), nr = dt.numRows();
  glp_add_rows(g, nr);
  glp_add_cols(g, nv);
  for (int i = 0; i < nr; ++i) {
    const double lo = lp.row_lo[i], hi = lp.row_hi[i];
    glp_set_row_bnds(g, i + 1, lo == hi ? GLP_FX : GLP_DB, lo, hi);
  }
  for (int j = 0; j < nv; ++j) {
    const double lo = col_lo[j], hi = col_hi[j];
    glp_set_col_bnds(g, j + 1, lo == hi ? GLP_FX : GLP_DB, lo, hi);
    glp_set_obj_coef(g, j + 1, obj[j]);
  }
  // GLPK takes 1-based triplets (index 0 unused)
  const int nz = lp.start[nv];
  std::vector<int> ia(nz + 1), ja(nz + 1);
  std::vector<double> ar(nz + 1);
  for (int j = 0; j < nv; ++j)
    for (int q = lp.start[j]; q < lp.start[j + 1]; ++q) {
      ia[q + 1] = lp.row[q] + 1;
      ja[q + 1] = j + 1;
      ar[q + 1] = lp.value[q];
    }
  glp_load_matrix(g, nz, ia.data(), ja.data(), ar.data());
  {
    // glp_scale_prob reports to the terminal whatever msg_lev says; silence it for this call only
    const TermOutGuard quiet;
    glp_scale_prob(g, GLP_SF_AUTO);
  }

  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.meth = GLP_DUALP;
  parm.presolve = GLP_ON;
  const int ret = glp_simplex(g, &parm);
  r->iterations = glp_get_it_cnt(g);
  std::vector<double> x(nv);
  if (ret == GLP_ENOPFS) {
    r->status = SolveStatus::Infeasible;
    r->message = "GLPK: the presolver found no primal feasible solution";
    return;  // no iterate
  }
  if (ret != 0) {
    r->status = ret == GLP_EITLIM || ret == GLP_ETMLIM ? SolveStatus::IterationLimit : SolveStatus::NumericalError;
    r->message = std::string("GLPK: ") + glpkReturnText(ret);
  } else {
    switch (glp_get_status(g)) {
      case GLP_OPT: r->status = SolveStatus::Solved; break;
      case GLP_NOFEAS:
      case GLP_INFEAS:
        r->status = SolveStatus::Infeasible;
        r->message = "GLPK: primal infeasible";
        break;
      default:
        r->status = SolveStatus::NumericalError;
        r->message = "GLPK: finished without an optimal basis (status " + std::to_string(glp_get_status(g)) + ")";
    }
  }
  for (int j = 0; j < nv; ++j) x[j] = glp_get_col_prim(g, j + 1);
  fillResult(dt, x, r);
}

}  // namespace p1
}  // namespace tiltwing
