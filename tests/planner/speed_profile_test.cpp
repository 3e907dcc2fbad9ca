// P1-dagger (the speed profile): every backend against an analytic optimum, against each other, against
// the numbers in docs/paper-notes.md, and the IPOPT callbacks against finite differences.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/aircraft_params.h"
#include "planner/path.h"
#include "planner/speed_profile.h"
#include "planner/speed_profile_internal.h"
#include "planner/speed_profile_nlp.h"

namespace tiltwing {
namespace {

using Solver = SpeedProfileSettings::Solver;

SpeedProfileProblem levelProblem(int n, double length, double v0, double vf) {
  SpeedProfileProblem prob;
  prob.delta.assign(n, length / n);
  prob.gamma.assign(n, 0.0);
  prob.gamma_rate.assign(n, 0.0);
  prob.e0 = v0 * v0;
  prob.ef = vf * vf;
  return prob;
}

// the backward transition's climbing path of docs/paper-notes.md: h(x) = H (1 - cos(pi x / 2X)), X = 500 m
SpeedProfileProblem climbProblem(int n, double height, double v0, double vf) {
  PathSpec spec;
  spec.type = PathSpec::Type::CosineClimb;
  spec.climb_height_m = height;
  spec.climb_length_m = 500;
  const Path path(spec);
  std::vector<double> mesh(n + 1);
  for (int k = 0; k <= n; ++k) mesh[k] = path.length() * k / n;
  const PathSamples ps = discretisePath(path, mesh);
  SpeedProfileProblem prob;
  prob.delta = ps.delta;
  prob.gamma = ps.gamma;
  prob.gamma_rate = ps.gamma_rate;
  prob.e0 = v0 * v0;
  prob.ef = vf * vf;
  return prob;
}

SpeedProfileSettings settingsFor(Solver solver, double time_weight, double v_min) {
  SpeedProfileSettings s;
  s.solver = solver;
  s.time_weight = time_weight;
  s.v_min = v_min;
  return s;
}

double relDiff(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }

// Checks the constraints of P1-dagger on a result directly, independently of any backend.
void expectFeasible(const AircraftParams& p, const SpeedProfileProblem& prob, const SpeedProfileSettings& s,
                    const SpeedProfileResult& r, double tol_force = 1e-5) {
  const size_t n = prob.delta.size();
  ASSERT_EQ(r.energy.size(), n + 1);
  ASSERT_EQ(r.tau.size(), n);
  EXPECT_NEAR(r.energy[0], prob.e0, 1e-9 * (1 + prob.e0));
  EXPECT_NEAR(r.energy[n], prob.ef, 1e-9 * (1 + prob.ef));
  const double vmin2 = s.v_min * s.v_min, vbar2 = p.speed_max * p.speed_max;
  double worst_dyn = 0;
  size_t worst_k = 0;
  for (size_t k = 0; k < n; ++k) {
    const double c = energyCoefficient(p, prob.gamma_rate[k], s.drag_device), d = gravityTerm(p, prob.gamma[k]);
    const double acc = (r.energy[k + 1] - r.energy[k]) / (2 * prob.delta[k]);
    // dynamics as a force balance [N]: m acc = tau - c E - d
    const double res = std::fabs(p.mass * acc - (r.tau[k] - c * r.energy[k] - d));
    if (res > worst_dyn) worst_k = k;
    worst_dyn = std::max(worst_dyn, res);
    EXPECT_GE(r.tau[k], -1e-6) << "k = " << k;
    EXPECT_LE(r.tau[k], p.thrust_max + 1e-6) << "k = " << k;
    EXPECT_GE(acc, p.accel_min - 1e-7) << "k = " << k;
    EXPECT_LE(acc, p.accel_max + 1e-7) << "k = " << k;
    if (k >= 1) {
      EXPECT_GE(r.energy[k], vmin2 - 1e-7 * (1 + vmin2)) << "k = " << k;
      EXPECT_LE(r.energy[k], vbar2 + 1e-7 * vbar2) << "k = " << k;
    }
  }
  EXPECT_LT(worst_dyn, tol_force) << r.solver << " at k = " << worst_k << " E " << r.energy[worst_k] << " " << r.energy[worst_k+1] << " tau " << r.tau[worst_k];
  // the reported terms follow from the profile
  double energy = 0, time = 0;
  for (size_t k = 0; k < n; ++k) {
    energy += r.tau[k] * prob.delta[k];
    time += prob.delta[k] / std::sqrt(r.energy[k]);
  }
  EXPECT_NEAR(r.energy_term, energy / p.power_max(), 1e-12 * (1 + r.energy_term));
  EXPECT_NEAR(r.time, time, 1e-12 * time);
  EXPECT_NEAR(r.objective, r.energy_term + s.time_weight * r.time, 1e-12 * (1 + r.objective));
}

// ---- 1. analytic LP optimum ----

TEST(SpeedProfile, CoefficientsMatchEquation17) {
  const AircraftParams p;
  const double lam = 0.004 / 0.11;
  EXPECT_NEAR(energyCoefficient(p, 0, 0), 0.5 * 1.225 * 8.93 * (0.02 - lam * 0.43), 1e-14);
  EXPECT_NEAR(energyCoefficient(p, 0.01, 5), lam * 752.2 * 0.01 + 0.5 * 1.225 * 8.93 * (0.02 - lam * 0.43) + 5, 1e-12);
  EXPECT_NEAR(gravityTerm(p, 0), 752.2 * 9.81 * lam, 1e-10);
  EXPECT_NEAR(gravityTerm(p, 0.3), 752.2 * 9.81 * (std::sin(0.3) + lam * std::cos(0.3)), 1e-10);
}

TEST(SpeedProfile, LevelLpMatchesAnalyticOptimum) {
  // level, w_t = 0, E_0 = V_min^2: since c_k > 0 the optimum is the pointwise smallest E that can still
  // reach E_N at a_hi: E_k = max(V_min^2, E_N - 2 a_hi (s_N - s_k))
  const AircraftParams p;
  const int n = 1000;
  const double vmin = 0.5;
  const SpeedProfileProblem prob = levelProblem(n, 500, vmin, 40);
  std::vector<double> e_ref(n + 1), s(n + 1, 0.0);
  for (int k = 1; k <= n; ++k) s[k] = s[k - 1] + prob.delta[k - 1];
  for (int k = 0; k <= n; ++k) e_ref[k] = std::max(vmin * vmin, prob.ef - 2 * p.accel_max * (s[n] - s[k]));
  double sum = 0.5 * p.mass * (prob.ef - prob.e0);
  for (int k = 0; k < n; ++k) {
    const double c = energyCoefficient(p, 0, 0), d = gravityTerm(p, 0);
    sum += (c * e_ref[k] + d) * prob.delta[k];
    // the case is valid only if no thrust bound is active
    const double tau = p.mass * (e_ref[k + 1] - e_ref[k]) / (2 * prob.delta[k]) + c * e_ref[k] + d;
    ASSERT_GT(tau, 1.0);
    ASSERT_LT(tau, p.thrust_max - 1.0);
  }
  const double cost_ref = sum / p.power_max();
  std::printf("analytic LP cost %.10f (creep at V_min for %.1f m)\n", cost_ref,
              s[n] - (prob.ef - vmin * vmin) / (2 * p.accel_max));

  struct Case { Solver solver; double cost_tol, e_tol; };
  for (const Case& c : {Case{Solver::Clp, 1e-10, 1e-7}, Case{Solver::Glpk, 1e-10, 1e-7},
                        Case{Solver::Ipopt, 1e-7, 1e-3}, Case{Solver::CuttingPlane, 1e-10, 1e-7}}) {
    const SpeedProfileSettings st = settingsFor(c.solver, 0, vmin);
    const SpeedProfileResult r = solveSpeedProfile(p, prob, st);
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.solver << ": " << r.message;
    std::printf("  %-13s cost %.10f  rel err %.2e  iterations %d\n", r.solver.c_str(), r.objective,
                relDiff(r.objective, cost_ref), r.iterations);
    EXPECT_LT(relDiff(r.objective, cost_ref), c.cost_tol) << r.solver;
    double worst = 0;
    for (int k = 0; k <= n; ++k) worst = std::max(worst, std::fabs(r.energy[k] - e_ref[k]));
    EXPECT_LT(worst, c.e_tol) << r.solver;
    expectFeasible(p, prob, st, r);
  }
}

// ---- 2. CLP against GLPK on a climbing path ----

TEST(SpeedProfile, ClpAndGlpkCostsAgreeOnClimbingPaths) {
  const AircraftParams p;
  struct Case { double height, v0, vf, vmin, drag; };
  for (const Case& c : {Case{200, 40, 0.1, 0.1, 0}, Case{100, 0.5, 40, 0.5, 0}, Case{200, 40, 0.1, 0.1, 5}}) {
    const SpeedProfileProblem prob = climbProblem(1000, c.height, c.v0, c.vf);
    SpeedProfileSettings s = settingsFor(Solver::Clp, 0, c.vmin);
    s.drag_device = c.drag;
    const SpeedProfileResult clp = solveSpeedProfile(p, prob, s);
    s.solver = Solver::Glpk;
    const SpeedProfileResult glpk = solveSpeedProfile(p, prob, s);
    ASSERT_EQ(clp.status, SolveStatus::Solved) << clp.message;
    ASSERT_EQ(glpk.status, SolveStatus::Solved) << glpk.message;
    std::printf("climb H = %g m, V %g -> %g, d = %g: CLP %.10f (%d it), GLPK %.10f (%d it), rel diff %.2e\n", c.height,
                c.v0, c.vf, c.drag, clp.objective, clp.iterations, glpk.objective, glpk.iterations,
                relDiff(glpk.objective, clp.objective));
    // docs/paper-notes.md: profiles may differ at equal cost, so compare costs
    EXPECT_LT(relDiff(glpk.objective, clp.objective), 1e-7);
    expectFeasible(p, prob, s, clp);
    s.solver = Solver::Glpk;
    expectFeasible(p, prob, s, glpk);
  }
}

// ---- 3. the paper's forward case with the time weight ----

TEST(SpeedProfile, ForwardCaseIpoptMatchesCuttingPlaneAndNotes) {
  const AircraftParams p;
  const SpeedProfileProblem prob = levelProblem(1000, 500, 0.5, 40);
  const SpeedProfileSettings si = settingsFor(Solver::Ipopt, 0.05, 0.5);
  const SpeedProfileSettings sc = settingsFor(Solver::CuttingPlane, 0.05, 0.5);
  const SpeedProfileResult ri = solveSpeedProfile(p, prob, si);
  const SpeedProfileResult rc = solveSpeedProfile(p, prob, sc);
  ASSERT_EQ(ri.status, SolveStatus::Solved) << ri.message;
  ASSERT_EQ(rc.status, SolveStatus::Solved) << rc.message;
  std::printf("forward w_t = 0.05: IPOPT %.9f = %.9f + 0.05 x %.6f s (%d it)\n", ri.objective, ri.energy_term, ri.time,
              ri.iterations);
  std::printf("                    cuts  %.9f = %.9f + 0.05 x %.6f s (%d rounds), rel diff %.2e\n", rc.objective,
              rc.energy_term, rc.time, rc.iterations, relDiff(ri.objective, rc.objective));
  EXPECT_LT(relDiff(ri.objective, rc.objective), 1e-6);
  // docs/paper-notes.md: 3.108358 = 2.116676 + 0.05 x 19.83 s (their mesh and trim may differ slightly)
  EXPECT_LT(relDiff(ri.objective, 3.108358), 5e-3);
  EXPECT_LT(relDiff(ri.energy_term, 2.116676), 5e-3);
  EXPECT_LT(relDiff(ri.time, 19.83), 5e-3);
  expectFeasible(p, prob, si, ri);
  expectFeasible(p, prob, sc, rc);
  // docs/paper-notes.md: with the time weight the optimum accelerates at the limit from the start (no creep)
  EXPECT_NEAR((ri.energy[1] - ri.energy[0]) / (2 * prob.delta[0]), p.accel_max, 1e-4);
  // Auto picks IPOPT when w_t > 0
  EXPECT_EQ(solveSpeedProfile(p, prob, settingsFor(Solver::Auto, 0.05, 0.5)).solver, "ipopt");
}

// ---- 4. the backward level case and the drag device ----

TEST(SpeedProfile, BackwardLevelNeedsTheRightDragDevice) {
  const AircraftParams p;
  const SpeedProfileProblem prob = levelProblem(1000, 500, 40, 0.1);
  struct Case { double drag; bool feasible; };
  for (const Case& c : {Case{0, false}, Case{5, true}, Case{20, false}}) {
    for (Solver solver : {Solver::Clp, Solver::Glpk, Solver::Ipopt}) {
      SpeedProfileSettings s = settingsFor(solver, 0, 0.1);
      s.drag_device = c.drag;
      const SpeedProfileResult r = solveSpeedProfile(p, prob, s);
      if (c.feasible) {
        ASSERT_TRUE(usable(r.status)) << r.solver << " d = " << c.drag << ": " << r.message;
        expectFeasible(p, prob, s, r);
        EXPECT_TRUE(speedProfilePrecheck(p, prob, s).empty());
        std::printf("backward level d = %g: %s cost %.9f\n", c.drag, r.solver.c_str(), r.objective);
      } else {
        EXPECT_EQ(r.status, SolveStatus::Infeasible) << r.solver << " d = " << c.drag << ": " << r.message;
        EXPECT_FALSE(r.message.empty());
        if (solver == Solver::Clp) std::printf("backward level d = %g: %s\n", c.drag, r.message.c_str());
        // the precheck names the same problem before any solver runs
        EXPECT_FALSE(speedProfilePrecheck(p, prob, s).empty());
      }
    }
  }
  // d = 0: drag alone cannot brake; d = 20: drag exceeds what full thrust can hold at 40 m/s
  SpeedProfileSettings s = settingsFor(Solver::Clp, 0, 0.1);
  EXPECT_NE(solveSpeedProfile(p, prob, s).message.find("tau >= 0"), std::string::npos);
  s.drag_device = 20;
  const std::string m20 = solveSpeedProfile(p, prob, s).message;
  EXPECT_NE(m20.find("step k = 0"), std::string::npos) << m20;
  EXPECT_NE(m20.find("a_lo"), std::string::npos) << m20;
}

// ---- 5. IPOPT callbacks against finite differences ----

TEST(SpeedProfile, IpoptDerivativesMatchFiniteDifferences) {
  const AircraftParams p;
  const int n = 12;
  SpeedProfileProblem prob = climbProblem(n, 150, 3, 30);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0, 1);
  for (double& d : prob.delta) d *= 0.5 + u01(rng);  // non-uniform steps
  SpeedProfileSettings s = settingsFor(Solver::Ipopt, 0.05, 0.5);
  s.drag_device = 1.5;
  const p1::Data dt = p1::buildData(p, prob, s);
  const int nv = dt.numVars(), m = dt.numRows();
  std::vector<double> x(nv);
  for (int k = 0; k < n; ++k) x[dt.tauIndex(k)] = 200 + 5000 * u01(rng);
  for (int k = 0; k <= n; ++k) x[dt.energyIndex(k)] = 2 + 900 * u01(rng);

