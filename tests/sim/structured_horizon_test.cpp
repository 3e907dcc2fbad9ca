// The MPC's horizon problem solved by the planner's structured IPM (sim/structured_horizon.h), at the
// MPC's own sizes, against the textbook finite-horizon LQR when no limit binds and against the second,
// independent solver (LqHorizon's Riccati IPM) on random problems whose limits bind.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "sim/lq_horizon.h"
#include "sim/structured_horizon.h"

namespace tiltwing {
namespace {

constexpr int kX = 10, kU = 4, kC = 10;  // the sizes of the MPC's horizon (sim/mpc_controller.cpp)
using Horizon = LqHorizon<kX, kU, kC>;
using Structured = StructuredHorizon<kX, kU, kC>;
using MatX = Eigen::Matrix<double, kX, kX>;
using MatXU = Eigen::Matrix<double, kX, kU>;
using VecX = Eigen::Matrix<double, kX, 1>;
using VecU = Eigen::Matrix<double, kU, 1>;

// a random problem shaped like the MPC's: a lightly unstable plant, positive definite costs with a cross
// term, the first 2 inputs boxed by +-umax (rows 0-3), 4 random general rows on state and inputs 0-1
// (rows 4-7, offsets `row_room`) softened by inputs 2 and 3, which rows 8-9 keep >= -row_room, so that
// every problem is feasible
struct Problem {
  int n = 20;
  MatX a, q, p;
  MatXU b, m;
  Eigen::Matrix<double, kU, kU> r;
  Eigen::Matrix<double, kC, kX> cc;
  Eigen::Matrix<double, kC, kU> dd;
  Eigen::Matrix<double, kC, 1> e;
  VecX x0, ql;
  VecU rl;
};

Problem randomProblem(std::mt19937& rng, double umax, double row_room) {
  std::normal_distribution<double> nd(0, 1);
  auto rnd = [&](auto& mat, double scale) {
    for (int i = 0; i < mat.rows(); ++i) {
      for (int j = 0; j < mat.cols(); ++j) mat(i, j) = scale * nd(rng);
    }
  };
  Problem pr;
  rnd(pr.a, 0.03);
  pr.a += 1.0 * MatX::Identity();
  rnd(pr.b, 0.3);
  pr.b.rightCols<2>().setZero();  // inputs 2 and 3 are violations, as in the MPC: no effect on the plant
  MatX lq;
  rnd(lq, 0.3);
  pr.q = lq * lq.transpose() + 0.5 * MatX::Identity();
  Eigen::Matrix<double, kU, kU> lr;
  rnd(lr, 0.3);
  pr.r = lr * lr.transpose() + 0.5 * Eigen::Matrix<double, kU, kU>::Identity();
  rnd(pr.m, 0.05);
  pr.p = 3 * pr.q;
  rnd(pr.x0, 1.0);
  rnd(pr.ql, 0.1);
  rnd(pr.rl, 0.1);
  pr.cc.setZero();
  pr.dd.setZero();
  pr.dd(0, 0) = 1;
  pr.dd(1, 0) = -1;
  pr.dd(2, 1) = 1;
  pr.dd(3, 1) = -1;
  for (int i = 0; i < 4; ++i) pr.e(i) = umax;
  for (int i = 4; i < 8; ++i) {
    for (int j = 0; j < kX; ++j) pr.cc(i, j) = 0.3 * nd(rng);
    for (int j = 0; j < 2; ++j) pr.dd(i, j) = 0.3 * nd(rng);
    pr.dd(i, i < 6 ? 2 : 3) = -1;  // softened by inputs 2 and 3, as the MPC's alpha_e and V rows
    pr.e(i) = row_room;
  }
  pr.dd(8, 2) = -1;
  pr.dd(9, 3) = -1;
  pr.e(8) = pr.e(9) = row_room;
  return pr;
}

void fill(const Problem& pr, Horizon* h) {
  h->setStages(pr.n);
  for (int k = 0; k < pr.n; ++k) {
    Horizon::Stage& g = h->stage(k);
    g.a = pr.a;
    g.b = pr.b;
    g.c.setZero();
    g.q = pr.q;
    g.m = pr.m;
    g.r = pr.r;
    g.ql = pr.ql;
    g.rl = pr.rl;
    g.cc = pr.cc;
    g.dd = pr.dd;
    g.e = pr.e;
  }
  h->terminalP() = pr.p;
  h->terminalLinear().setZero();
  h->initialState() = pr.x0;
}

// finite-horizon LQR with cross and linear terms by the textbook backward recursion on the affine value
// function V_k(z) = 1/2 z' P z + p' z, then the rollout: u_0 .. u_{N-1}
std::vector<VecU> lqrInputs(const Problem& pr) {
  std::vector<Eigen::Matrix<double, kU, kX>> gain(pr.n);
  std::vector<VecU> ff(pr.n);
  MatX p = pr.p;
  VecX pl = VecX::Zero();
  for (int k = pr.n - 1; k >= 0; --k) {
    const Eigen::Matrix<double, kU, kU> huu = pr.r + pr.b.transpose() * p * pr.b;
    const Eigen::Matrix<double, kU, kX> hux = pr.m.transpose() + pr.b.transpose() * p * pr.a;
    const VecU hu = pr.rl + pr.b.transpose() * pl;
    const Eigen::LDLT<Eigen::Matrix<double, kU, kU>> f(huu);
    gain[k] = f.solve(hux);
    ff[k] = f.solve(hu);
    const MatX hxx = pr.q + pr.a.transpose() * p * pr.a;
    const VecX hx = pr.ql + pr.a.transpose() * pl;
    p = hxx - hux.transpose() * gain[k];
    p = 0.5 * (p + p.transpose()).eval();
    pl = hx - hux.transpose() * ff[k];
  }
  std::vector<VecU> u(pr.n);
  VecX z = pr.x0;
  for (int k = 0; k < pr.n; ++k) {
    u[k] = -gain[k] * z - ff[k];
    z = pr.a * z + pr.b * u[k];
  }
  return u;
}

// the reference solver, allowed more iterations than the MPC gives it
LqHorizonSettings referenceSettings() {
  LqHorizonSettings s;
  s.max_iter = 200;
  return s;
}

TEST(StructuredHorizon, InactiveLimitsReproduceFiniteHorizonLqr) {
  std::mt19937 rng(7);
  const Problem pr = randomProblem(rng, 1e4, 1e4);  // limits far from the LQR inputs
  Horizon h(pr.n);
  fill(pr, &h);
  Structured s;
  std::string error;
  ASSERT_TRUE(s.setup(h, StructuredIpmSettings(), &error)) << error;
  const StructuredHorizonResult res = s.solve(false, 0, 100);
  ASSERT_EQ(res.status, SolveStatus::Solved) << res.message;
  const std::vector<VecU> ref = lqrInputs(pr);
  EXPECT_GT(ref[0].cwiseAbs().maxCoeff(), 0.1);  // a non-trivial input to compare
  for (int k = 0; k < pr.n; ++k) {
    for (int i = 0; i < kU; ++i) EXPECT_NEAR(s.input(k)(i), ref[k](i), 1e-6) << "stage " << k << " input " << i;
  }
}

TEST(StructuredHorizon, AgreesWithTheRiccatiIpmWhereTheLimitsBind) {
  std::mt19937 rng(11);
  int binding = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Problem pr = randomProblem(rng, 0.5, 0.4);
    Horizon h(pr.n);
    fill(pr, &h);
    const LqHorizonResult ref = h.solve(referenceSettings(), false);
    ASSERT_TRUE(usable(ref.status)) << "trial " << trial << ": status " << static_cast<int>(ref.status);
    Structured s;
    std::string error;
    ASSERT_TRUE(s.setup(h, StructuredIpmSettings(), &error)) << error;
    const StructuredHorizonResult res = s.solve(false, 0, 200);
    ASSERT_EQ(res.status, SolveStatus::Solved) << "trial " << trial << ": " << res.message;
    bool bound = false;
    for (int k = 0; k < pr.n; ++k) {
      EXPECT_LT((s.input(k) - h.input(k)).cwiseAbs().maxCoeff(), 1e-6) << "trial " << trial << " stage " << k;
      EXPECT_GT(s.slack(k).minCoeff(), -1e-8) << "trial " << trial << " stage " << k;
      bound = bound || h.slack(k).minCoeff() < 1e-6;
    }
    binding += bound;
  }
  EXPECT_GE(binding, 25);  // the comparison is about binding limits, not the unconstrained optimum
}

TEST(StructuredHorizon, WarmStartFromTheShiftedSolutionConverges) {
  std::mt19937 rng(3);
  const Problem pr = randomProblem(rng, 0.5, 0.4);
  Horizon h(pr.n);
  fill(pr, &h);
  Structured s;
  std::string error;
  ASSERT_TRUE(s.setup(h, StructuredIpmSettings(), &error)) << error;
  const StructuredHorizonResult cold = s.solve(false, 0, 200);
  ASSERT_EQ(cold.status, SolveStatus::Solved);
  // the plant moves one step under the first input; the next update starts from there
  h.initialState() = pr.a * pr.x0 + pr.b * s.input(0);
  const StructuredHorizonResult warm = s.solve(true, 0, 200);
  ASSERT_EQ(warm.status, SolveStatus::Solved);
  ASSERT_EQ(h.solve(referenceSettings(), false).status, SolveStatus::Solved);
  for (int k = 0; k < pr.n; ++k) EXPECT_LT((s.input(k) - h.input(k)).cwiseAbs().maxCoeff(), 1e-6) << k;
}

TEST(StructuredHorizon, IterationLimitAndTimeBudgetAreStatuses) {
  std::mt19937 rng(5);
  const Problem pr = randomProblem(rng, 0.5, 0.4);
  Horizon h(pr.n);
  fill(pr, &h);
  Structured s;
  std::string error;
  ASSERT_TRUE(s.setup(h, StructuredIpmSettings(), &error)) << error;
  EXPECT_EQ(s.solve(false, 0, 2).status, SolveStatus::IterationLimit);
  const StructuredHorizonResult late = s.solve(false, 1e-9, 200);  // over budget before the first step
  EXPECT_EQ(late.status, SolveStatus::IterationLimit);
  EXPECT_TRUE(late.timed_out);
  EXPECT_EQ(s.solve(false, 0, 200).status, SolveStatus::Solved);  // and nothing left behind
}

}  // namespace
}  // namespace tiltwing
