// P2-double-dagger: finite-difference checks of every derivative handed to IPOPT, and the tube property
// (the tube contains the trajectories of the model it was built from).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "planner/aerodynamics.h"
#include "planner/dc_decomposition.h"
#include "planner/transition_dynamics.h"
#include "planner/tube_nlp.h"
#include "planner/tube_program.h"

namespace tiltwing {
namespace {

constexpr double kDeg = M_PI / 180;

// a small accelerating level segment with a consistent guess, refits from the real DC table
TubeProblem smallProblem(const AircraftParams& p, int n, std::vector<double>* alpha0) {
  TubeProblem tp;
  DcSettings ds;
  DcDecomposition dc(p, ds);
  tp.delta.assign(n, 0.5);
  tp.energy.resize(n + 1);
  for (int k = 0; k <= n; ++k) tp.energy[k] = 100 + 2 * 2.0 * 0.5 * k;  // 10 m/s, accelerating at 2 m/s^2
  tp.tau.assign(n, 2200);
  tp.gamma_ref.assign(n, 0.0);
  tp.alpha_lo.assign(n, -20 * kDeg);
  tp.alpha_hi.assign(n, 70 * kDeg);
  tp.g.resize(n);
  tp.h.resize(n);
  alpha0->assign(n, 0);
  for (int k = 0; k < n; ++k) {
    // guess alpha: the trim of each step, by bisection
    double lo = -20 * kDeg, hi = 70 * kDeg;
    for (int it = 0; it < 80; ++it) {
      const double m = 0.5 * (lo + hi);
      (normalForce(p, m, tp.energy[k], tp.tau[k]) < p.mass * p.gravity ? lo : hi) = m;
    }
    (*alpha0)[k] = 0.5 * (lo + hi);
    quadraticRefit(dc, dc.split(tp.energy[k], tp.tau[k]).pair, (*alpha0)[k], 5 * kDeg, &tp.g[k], &tp.h[k]);
  }
  tp.iw0 = (*alpha0)[0];
  tp.zeta0 = 0;
  tp.gamma0 = 0;
  tp.gamma_guess.assign(n + 1, 0.0);
  tp.iw_guess.assign(n + 1, tp.iw0);
  tp.zeta_guess.assign(n + 1, 0.0);
  tp.torque_guess.assign(n, 0.0);
  return tp;
}

TEST(TubeProgram, JacobianAndHessianMatchFiniteDifferences) {
  const AircraftParams p;
  std::vector<double> a0;
  const int n = 12;
  const TubeProblem tp = smallProblem(p, n, &a0);
  TubeSettings ts;
  TubeNlp nlp(p, tp, ts, nullptr);
  const int nv = nlp.numVars(), nr = nlp.numRows();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1, 1);
  std::vector<double> x(nv);
  for (int k = 0; k <= n; ++k) {
    x[nlp.iw(k)] = 0.6 + 0.2 * d(rng);
    x[nlp.aLo(k)] = x[nlp.iw(k)] - 0.05 - 0.05 * d(rng);
    x[nlp.aHi(k)] = x[nlp.iw(k)] + 0.05 - 0.05 * d(rng);
    x[nlp.zeta(k)] = 0.01 * d(rng);
    if (k < n) {
      x[nlp.u(k)] = d(rng);
      x[nlp.theta(k)] = 0.1 + 0.05 * d(rng);
    }
  }
  // Jacobian
  Ipopt::Index nn, mm, nj, nh;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp.get_nlp_info(nn, mm, nj, nh, style);
  std::vector<Ipopt::Index> ir(nj), jc(nj);
  std::vector<double> jv(nj);
  nlp.eval_jac_g(nv, x.data(), true, nr, nj, ir.data(), jc.data(), nullptr);
  nlp.eval_jac_g(nv, x.data(), true, nr, nj, nullptr, nullptr, jv.data());
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(nr, nv);
  for (int e = 0; e < nj; ++e) jac(ir[e], jc[e]) += jv[e];
  const double h = 1e-6;
  std::vector<double> gp(nr), gm(nr);
  for (int j = 0; j < nv; ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    nlp.eval_g(nv, xp.data(), true, nr, gp.data());
    nlp.eval_g(nv, xm.data(), true, nr, gm.data());
    for (int r = 0; r < nr; ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * h);
      ASSERT_NEAR(jac(r, j), fd, 1e-6 * (1 + std::fabs(fd))) << "row " << r << " col " << j;
    }
  }
  // gradient of the objective
  std::vector<double> grad(nv);
  nlp.eval_grad_f(nv, x.data(), true, grad.data());
  for (int j = 0; j < nv; ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    double fp = 0, fm = 0;
    nlp.eval_f(nv, xp.data(), true, fp);
    nlp.eval_f(nv, xm.data(), true, fm);
    ASSERT_NEAR(grad[j], (fp - fm) / (2 * h), 1e-6 * (1 + std::fabs(grad[j])));
  }
  // Hessian of the Lagrangian against central differences of its gradient sigma grad f + J' lambda,
  // built from the callbacks already checked above
  std::vector<double> lam(nr);
  for (double& l : lam) l = d(rng);
  const double sigma = 0.7;
  auto lagrGrad = [&](const std::vector<double>& xx) {
    std::vector<double> gf(nv), jval(nj);
    nlp.eval_grad_f(nv, xx.data(), true, gf.data());
    nlp.eval_jac_g(nv, xx.data(), true, nr, nj, nullptr, nullptr, jval.data());
    Eigen::VectorXd out = sigma * Eigen::Map<Eigen::VectorXd>(gf.data(), nv);
    for (int e = 0; e < nj; ++e) out[jc[e]] += lam[ir[e]] * jval[e];
    return out;
  };
  std::vector<Ipopt::Index> hr(nh), hc(nh);
  std::vector<double> hv(nh);
  nlp.eval_h(nv, x.data(), true, sigma, nr, lam.data(), true, nh, hr.data(), hc.data(), nullptr);
  nlp.eval_h(nv, x.data(), true, sigma, nr, lam.data(), true, nh, nullptr, nullptr, hv.data());
  Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(nv, nv);
  for (int e = 0; e < nh; ++e) {
    ASSERT_GE(hr[e], hc[e]) << "IPOPT wants the lower triangle";
    hess(hr[e], hc[e]) += hv[e];
    if (hr[e] != hc[e]) hess(hc[e], hr[e]) += hv[e];
  }
  for (int j = 0; j < nv; ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const Eigen::VectorXd col = (lagrGrad(xp) - lagrGrad(xm)) / (2 * h);
    for (int i = 0; i < nv; ++i) {
      ASSERT_NEAR(hess(i, j), col[i], 1e-5 * (1 + std::fabs(col[i]))) << "entry " << i << "," << j;
    }
  }
}

