// P1-dagger with the time weight as a convex NLP, solved by IPOPT (MUMPS) with exact derivatives.
#include "planner/speed_profile_nlp.h"

#include "common/cancellation.h"
#include "planner/ipopt_linear_solver.h"
#include "planner/ipopt_status.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

namespace tiltwing {
namespace p1 {

using Ipopt::Index;
using Ipopt::Number;

SpeedProfileNlp::SpeedProfileNlp(const Data& data, std::vector<double> x0) : dt_(data), x_(std::move(x0)) {
  buildLpMatrix(dt_, &jac_);
}

bool SpeedProfileNlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                                   IndexStyleEnum& index_style) {
  n = dt_.numVars();
  m = dt_.numRows();
  nnz_jac_g = jac_.start[n];
  nnz_h_lag = dt_.n;  // diagonal in E_0..E_{N-1}; zeros when w_t = 0
  index_style = C_STYLE;
  return true;
}

bool SpeedProfileNlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  if (n != dt_.numVars() || m != dt_.numRows()) return false;
  for (int k = 0; k < dt_.n; ++k) {
    x_l[dt_.tauIndex(k)] = dt_.tau_lo[k];
    x_u[dt_.tauIndex(k)] = dt_.tau_hi[k];
  }
  for (int k = 0; k <= dt_.n; ++k) {
    x_l[dt_.energyIndex(k)] = dt_.e_lo[k];
    x_u[dt_.energyIndex(k)] = dt_.e_hi[k];
  }
  for (int i = 0; i < m; ++i) {
    g_l[i] = jac_.row_lo[i];
    g_u[i] = jac_.row_hi[i];
  }
  return true;
}

bool SpeedProfileNlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                                         bool init_lambda, Number*) {
  if (init_z || init_lambda || n != dt_.numVars()) return false;  // no warm start of multipliers
  if (init_x)
    for (Index i = 0; i < n; ++i) x[i] = x_[i];
  return true;
}

bool SpeedProfileNlp::eval_f(Index n, const Number* x, bool, Number& obj_value) {
  if (n != dt_.numVars()) return false;
  double energy = 0, time = 0;
  const double* e = x + dt_.energyIndex(0);
  for (int k = 0; k < dt_.n; ++k) {
    energy += x[k] * dt_.delta[k];
    if (dt_.time_weight > 0) {
      if (!(e[k] > 0)) return false;  // outside the domain of 1/sqrt(E)
      time += dt_.delta[k] / std::sqrt(e[k]);
    }
  }
  obj_value = energy / dt_.power_max + dt_.time_weight * time;
  return true;
}

bool SpeedProfileNlp::eval_grad_f(Index n, const Number* x, bool, Number* grad_f) {
  if (n != dt_.numVars()) return false;
  const double* e = x + dt_.energyIndex(0);
  double* ge = grad_f + dt_.energyIndex(0);
  for (int k = 0; k < dt_.n; ++k) {
    grad_f[k] = dt_.delta[k] / dt_.power_max;
    if (dt_.time_weight > 0) {
      if (!(e[k] > 0)) return false;
      // d/dE (delta / sqrt(E)) = -delta / (2 E^{3/2})
      ge[k] = -0.5 * dt_.time_weight * dt_.delta[k] / (e[k] * std::sqrt(e[k]));
    } else {
      ge[k] = 0;
    }
  }
  ge[dt_.n] = 0;  // E_N is not in the left-point time sum
  return true;
}

bool SpeedProfileNlp::eval_g(Index n, const Number* x, bool, Index m, Number* g) {
  if (n != dt_.numVars() || m != dt_.numRows()) return false;
  const int nn = dt_.n;
  const double* e = x + dt_.energyIndex(0);
  for (int k = 0; k < nn; ++k) {
    const double diff = e[k + 1] - e[k];
    g[k] = diff + dt_.h[k] * (dt_.c[k] * e[k] - x[k]);
    g[nn + k] = diff;
  }
  return true;
}

bool SpeedProfileNlp::eval_jac_g(Index n, const Number*, bool, Index m, Index nele_jac, Index* iRow, Index* jCol,
                                 Number* values) {
  if (n != dt_.numVars() || m != dt_.numRows() || nele_jac != jac_.start[n]) return false;
  if (values == nullptr) {
    for (Index j = 0; j < n; ++j)
      for (int q = jac_.start[j]; q < jac_.start[j + 1]; ++q) {
        iRow[q] = jac_.row[q];
        jCol[q] = j;
      }
  } else {
    for (Index q = 0; q < nele_jac; ++q) values[q] = jac_.value[q];
  }
  return true;
}