  p1::SpeedProfileNlp nlp(dt, x);
  Ipopt::Index nn, mm, nnz_j, nnz_h;
  Ipopt::TNLP::IndexStyleEnum style;
  ASSERT_TRUE(nlp.get_nlp_info(nn, mm, nnz_j, nnz_h, style));
  ASSERT_EQ(nn, nv);
  ASSERT_EQ(mm, m);
  EXPECT_EQ(nnz_j, 5 * n);

  // gradient
  std::vector<double> grad(nv), xp(x), gp(m), gm(m), g0(m);
  ASSERT_TRUE(nlp.eval_grad_f(nv, x.data(), true, grad.data()));
  for (int i = 0; i < nv; ++i) {
    const double h = 1e-6 * std::max(1.0, std::fabs(x[i]));
    double fp, fm;
    xp = x;
    xp[i] = x[i] + h;
    ASSERT_TRUE(nlp.eval_f(nv, xp.data(), true, fp));
    xp[i] = x[i] - h;
    ASSERT_TRUE(nlp.eval_f(nv, xp.data(), true, fm));
    EXPECT_NEAR(grad[i], (fp - fm) / (2 * h), 1e-7 * std::max(1e-3, std::fabs(grad[i]))) << "x_" << i;
  }

  // Jacobian, dense from the sparse triplets; the constraints are linear, so FD is exact up to rounding
  std::vector<Ipopt::Index> ir(nnz_j), jc(nnz_j);
  std::vector<double> jv(nnz_j), jac(static_cast<size_t>(m) * nv, 0.0);
  ASSERT_TRUE(nlp.eval_jac_g(nv, nullptr, true, m, nnz_j, ir.data(), jc.data(), nullptr));
  ASSERT_TRUE(nlp.eval_jac_g(nv, x.data(), true, m, nnz_j, nullptr, nullptr, jv.data()));
  for (int q = 0; q < nnz_j; ++q) jac[static_cast<size_t>(ir[q]) * nv + jc[q]] += jv[q];
  ASSERT_TRUE(nlp.eval_g(nv, x.data(), true, m, g0.data()));
  for (int i = 0; i < nv; ++i) {
    const double h = 1e-3 * std::max(1.0, std::fabs(x[i]));
    xp = x;
    xp[i] = x[i] + h;
    ASSERT_TRUE(nlp.eval_g(nv, xp.data(), true, m, gp.data()));
    xp[i] = x[i] - h;
    ASSERT_TRUE(nlp.eval_g(nv, xp.data(), true, m, gm.data()));
    for (int row = 0; row < m; ++row) {
      const double fd = (gp[row] - gm[row]) / (2 * h);
      EXPECT_NEAR(jac[static_cast<size_t>(row) * nv + i], fd, 1e-7 * std::max(1.0, std::fabs(fd)))
          << "row " << row << " col " << i;
    }
  }
  // and g reproduces the paper's dynamics and acceleration rows, with the bounds of P1-dagger
  std::vector<double> xl(nv), xu(nv), gl(m), gu(m);
  ASSERT_TRUE(nlp.get_bounds_info(nv, xl.data(), xu.data(), m, gl.data(), gu.data()));
  for (int k = 0; k < n; ++k) {
    const double ek = x[dt.energyIndex(k)], ek1 = x[dt.energyIndex(k + 1)], h = 2 * prob.delta[k] / p.mass;
    const double c = energyCoefficient(p, prob.gamma_rate[k], s.drag_device), d = gravityTerm(p, prob.gamma[k]);
    // E_{k+1} = E_k + h (tau_k - c E_k - d) <=> g_k = -h d
    EXPECT_NEAR(g0[k] + h * d, ek1 - (ek + h * (x[k] - c * ek - d)), 1e-9 * (1 + std::fabs(ek1)));
    EXPECT_NEAR(gl[k], -h * d, 1e-15);
    EXPECT_EQ(gl[k], gu[k]);
    EXPECT_NEAR(g0[n + k], ek1 - ek, 1e-12 * (1 + std::fabs(ek1)));
    EXPECT_NEAR(gl[n + k], 2 * prob.delta[k] * p.accel_min, 1e-12);
    EXPECT_NEAR(gu[n + k], 2 * prob.delta[k] * p.accel_max, 1e-12);
  }

