// The LQ horizon solver (sim/lq_horizon.h) against an independent finite-horizon Riccati solution,
// with limits it must respect, and its iteration-limit status.
#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "sim/lq_horizon.h"

namespace tiltwing {
namespace {

using Toy = LqHorizon<3, 2, 4>;

// a lightly unstable 3-state, 2-input toy plant (discrete, dt = 0.1)
Eigen::Matrix3d toyA() {
  Eigen::Matrix3d a;
  a << 1.02, 0.1, 0.0, -0.05, 0.98, 0.1, 0.01, 0.0, 1.01;
  return a;
}
Eigen::Matrix<double, 3, 2> toyB() {
  Eigen::Matrix<double, 3, 2> b;
  b << 0.0, 0.05, 0.1, 0.0, 0.02, 0.08;
  return b;
}

// the problem on the toy plant: cost diag(q), diag(r), terminal P; box |u_i| <= umax as 4 rows
void fill(Toy* qp, int n, const Eigen::Vector3d& x0, double umax, const Eigen::Matrix3d& p) {
  qp->setStages(n);
  for (int k = 0; k < n; ++k) {
    Toy::Stage& g = qp->stage(k);
    g.a = toyA();
    g.b = toyB();
    g.c.setZero();
    g.q = Eigen::Vector3d(2, 1, 0.5).asDiagonal();
    g.m.setZero();
    g.r = Eigen::Vector2d(0.3, 0.7).asDiagonal();
    g.ql.setZero();
    g.rl.setZero();
    g.cc.setZero();
    g.dd.setZero();
    g.dd(0, 0) = 1;
    g.dd(1, 0) = -1;
    g.dd(2, 1) = 1;
    g.dd(3, 1) = -1;
    g.e.setConstant(umax);
  }
  qp->terminalP() = p;
  qp->terminalLinear().setZero();
  qp->initialState() = x0;
}

// the finite-horizon LQR by the textbook backward recursion, then a rollout: the inputs u_0 .. u_{N-1}
std::vector<Eigen::Vector2d> riccatiInputs(int n, const Eigen::Vector3d& x0, const Eigen::Matrix3d& pn) {
  const Eigen::Matrix3d a = toyA(), q = Eigen::Vector3d(2, 1, 0.5).asDiagonal();
  const Eigen::Matrix<double, 3, 2> b = toyB();
  const Eigen::Matrix2d r = Eigen::Vector2d(0.3, 0.7).asDiagonal();
  std::vector<Eigen::Matrix<double, 2, 3>> k(n);
  Eigen::Matrix3d p = pn;
  for (int i = n - 1; i >= 0; --i) {
    k[i] = (r + b.transpose() * p * b).inverse() * b.transpose() * p * a;
    p = q + a.transpose() * p * a - a.transpose() * p * b * k[i];
  }
  std::vector<Eigen::Vector2d> u(n);
  Eigen::Vector3d x = x0;
  for (int i = 0; i < n; ++i) {
    u[i] = -k[i] * x;
    x = a * x + b * u[i];
  }
  return u;
}

TEST(LqHorizon, InactiveLimitsReproduceFiniteHorizonLqr) {
  const int n = 25;
  const Eigen::Vector3d x0(1.0, -0.5, 0.3);
  const Eigen::Matrix3d pn = 5 * Eigen::Matrix3d::Identity();
  Toy qp(n);
  fill(&qp, n, x0, 1e3, pn);  // the limits are far from the LQR inputs (|u| < 3)
  const LqHorizonResult res = qp.solve(LqHorizonSettings(), false);
  ASSERT_EQ(res.status, SolveStatus::Solved) << res.iterations;
  const std::vector<Eigen::Vector2d> ref = riccatiInputs(n, x0, pn);
  EXPECT_GT(ref[0].cwiseAbs().maxCoeff(), 0.1);  // a non-trivial input to compare
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(qp.input(k)(i), ref[k](i), 1e-6) << "stage " << k << " input " << i;
  }
  // the states are the plant's rollout of those inputs
  Eigen::Vector3d x = x0;
  for (int k = 0; k < n; ++k) x = toyA() * x + toyB() * qp.input(k);
  EXPECT_LT((x - qp.state(n)).norm(), 1e-9);
}

TEST(LqHorizon, RespectsTheLimitTheLqrViolates) {
  const int n = 25;
  const Eigen::Vector3d x0(8.0, -4.0, 3.0);
  const Eigen::Matrix3d pn = 5 * Eigen::Matrix3d::Identity();
  const double umax = 2.0;
  const std::vector<Eigen::Vector2d> lqr = riccatiInputs(n, x0, pn);
  ASSERT_GT(lqr[0].cwiseAbs().maxCoeff(), 1.5 * umax);  // the unconstrained optimum breaks the limit
  Toy qp(n);
  fill(&qp, n, x0, umax, pn);
  const LqHorizonResult res = qp.solve(LqHorizonSettings(), false);
  ASSERT_EQ(res.status, SolveStatus::Solved);
  bool at_limit = false;
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(std::abs(qp.input(k)(i)), umax + 1e-8) << "stage " << k;
      at_limit = at_limit || std::abs(qp.input(k)(i)) > umax - 1e-6;
    }
  }
  EXPECT_TRUE(at_limit);
  // optimality against the clipped LQR rollout: the constrained optimum costs no more than any
  // feasible input sequence, here the LQR's inputs clipped to the box
  auto cost = [&](const std::vector<Eigen::Vector2d>& u) {
    Eigen::Vector3d x = x0;
    double c = 0;
    for (int k = 0; k < n; ++k) {
      c += 0.5 * (x.transpose() * Eigen::Vector3d(2, 1, 0.5).asDiagonal() * x)(0) +
           0.5 * (u[k].transpose() * Eigen::Vector2d(0.3, 0.7).asDiagonal() * u[k])(0);
      x = toyA() * x + toyB() * u[k];
    }
    return c + 0.5 * (x.transpose() * pn * x)(0);
  };
  std::vector<Eigen::Vector2d> clipped = lqr, mine(n);
  for (auto& u : clipped) u = u.cwiseMax(-umax).cwiseMin(umax);
  for (int k = 0; k < n; ++k) mine[k] = qp.input(k);
  EXPECT_LE(cost(mine), cost(clipped) + 1e-9);
}

