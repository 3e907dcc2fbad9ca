// The refinement stage: jets against finite differences, the longitudinal model against the wake law's own
// implementation, every derivative handed to IPOPT against finite differences, the residual measure
// against an RK4 integration, and a small refinement whose plan obeys (1)-(3) and its limits.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "planner/aerodynamics.h"
#include "planner/jet.h"
#include "planner/longitudinal_dynamics.h"
#include "planner/planner.h"
#include "planner/refinement.h"
#include "planner/refinement_nlp.h"

namespace tiltwing {
namespace {

constexpr double kDeg = M_PI / 180;

template <class S>
S composite(const S& a, const S& b, const S& c) {
  return asin(a * b / sqrt(a * a + c * 4.0 + 1.0)) * cos(b - c) + sin(a) / (b + 3.0);
}

TEST(Jet, MatchesFiniteDifferencesOfAComposite) {
  const double x[3] = {0.3, -0.7, 1.1};
  const Jet<3> j = composite(Jet<3>::variable(x[0], 0), Jet<3>::variable(x[1], 1), Jet<3>::variable(x[2], 2));
  EXPECT_NEAR(j.v, composite(x[0], x[1], x[2]), 1e-15);
  const double e = 1e-5;
  for (int i = 0; i < 3; ++i) {
    double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
    xp[i] += e;
    xm[i] -= e;
    EXPECT_NEAR(j.g(i), (composite(xp[0], xp[1], xp[2]) - composite(xm[0], xm[1], xm[2])) / (2 * e), 1e-8);
    const Jet<3> jp = composite(Jet<3>::variable(xp[0], 0), Jet<3>::variable(xp[1], 1), Jet<3>::variable(xp[2], 2));
    const Jet<3> jm = composite(Jet<3>::variable(xm[0], 0), Jet<3>::variable(xm[1], 1), Jet<3>::variable(xm[2], 2));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(j.h(i, k), (jp.g(k) - jm.g(k)) / (2 * e), 1e-7) << i << "," << k;
  }
  EXPECT_TRUE(j.h.isApprox(j.h.transpose(), 1e-14));
}

TEST(LongitudinalDynamics, AgreesWithTheWakeLawAndTheEquationsOfMotion) {
  const AircraftParams p;
  for (double v : {0.5, 8.0, 39.0})
    for (double gamma : {-0.2, 0.0, 0.4})
      for (double iw : {0.0, 0.6, 1.3})
        for (double t : {0.0, 900.0, 7000.0}) {
          const auto r = longitudinalRates<double>(p, v, gamma, iw, t);
          const double a = iw - gamma;
          const WingForces w = wingForces(p, v, a, t);
          EXPECT_NEAR(r.accel, (t * std::cos(a) - w.drag - p.mass * p.gravity * std::sin(gamma)) / p.mass, 1e-9);
          EXPECT_NEAR(r.gamma_rate * v, (t * std::sin(a) + w.lift - p.mass * p.gravity * std::cos(gamma)) / p.mass,
                      1e-9);
          EXPECT_NEAR(std::asin(r.sin_alpha_e), w.alpha_e, 1e-12);
          EXPECT_NEAR(r.drive_power, tauFromThrust(p, t, a) * v, 1e-6);
          EXPECT_NEAR(r.x_rate, v * std::cos(gamma), 1e-12);
        }
}

// a short, non-uniform program on a curved path, at a point away from any bound
struct SmallNlp {
  AircraftParams p;
  Path path{[] {
    PathSpec s;
    s.type = PathSpec::Type::CosineClimb;
    s.climb_height_m = 40;
    s.climb_length_m = 100;
    return s;
  }()};
  CollocationProblem prob;
  std::vector<double> x;
  SmallNlp() {
    prob.path = &path;
    prob.sigma = {0, 0.1, 0.25, 0.45, 0.7, 1.0};
    prob.path_weight = 0.3;
    prob.torque_rate_weight = 0.2;
    prob.thrust_rate_weight = 0.1;
    prob.xf = 60;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    const int nodes = 6;
    x.assign(CollocationNlp::kVarsPerNode * nodes, 0);
    for (int k = 0; k < nodes; ++k) {
      double* z = x.data() + CollocationNlp::kVarsPerNode * k;
      z[CollocationNlp::X] = 10 * k + u(rng);
      z[CollocationNlp::Alt] = path.altitude(z[0]) + u(rng);
      z[CollocationNlp::V] = 5 + 3 * k + u(rng);
      z[CollocationNlp::Gamma] = 0.2 + 0.1 * u(rng);
      z[CollocationNlp::Iw] = 0.8 + 0.2 * u(rng);
      z[CollocationNlp::Omega] = 0.05 * u(rng);
      z[CollocationNlp::T] = 3000 + 500 * u(rng);
      z[CollocationNlp::M] = 20 * u(rng);
    }
    x.back() = 6.5;  // t_f in the last node's torque slot
  }
};

TEST(CollocationNlp, DerivativesMatchFiniteDifferences) {
  SmallNlp s;
  CollocationNlp nlp(s.p, s.prob, s.x);
  Ipopt::Index n, m, nj, nh;
  Ipopt::TNLP::IndexStyleEnum style;
  ASSERT_TRUE(nlp.get_nlp_info(n, m, nj, nh, style));
  std::vector<double> x = s.x;
  std::vector<double> grad(n), g(m), gp(m), gm(m), jac(nj), hv(nh);
  std::vector<Ipopt::Index> jr(nj), jc(nj), hr(nh), hc(nh);
  ASSERT_TRUE(nlp.eval_jac_g(n, nullptr, true, m, nj, jr.data(), jc.data(), nullptr));
  ASSERT_TRUE(nlp.eval_h(n, nullptr, true, 1, m, nullptr, true, nh, hr.data(), hc.data(), nullptr));
  ASSERT_TRUE(nlp.eval_grad_f(n, x.data(), true, grad.data()));
  ASSERT_TRUE(nlp.eval_jac_g(n, x.data(), true, m, nj, nullptr, nullptr, jac.data()));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> lambda(m);
  for (auto& l : lambda) l = u(rng);
  const double sigma_f = 0.7;
  ASSERT_TRUE(nlp.eval_h(n, x.data(), true, sigma_f, m, lambda.data(), true, nh, nullptr, nullptr, hv.data()));
  // dense copies of the sparse matrices (entries are not repeated)
  std::vector<double> jd(static_cast<size_t>(m) * n, 0.0), hd(static_cast<size_t>(n) * n, 0.0);
  for (int q = 0; q < nj; ++q) jd[static_cast<size_t>(jr[q]) * n + jc[q]] += jac[q];
  for (int q = 0; q < nh; ++q) {
    ASSERT_GE(hr[q], hc[q]) << "entry " << q << " is not in the lower triangle";
    hd[static_cast<size_t>(hr[q]) * n + hc[q]] += hv[q];
    if (hr[q] != hc[q]) hd[static_cast<size_t>(hc[q]) * n + hr[q]] += hv[q];
  }
  // gradient of the Lagrangian, sigma_f f + lambda' g, for the Hessian check
  auto lagGrad = [&](const std::vector<double>& xx, std::vector<double>* out) {
    std::vector<double> gf(n), jv(nj);
    nlp.eval_grad_f(n, xx.data(), true, gf.data());
    nlp.eval_jac_g(n, xx.data(), true, m, nj, nullptr, nullptr, jv.data());
    out->assign(n, 0.0);
    for (int i = 0; i < n; ++i) (*out)[i] = sigma_f * gf[i];
    for (int q = 0; q < nj; ++q) (*out)[jc[q]] += lambda[jr[q]] * jv[q];
  };
  for (int i = 0; i < n; ++i) {
    const double e = 1e-6 * std::max(1.0, std::fabs(x[i]));
    std::vector<double> xp = x, xm = x;
    xp[i] += e;
    xm[i] -= e;
    double fp, fm;
    nlp.eval_f(n, xp.data(), true, fp);
    nlp.eval_f(n, xm.data(), true, fm);
    EXPECT_NEAR(grad[i], (fp - fm) / (2 * e), 1e-6 * std::max(1.0, std::fabs(grad[i]))) << "gradient " << i;
    nlp.eval_g(n, xp.data(), true, m, gp.data());
    nlp.eval_g(n, xm.data(), true, m, gm.data());
    for (int r = 0; r < m; ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * e), an = jd[static_cast<size_t>(r) * n + i];
      EXPECT_NEAR(an, fd, 1e-6 * std::max(1.0, std::fabs(fd))) << "jacobian row " << r << " var " << i;
    }
    std::vector<double> lp, lm;
    lagGrad(xp, &lp);
    lagGrad(xm, &lm);
    for (int k = 0; k < n; ++k) {
      const double fd = (lp[k] - lm[k]) / (2 * e), an = hd[static_cast<size_t>(k) * n + i];
      // the path curvature inside the exact Hessian is itself a central difference: 1e-5 relative
      EXPECT_NEAR(an, fd, 1e-5 * std::max(1.0, std::fabs(fd))) << "hessian " << k << "," << i;
    }
  }
}

// a plan made by RK4 integration of (1)-(4) at a fine step, sampled every `every` steps: the thrust is linear
// in time and the torque held over each sample interval, the plan's own conventions
Plan integratedPlan(const AircraftParams& p, int every, double speed_scale) {
  const double h = 0.002;
  const int samples = 200;
  Plan pl;
  pl.resize(samples + 1);
  double st[6] = {0, 0, 6, 0.05, 0.9, 0};  // x, alt, V, gamma, i_w, omega
  auto thrust = [](double t) { return 2500 + 300 * t; };
  auto torque = [](int i) { return 30 * std::sin(0.3 * i); };
  auto rhs = [&](const double* y, double t, int i, double* d) {
    const auto r = longitudinalRates<double>(p, y[2], y[3], y[4], thrust(t));
    d[0] = r.x_rate, d[1] = r.alt_rate, d[2] = r.accel, d[3] = r.gamma_rate, d[4] = y[5];
    d[5] = torque(i) / p.wing_inertia;
  };
  double t = 0;
  for (int i = 0; i <= samples; ++i) {
    pl.t[i] = t, pl.x[i] = st[0], pl.alt[i] = st[1], pl.v[i] = st[2], pl.gamma[i] = st[3], pl.iw[i] = st[4];
    pl.v[i] *= speed_scale;
    pl.thrust[i] = thrust(t);
    pl.torque[i] = torque(std::min(i, samples - 1));
    if (i == samples) break;
    for (int j = 0; j < every; ++j) {
      double k1[6], k2[6], k3[6], k4[6], y[6];
      rhs(st, t, i, k1);
      for (int c = 0; c < 6; ++c) y[c] = st[c] + 0.5 * h * k1[c];
      rhs(y, t + 0.5 * h, i, k2);
      for (int c = 0; c < 6; ++c) y[c] = st[c] + 0.5 * h * k2[c];
      rhs(y, t + 0.5 * h, i, k3);
      for (int c = 0; c < 6; ++c) y[c] = st[c] + h * k3[c];
      rhs(y, t + h, i, k4);
      for (int c = 0; c < 6; ++c) st[c] += h / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
      t += h;
    }
  }
  return pl;
}

TEST(DynamicsResiduals, SmallForAnIntegratedTrajectoryLargeForAnInconsistentOne) {
  const AircraftParams p;
  const DynamicsResiduals fine = dynamicsResiduals(p, integratedPlan(p, 10, 1.0));  // 20 ms samples
  EXPECT_LT(fine.accel_rms_g, 1e-3);
  EXPECT_LT(fine.normal_rms_g, 1e-3);
  EXPECT_LT(fine.torque_rms, 1e-6);  // exact for a held torque
  const DynamicsResiduals coarse = dynamicsResiduals(p, integratedPlan(p, 40, 1.0));
  EXPECT_GT(coarse.accel_rms_g, 2 * fine.accel_rms_g);  // the trapezoid's error grows with the step
  const DynamicsResiduals off = dynamicsResiduals(p, integratedPlan(p, 10, 1.05));  // speed 5% off
  EXPECT_GT(off.accel_rms_g + off.normal_rms_g, 10 * (fine.accel_rms_g + fine.normal_rms_g));
}

// The default forward transition along a level 500 m path, planned by Algorithm 1 at `steps` uniform steps,
// and the refinement's limits from the same settings
struct LevelForward {
  AircraftParams p;
  Path path;
  BoundaryConditions bc;
  PlannerSettings s;
  RefineLimits lim;
  PlanResult a1;
  explicit LevelForward(long steps) : path(levelPath()) {
    s.mesh.steps = steps;
    lim.alpha_e_max = s.tube.alpha_e_max;
    lim.v_min = s.p1.v_min;
    lim.time_weight = s.p1.time_weight;
    a1 = planTransition(p, path, bc, s);
  }
  static PathSpec levelPath() {
    PathSpec ps;
    ps.length_m = 500;
    return ps;
  }
};

// Algorithm 1 on a coarse forward mesh, refined at the paper's limits
TEST(Refinement, CoarseForwardTransitionObeysTheDynamicsAndItsLimits) {
  const LevelForward f(250);
  const AircraftParams& p = f.p;
  const Path& path = f.path;
  const BoundaryConditions& bc = f.bc;
  const RefineLimits& lim = f.lim;
  const PlanResult& a1 = f.a1;
  ASSERT_TRUE(usable(a1.status)) << a1.diagnosis;
  RefineSettings rs;
  rs.enabled = true;
  const RefineResult r = refineTrajectory(p, path, bc, lim, rs, a1.plan);
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.diagnosis;
  EXPECT_LT(r.residuals.accel_rms_g, 1e-6);
  EXPECT_LT(r.residuals.normal_rms_g, 1e-6);
  EXPECT_LT(r.residuals.torque_rms, 1e-6);
  const Plan& pl = r.plan;
  const double ae_bound = lim.alpha_e_max - rs.alpha_e_margin;
  for (size_t k = 0; k < pl.size(); ++k) {
    EXPECT_LE(std::fabs(pl.alpha_e[k]), ae_bound + 1e-7) << k;
    EXPECT_LE(pl.thrust[k], (1 - rs.input_margin) * p.thrust_max + 1e-6) << k;
    EXPECT_LE(std::fabs(pl.torque[k]), (1 - rs.input_margin) * p.torque_max + 1e-6) << k;
    EXPECT_LE(std::fabs(pl.gamma[k]), rs.gamma_max + 1e-9) << k;
    EXPECT_LE(std::fabs(pl.alt[k] - path.altitude(pl.x[k])), rs.path_band_m + 1e-6) << k;
  }
  EXPECT_NEAR(pl.v.front(), bc.v0, 1e-12);
  EXPECT_NEAR(pl.v.back(), bc.vf, 1e-12);
  EXPECT_NEAR(pl.x.back(), path.xEnd(), 1e-9);
  EXPECT_NEAR(pl.alt.back(), path.altitude(path.xEnd()), 1e-9);
  EXPECT_NEAR(pl.iw.front(), bc.iw0, 1e-12);
  // the plan climbs far less than Algorithm 1's, and costs at most a few percent more than P1
  EXPECT_LT(r.max_path_dev, 0.2 * a1.alt_gain);
  EXPECT_LT(r.objective, 1.08 * a1.p1_objective);
  EXPECT_GT(r.energy_term + lim.time_weight * r.duration, 0.99 * a1.p1_objective);
}

// The same refinement solved twice gives the same digits: with MUMPS's automatic ordering (SCOTCH, whose
// random numbers advance from one solve to the next) the two solves below differed in their last digits
TEST(Refinement, IpoptIsReproducible) {
  const LevelForward f(500);
  ASSERT_TRUE(usable(f.a1.status)) << f.a1.diagnosis;
  RefineSettings rs;
  rs.enabled = true;
  rs.structured = false;
  const RefineResult a = refineTrajectory(f.p, f.path, f.bc, f.lim, rs, f.a1.plan);
  const RefineResult b = refineTrajectory(f.p, f.path, f.bc, f.lim, rs, f.a1.plan);
  ASSERT_EQ(a.status, SolveStatus::Solved) << a.diagnosis;
  ASSERT_EQ(b.status, SolveStatus::Solved) << b.diagnosis;
  ASSERT_EQ(a.plan.size(), b.plan.size());
  size_t differ = 0;
  for (size_t k = 0; k < a.plan.size(); ++k) {
    differ += a.plan.thrust[k] != b.plan.thrust[k] || a.plan.torque[k] != b.plan.torque[k] ||
              a.plan.v[k] != b.plan.v[k] || a.plan.iw[k] != b.plan.iw[k];
  }
  EXPECT_EQ(differ, 0u) << "the two refined plans differ at " << differ << " of " << a.plan.size() << " nodes";
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(Refinement, AnImpossibleMarginIsReportedNotThrown) {
  const AircraftParams p;
  PathSpec ps;
  ps.length_m = 500;
  const Path path(ps);
  Plan guess;
  guess.resize(3);
  guess.t = {0, 1, 2};
  guess.v = {0.5, 1, 2};
  guess.x = {0, 1, 2};
  RefineSettings rs;
  rs.alpha_e_margin = 20 * kDeg;  // more than the whole bound
  const RefineResult r = refineTrajectory(p, path, BoundaryConditions{}, RefineLimits{}, rs, guess);
  EXPECT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_NE(r.diagnosis.find("alpha_e_margin"), std::string::npos);
}

}  // namespace
}  // namespace tiltwing