  // Hessian of the Lagrangian (objective only: linear constraints), lower triangle
  std::vector<Ipopt::Index> hr(nnz_h), hc(nnz_h);
  std::vector<double> hv(nnz_h), hess(static_cast<size_t>(nv) * nv, 0.0), lambda(m, 0.3);
  const double sigma = 1.7;
  ASSERT_TRUE(nlp.eval_h(nv, nullptr, true, sigma, m, nullptr, true, nnz_h, hr.data(), hc.data(), nullptr));
  ASSERT_TRUE(nlp.eval_h(nv, x.data(), true, sigma, m, lambda.data(), true, nnz_h, nullptr, nullptr, hv.data()));
  for (int q = 0; q < nnz_h; ++q) {
    ASSERT_GE(hr[q], hc[q]) << "IPOPT wants the lower triangle";
    hess[static_cast<size_t>(hr[q]) * nv + hc[q]] += hv[q];
    if (hr[q] != hc[q]) hess[static_cast<size_t>(hc[q]) * nv + hr[q]] += hv[q];
  }
  std::vector<double> gradp(nv), gradm(nv);
  for (int i = 0; i < nv; ++i) {
    const double h = 1e-5 * std::max(1.0, std::fabs(x[i]));
    xp = x;
    xp[i] = x[i] + h;
    ASSERT_TRUE(nlp.eval_grad_f(nv, xp.data(), true, gradp.data()));
    xp[i] = x[i] - h;
    ASSERT_TRUE(nlp.eval_grad_f(nv, xp.data(), true, gradm.data()));
    for (int j = 0; j < nv; ++j) {
      const double fd = sigma * (gradp[j] - gradm[j]) / (2 * h);
      EXPECT_NEAR(hess[static_cast<size_t>(j) * nv + i], fd, 1e-6 * std::max(1e-9, std::fabs(fd)))
          << "H(" << j << "," << i << ")";
    }
  }
}

// ---- 6. fixed tau ----

TEST(SpeedProfile, FixedTauIsHonouredByEveryBackend) {
  const AircraftParams p;
  SpeedProfileProblem prob = levelProblem(1000, 500, 0.5, 40);
  // docs/paper-notes.md "Initial trim": the reference fixed tau_0, tau_1 to 1539.6 N and 1370.3 N
  prob.fixed_tau_index = {0, 1};
  prob.fixed_tau_value = {1539.6, 1370.3};
  const SpeedProfileProblem free_prob = levelProblem(1000, 500, 0.5, 40);
  struct Case { Solver solver; double wt; };
  for (const Case& c : {Case{Solver::Clp, 0}, Case{Solver::Glpk, 0}, Case{Solver::Ipopt, 0}, Case{Solver::Ipopt, 0.05},
                        Case{Solver::CuttingPlane, 0.05}}) {
    const SpeedProfileSettings s = settingsFor(c.solver, c.wt, 0.5);
    const SpeedProfileResult r = solveSpeedProfile(p, prob, s);
    const SpeedProfileResult r_free = solveSpeedProfile(p, free_prob, s);
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.solver << ": " << r.message;
    ASSERT_EQ(r_free.status, SolveStatus::Solved) << r_free.message;
    EXPECT_NEAR(r.tau[0], 1539.6, 1e-6);
    EXPECT_NEAR(r.tau[1], 1370.3, 1e-6);
    EXPECT_GT(r.objective, r_free.objective);  // the free optimum does not use these values
    expectFeasible(p, prob, s, r);
    std::printf("fixed tau_0,1, w_t = %g: %-13s cost %.9f (free %.9f, +%.3f%%)\n", c.wt, r.solver.c_str(), r.objective,
                r_free.objective, 100 * (r.objective / r_free.objective - 1));
  }
  // a fixed tau that accelerates beyond a_hi is infeasible, and the message names the step
  prob.fixed_tau_value = {p.thrust_max, 1370.3};
  const SpeedProfileResult bad = solveSpeedProfile(p, prob, settingsFor(Solver::Clp, 0, 0.5));
  EXPECT_EQ(bad.status, SolveStatus::Infeasible);
  EXPECT_NE(bad.message.find("fixed tau_0"), std::string::npos) << bad.message;
}

// ---- graded meshes (the planner's default, docs/paper-notes.md: steps down to ~2 mm) ----

TEST(SpeedProfile, GradedMeshBackendsAgree) {
  const AircraftParams p;
  SpeedProfileProblem prob;
  double s = 0;
  for (double d = 0.002; s < 500; d = std::min(0.5, 1.3 * d)) {
    const double step = std::min(d, 500 - s);
    if (step < 1e-9) break;
    prob.delta.push_back(step);
    s += step;
  }
  const size_t n = prob.delta.size();
  prob.gamma.assign(n, 0.0);
  prob.gamma_rate.assign(n, 0.0);
  prob.e0 = 0.25;
  prob.ef = 1600;
  SpeedProfileResult r[4];
  const Solver solvers[4] = {Solver::Clp, Solver::Glpk, Solver::Ipopt, Solver::CuttingPlane};
  const double wts[4] = {0, 0, 0.05, 0.05};
  for (int i = 0; i < 4; ++i) {
    const SpeedProfileSettings st = settingsFor(solvers[i], wts[i], 0.5);
    r[i] = solveSpeedProfile(p, prob, st);
    ASSERT_EQ(r[i].status, SolveStatus::Solved) << r[i].solver << ": " << r[i].message;
    expectFeasible(p, prob, st, r[i]);
  }
  std::printf("graded mesh (N = %zu, smallest step 2 mm): CLP %.10f GLPK %.10f | IPOPT %.10f cuts %.10f\n", n,
              r[0].objective, r[1].objective, r[2].objective, r[3].objective);
  EXPECT_LT(relDiff(r[1].objective, r[0].objective), 1e-7);
  EXPECT_LT(relDiff(r[3].objective, r[2].objective), 1e-6);
}

// ---- the exact reachability test against the LP solvers' own verdicts ----

TEST(SpeedProfile, ReachabilityAgreesWithLpSolversOnRandomInstances) {
  const AircraftParams p;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u01(0, 1);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 5 + static_cast<int>(40 * u01(rng));
    SpeedProfileProblem prob;
    for (int k = 0; k < n; ++k) {
      prob.delta.push_back(0.5 + 25 * u01(rng));
      prob.gamma.push_back(-0.4 + 0.9 * u01(rng));
      prob.gamma_rate.push_back(-0.004 + 0.008 * u01(rng));  // c_k < 0 occurs below -8.7e-4 rad/m
    }
    prob.e0 = 1600 * u01(rng);
    prob.ef = 1600 * u01(rng);
    if (u01(rng) < 0.3) {
      prob.fixed_tau_index = {static_cast<int>(n * u01(rng))};
      prob.fixed_tau_value = {p.thrust_max * u01(rng)};
    }
    SpeedProfileSettings s = settingsFor(Solver::Clp, 0, 5 * u01(rng));
    s.drag_device = u01(rng) < 0.5 ? 0.0 : 3 * u01(rng);
    const p1::Data dt = p1::buildData(p, prob, s);
    const std::string why = p1::reachabilityDiagnosis(dt);
    SpeedProfileResult clp, glpk;
    p1::solveClp(dt, s, &clp);
    p1::solveGlpk(dt, s, &glpk);
    ASSERT_TRUE(clp.status == SolveStatus::Solved || clp.status == SolveStatus::Infeasible) << clp.message;
    EXPECT_EQ(clp.status == SolveStatus::Solved, why.empty()) << "trial " << trial << ": " << why;
    EXPECT_EQ(glpk.status == SolveStatus::Solved, why.empty()) << "trial " << trial << ": " << why;
    if (why.empty()) {
      ++feasible;
      expectFeasible(p, prob, s, clp);
      EXPECT_LT(relDiff(glpk.objective, clp.objective), 1e-7) << "trial " << trial;
    } else {
      ++infeasible;
    }
  }
  std::printf("random instances: %d feasible, %d infeasible\n", feasible, infeasible);
  EXPECT_GT(feasible, 30);
  EXPECT_GT(infeasible, 30);
}