TEST(LqHorizon, WarmStartFromTheShiftedSolutionConverges) {
  const int n = 25;
  const Eigen::Matrix3d pn = 5 * Eigen::Matrix3d::Identity();
  Toy qp(n);
  fill(&qp, n, Eigen::Vector3d(8.0, -4.0, 3.0), 2.0, pn);
  const LqHorizonResult cold = qp.solve(LqHorizonSettings(), false);
  ASSERT_EQ(cold.status, SolveStatus::Solved);
  const Eigen::Vector3d x1 = qp.state(1);
  qp.shift();
  qp.initialState() = x1;
  const LqHorizonResult warm = qp.solve(LqHorizonSettings(), true);
  ASSERT_EQ(warm.status, SolveStatus::Solved);
  Toy fresh(n);
  fill(&fresh, n, x1, 2.0, pn);
  ASSERT_EQ(fresh.solve(LqHorizonSettings(), false).status, SolveStatus::Solved);
  for (int k = 0; k < n; ++k) EXPECT_LT((qp.input(k) - fresh.input(k)).norm(), 1e-6) << k;
}

TEST(LqHorizon, IterationLimitIsAStatus) {
  Toy qp(10);
  fill(&qp, 10, Eigen::Vector3d(1, 0, 0), 1.0, Eigen::Matrix3d::Identity());
  LqHorizonSettings s;
  s.max_iter = 0;
  const LqHorizonResult r = qp.solve(s, false);
  EXPECT_EQ(r.status, SolveStatus::IterationLimit);
  EXPECT_EQ(r.iterations, 0);
  s.max_iter = 2;
  EXPECT_EQ(qp.solve(s, false).status, SolveStatus::IterationLimit);
}

}  // namespace
}  // namespace tiltwing