TEST(TubeProgram, TubeContainsTheModelTrajectoryAndCloses) {
  const AircraftParams p;
  std::vector<double> a0;
  const int n = 60;
  TubeProblem tp = smallProblem(p, n, &a0);
  for (int k = 0; k <= n; ++k) tp.iw_guess[k] = a0[std::min(k, n - 1)];
  TubeSettings ts;
  const TubeSolution sol = solveTubeProgram(p, tp, ts);
  ASSERT_TRUE(usable(sol.status)) << sol.message;
  std::vector<double> lo, hi;
  tightTube(p, tp, sol.iw, &lo, &hi);
  // the tight tube lies inside the solver's (outer) bounds
  for (int k = 0; k <= n; ++k) {
    EXPECT_LE(hi[k], sol.gamma_hi[k] + 1e-7);
    EXPECT_GE(lo[k], sol.gamma_lo[k] - 1e-7);
  }
  // the model's trajectory gamma_{k+1} = gamma_k + c (G - H - m g cos gamma) stays inside the tube
  double gam = tp.gamma0;
  for (int k = 0; k < n; ++k) {
    const double a = sol.iw[k] - gam;
    const double f = tp.g[k].value(a) - tp.h[k].value(a);
    gam = gammaStep(p, gam, tp.delta[k], tp.energy[k], f);
    EXPECT_LE(gam, hi[k + 1] + 1e-10) << "k = " << k + 1;
    EXPECT_GE(gam, lo[k + 1] - 1e-10) << "k = " << k + 1;
  }
  // the torque respects its limits, and the tilt dynamics (30)-(31) hold
  for (int k = 0; k < n; ++k) {
    EXPECT_LE(sol.torque[k], p.torque_max + 1e-6);
    EXPECT_GE(sol.torque[k], p.torque_min - 1e-6);
    EXPECT_NEAR(sol.iw[k + 1], sol.iw[k] + tp.delta[k] * sol.zeta[k], 1e-8);
  }
}

}  // namespace
}  // namespace tiltwing