bool SpeedProfileNlp::eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number*, bool,
                             Index nele_hess, Index* iRow, Index* jCol, Number* values) {
  if (n != dt_.numVars() || m != dt_.numRows() || nele_hess != dt_.n) return false;
  if (values == nullptr) {
    for (int k = 0; k < dt_.n; ++k) iRow[k] = jCol[k] = dt_.energyIndex(k);
    return true;
  }
  // the constraints are linear, so only the objective contributes: d2/dE2 (delta / sqrt(E)) = 3 delta / (4 E^{5/2})
  const double* e = x + dt_.energyIndex(0);
  for (int k = 0; k < dt_.n; ++k) {
    if (dt_.time_weight > 0) {
      if (!(e[k] > 0)) return false;
      values[k] = obj_factor * dt_.time_weight * 0.75 * dt_.delta[k] / (e[k] * e[k] * std::sqrt(e[k]));
    } else {
      values[k] = 0;
    }
  }
  return true;
}

void SpeedProfileNlp::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*,
                                        Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                                        Ipopt::IpoptCalculatedQuantities*) {
  if (x != nullptr && n == dt_.numVars()) x_.assign(x, x + n);
}

bool SpeedProfileNlp::intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                                            Number, Number, Number, Index, const Ipopt::IpoptData*,
                                            Ipopt::IpoptCalculatedQuantities*) {
  return !cancelRequested();
}

void solveIpopt(const Data& dt, const SpeedProfileSettings& s, SpeedProfileResult* r) {
  r->solver = "ipopt";
  std::vector<double> x0;
  startingPoint(dt, &x0);
  try {
    Ipopt::SmartPtr<SpeedProfileNlp> nlp = new SpeedProfileNlp(dt, std::move(x0));
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::OptionsList& o = *app->Options();
    o.SetStringValue("sb", "yes");  // the banner prints even at print_level 0
    o.SetIntegerValue("print_level", 0);
    useRepeatableMumps(o);
    o.SetStringValue("mu_strategy", "adaptive");
    // MUMPS' permuting scaling (MC64) is for hard indefinite systems; this banded KKT system does not need
    // it, and dropping it halved the CPU time at N = 8000 (2.0 s -> 1.0 s) with identical iterates
    o.SetIntegerValue("mumps_permuting_scaling", 0);
    o.SetNumericValue("tol", s.tol);
    o.SetIntegerValue("max_iter", s.max_iter);
    o.SetStringValue("jac_c_constant", "yes");
    o.SetStringValue("jac_d_constant", "yes");
    o.SetStringValue("hessian_constant", dt.time_weight > 0 ? "no" : "yes");
    // the energy gradient delta_k / P_bar is ~1e-6: scale it to O(1) so that tol means something
    o.SetStringValue("nlp_scaling_method", "none");
    o.SetNumericValue("obj_scaling_factor", dt.obj_scale);
    // IPOPT relaxes bounds by 1e-8 and projects back at the end; at E = V_bar^2 that moves E by 1.6e-5,
    // a 0.012 N dynamics residual. P1's bounds are simple, so keep them exact.
    o.SetNumericValue("bound_relax_factor", 0.0);
    Ipopt::ApplicationReturnStatus st = app->Initialize();
    if (st != Ipopt::Solve_Succeeded) {
      r->status = SolveStatus::NumericalError;
      r->message = "IPOPT: initialisation failed (options)";
      return;
    }
    st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    // a requested stop is not a solver outcome
    if (st == Ipopt::User_Requested_Stop) throwIfCancelled("the P1 speed profile (IPOPT)");
    r->status = ipoptStatus(st, "p1", &r->message);
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
    if (Ipopt::IsValid(stats)) r->iterations = stats->IterationCount();
    fillResult(dt, nlp->solution(), r);
  } catch (const std::exception& e) {
    r->status = SolveStatus::NumericalError;
    r->message = std::string("IPOPT: exception: ") + e.what();
  } catch (const Cancelled&) {
    throw;
  } catch (...) {
    r->status = SolveStatus::NumericalError;
    r->message = "IPOPT: unknown exception";
  }
}

}  // namespace p1
}  // namespace tiltwing