// ---- limits are statuses, with a diagnosis ----

TEST(SpeedProfile, IterationLimitIsAStatusWithADiagnosis) {
  const AircraftParams p;
  const SpeedProfileProblem prob = levelProblem(1000, 500, 0.5, 40);
  SpeedProfileSettings s = settingsFor(Solver::Ipopt, 0.05, 0.5);
  s.max_iter = 3;
  const SpeedProfileResult r = solveSpeedProfile(p, prob, s);
  EXPECT_EQ(r.status, SolveStatus::IterationLimit);
  EXPECT_NE(r.message.find("iteration limit"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("step k = "), std::string::npos) << r.message;
  std::printf("IPOPT, max_iter 3: %s\n", r.message.c_str());
  s.solver = Solver::CuttingPlane;
  s.max_iter = 2;  // LP rounds
  const SpeedProfileResult c = solveSpeedProfile(p, prob, s);
  EXPECT_EQ(c.status, SolveStatus::IterationLimit);
  EXPECT_NE(c.message.find("relative gap"), std::string::npos) << c.message;
}

// ---- input checks and the precheck ----

TEST(SpeedProfile, PrecheckNamesTheBindingLimit) {
  const AircraftParams p;
  const SpeedProfileSettings s = settingsFor(Solver::Clp, 0, 0.5);
  EXPECT_EQ(speedProfilePrecheck(p, levelProblem(1000, 500, 0.5, 40), s), "");
  auto has = [&](const SpeedProfileProblem& prob, const SpeedProfileSettings& st, const char* what) {
    const std::string msg = speedProfilePrecheck(p, prob, st);
    EXPECT_NE(msg.find(what), std::string::npos) << "expected '" << what << "' in: " << msg;
  };
  has(levelProblem(100, 500, 0.5, 41), s, "Vf = 41");                  // above V_bar
  has(levelProblem(100, 500, 45, 30), s, "V0 = 45");
  has(levelProblem(100, 200, 0.5, 40), s, "too short to accelerate");  // needs 271.8 m at 0.3 g
  has(levelProblem(100, 200, 40, 0.5), s, "too short to brake");
  has(levelProblem(100, 500, 0.0, 40), settingsFor(Solver::Ipopt, 0.05, 0.5), "V0 > 0");
  SpeedProfileProblem nan = levelProblem(10, 50, 0.5, 10);
  nan.gamma[3] = std::numeric_limits<double>::quiet_NaN();
  has(nan, s, "gamma[3]");
  SpeedProfileProblem sizes = levelProblem(10, 50, 0.5, 10);
  sizes.gamma_rate.pop_back();
  has(sizes, s, "sizes differ");
  // V0 below v_min is allowed if the first step can reach V_min
  SpeedProfileProblem slow = levelProblem(1000, 500, 0.1, 40);
  EXPECT_EQ(speedProfilePrecheck(p, slow, s), "");
  slow.delta[0] = 1e-3;
  has(slow, s, "below v_min");
  // malformed input throws from the solve; infeasible data is a status
  EXPECT_THROW(solveSpeedProfile(p, sizes, s), std::invalid_argument);
  const SpeedProfileResult r = solveSpeedProfile(p, levelProblem(100, 200, 0.5, 40), s);
  EXPECT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_NE(r.message.find("too short"), std::string::npos);
  // the LP backends refuse the time term with an error status
  const SpeedProfileResult g = solveSpeedProfile(p, levelProblem(100, 500, 0.5, 40), settingsFor(Solver::Glpk, 0.05, 0.5));
  EXPECT_EQ(g.status, SolveStatus::NumericalError);
  EXPECT_NE(g.message.find("time_weight"), std::string::npos);
}

// ---- speed ----

// wall and CPU seconds of one solve (the CPU time shows the cost when the machine is shared)
// the backends agree at the paper's N (their timing is bench/speed_profile_bench)
TEST(SpeedProfile, BackendsAgreeAtN1000) {
  const AircraftParams p;
  const SpeedProfileProblem prob = levelProblem(1000, 500, 0.5, 40);
  const SpeedProfileResult clp = solveSpeedProfile(p, prob, settingsFor(Solver::Clp, 0, 0.5));
  ASSERT_EQ(clp.status, SolveStatus::Solved) << clp.message;
  const SpeedProfileResult ip0 = solveSpeedProfile(p, prob, settingsFor(Solver::Ipopt, 0, 0.5));
  ASSERT_EQ(ip0.status, SolveStatus::Solved) << ip0.message;
  EXPECT_LT(relDiff(ip0.objective, clp.objective), 1e-6);
  const SpeedProfileResult ip = solveSpeedProfile(p, prob, settingsFor(Solver::Ipopt, 0.05, 0.5));
  ASSERT_EQ(ip.status, SolveStatus::Solved) << ip.message;
  const SpeedProfileResult cp = solveSpeedProfile(p, prob, settingsFor(Solver::CuttingPlane, 0.05, 0.5));
  ASSERT_EQ(cp.status, SolveStatus::Solved) << cp.message;
  EXPECT_LT(relDiff(cp.objective, ip.objective), 1e-6);
}

// The same program solved twice gives the same digits. On large meshes MUMPS's automatic ordering is
// SCOTCH, whose random numbers differ from one solve and one run to the next: with it, the two solves below
// differed in the last digits of tau_k at 59-188 of the 8000 steps (and a plan, through P2, in its torque
// switching points), though E_k and the objective agreed.
TEST(SpeedProfile, IpoptIsReproducibleOnLargeMeshes) {
  const AircraftParams p;
  const SpeedProfileProblem prob = levelProblem(8000, 500, 0.5, 40);
  const SpeedProfileSettings s = settingsFor(Solver::Ipopt, 0.05, 0.5);
  const SpeedProfileResult a = solveSpeedProfile(p, prob, s);
  const SpeedProfileResult b = solveSpeedProfile(p, prob, s);
  ASSERT_EQ(a.status, SolveStatus::Solved) << a.message;
  ASSERT_EQ(b.status, SolveStatus::Solved) << b.message;
  ASSERT_EQ(a.energy.size(), b.energy.size());
  size_t differ = 0;
  double worst = 0;
  for (size_t k = 0; k < a.energy.size(); ++k) {
    differ += a.energy[k] != b.energy[k];
    worst = std::max(worst, relDiff(b.energy[k], a.energy[k]));
  }
  EXPECT_EQ(differ, 0u) << "E_k differs at " << differ << " points, by up to " << worst << " (relative)";
  ASSERT_EQ(a.tau.size(), b.tau.size());
  size_t tdiffer = 0;
  for (size_t k = 0; k < a.tau.size(); ++k) tdiffer += a.tau[k] != b.tau[k];
  EXPECT_EQ(tdiffer, 0u) << "tau_k differs at " << tdiffer << " steps";
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.iterations, b.iterations);
}

}  // namespace
}  // namespace tiltwing
