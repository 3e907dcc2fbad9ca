// P1-dagger with the time weight by Kelley's cutting-plane method: an independent check of IPOPT.
// The convex term w_t delta_k / sqrt(E_k) is replaced by w_t delta_k u_k with u_k above tangent cuts
// of 1/sqrt(E); each round adds the tangents at the violated E_k and re-solves with CLP's dual simplex,
// warm-started from the previous basis, until the exact gap is below ~1e-9 relative.
#include <ClpSimplex.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/cancellation.h"
#include "planner/speed_profile_internal.h"

namespace tiltwing {
namespace p1 {

namespace {

constexpr double kRelGap = 1e-9;   // stop when the true objective is within this of the LP bound
constexpr int kMaxRounds = 500;    // guard; each round adds at most N cuts

}  // namespace

void solveCuttingPlane(const Data& dt, const SpeedProfileSettings& s, SpeedProfileResult* r) {
  if (dt.time_weight <= 0) {
    solveClp(dt, s, r);  // no convex term: the LP itself, one round
    r->solver = "cutting_plane";
    r->iterations = 1;
    return;
  }
  r->solver = "cutting_plane";
  const int n = dt.n, nv0 = dt.numVars();
  auto u_index = [&](int k) { return nv0 + k; };  // u_k ~ 1/sqrt(E_k), k = 0..N-1

  // the LP of the energy term, extended by the N columns u_k
  LpMatrix lp;
  buildLpMatrix(dt, &lp);
  const int nv = nv0 + n;
  const double vbar = std::sqrt(dt.e_max);
  std::vector<double> col_lo(nv), col_hi(nv), obj(nv, 0.0);
  for (int k = 0; k < n; ++k) {
    col_lo[dt.tauIndex(k)] = dt.tau_lo[k];
    col_hi[dt.tauIndex(k)] = dt.tau_hi[k];
    obj[dt.tauIndex(k)] = dt.obj_scale * dt.delta[k] / dt.power_max;
    col_lo[u_index(k)] = 0.999 / vbar;  // 1/sqrt(E) >= 1/V_bar on E <= V_bar^2 (kept loose by 0.1%)
    col_hi[u_index(k)] = COIN_DBL_MAX;
    obj[u_index(k)] = dt.obj_scale * dt.time_weight * dt.delta[k];
  }
  for (int k = 0; k <= n; ++k) {
    col_lo[dt.energyIndex(k)] = dt.e_lo[k];
    col_hi[dt.energyIndex(k)] = dt.e_hi[k];
  }
  std::vector<int> start(lp.start);
  start.resize(nv + 1, lp.start[nv0]);  // the u columns start empty

  ClpSimplex model;  // owns its data; freed on scope exit
  model.setLogLevel(0);
  model.loadProblem(nv, dt.numRows(), start.data(), lp.row.data(), lp.value.data(), col_lo.data(), col_hi.data(),
                    obj.data(), lp.row_lo.data(), lp.row_hi.data());

  // cut buffers, sized once: at most one cut per step per round (and two in the first)
  std::vector<double> cut_lo(2 * n), cut_hi(2 * n, COIN_DBL_MAX), cut_val(4 * n);
  std::vector<int> cut_start(2 * n + 1), cut_col(4 * n);
  int ncut = 0;
  auto add_cut = [&](int k, double e_hat) {
    // tangent of 1/sqrt(E) at e_hat: u_k + E_k / (2 e_hat^{3/2}) >= 3 / (2 sqrt(e_hat))
    const double rs = 1.0 / std::sqrt(e_hat);
    const int q = 2 * ncut;
    cut_start[ncut] = q;
    cut_col[q] = dt.energyIndex(k);
    cut_val[q] = 0.5 * rs / e_hat;
    cut_col[q + 1] = u_index(k);
    cut_val[q + 1] = 1.0;
    cut_lo[ncut] = 1.5 * rs;
    ++ncut;
  };
  auto flush_cuts = [&]() {
    cut_start[ncut] = 2 * ncut;
    model.addRows(ncut, cut_lo.data(), cut_hi.data(), cut_start.data(), cut_col.data(), cut_val.data());
    ncut = 0;
  };
  // first cuts: at the constant-acceleration profile and at the lower speed bound of each step
  std::vector<double> x0;
  startingPoint(dt, &x0);
  for (int k = 0; k < n; ++k) {
    const double lo = std::max(dt.e_lo[k], 1e-12);
    add_cut(k, x0[dt.energyIndex(k)]);
    if (x0[dt.energyIndex(k)] > lo * (1 + 1e-9)) add_cut(k, lo);
  }
  flush_cuts();

  std::vector<double> x(nv0);
  int rounds = 0, simplex_iters = 0;
  double gap = 0, ub = 0;
  bool converged = false;
  model.crash(1000, 1);  // as in solveClp; later rounds warm-start from the previous basis
  while (rounds < std::min(kMaxRounds, s.max_iter)) {
    throwIfCancelled("the P1 speed profile (cutting planes)");
    model.dual();
    ++rounds;
    simplex_iters += model.numberIterations();
    if (model.status() != 0) {
      r->iterations = rounds;
      if (model.status() == 1) {
        r->status = SolveStatus::Infeasible;
        r->message = "cutting plane (CLP): primal infeasible";
      } else {
        r->status = SolveStatus::NumericalError;
        r->message = "cutting plane (CLP): LP round " + std::to_string(rounds) + " stopped with status " +
                     std::to_string(model.status());
      }
      const double* sol = model.primalColumnSolution();
      std::copy(sol, sol + nv0, x.begin());
      fillResult(dt, x, r);
      return;
    }
    const double* sol = model.primalColumnSolution();
    std::copy(sol, sol + nv0, x.begin());
    // exact gap: UB - LB = w_t sum delta_k (1/sqrt(E_k) - u_k), evaluated at the LP solution
    double energy = 0, time = 0;
    gap = 0;
    for (int k = 0; k < n; ++k) {
      energy += x[dt.tauIndex(k)] * dt.delta[k];
      const double ek = std::max(x[dt.energyIndex(k)], 1e-300);
      const double phi = 1.0 / std::sqrt(ek);
      time += dt.delta[k] * phi;
      gap += dt.time_weight * dt.delta[k] * std::max(phi - sol[u_index(k)], 0.0);
    }
    ub = energy / dt.power_max + dt.time_weight * time;
    const double target = kRelGap * std::fabs(ub);
    if (gap <= target) {
      converged = true;
      break;
    }
    // tangents where the step contributes to the gap; if all were below the threshold, gap < target
    const double thr = 1e-3 * target / n;
    for (int k = 0; k < n; ++k) {
      const double ek = x[dt.energyIndex(k)];
      if (ek > 0 && dt.time_weight * dt.delta[k] * (1.0 / std::sqrt(ek) - sol[u_index(k)]) > thr) add_cut(k, ek);
    }
    flush_cuts();
  }
  r->iterations = rounds;  // LP rounds, not simplex iterations
  fillResult(dt, x, r);
  if (converged) {
    r->status = SolveStatus::Solved;
  } else {
    r->status = SolveStatus::IterationLimit;
    char buf[200];
    std::snprintf(buf, sizeof buf, "cutting plane: %d rounds (%d simplex iterations), relative gap %.3g above %.0e",
                  rounds, simplex_iters, gap / std::max(std::fabs(ub), 1e-300), kRelGap);
    r->message = buf;
  }
}

}  // namespace p1
}  // namespace tiltwing
