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

// a random time-varying problem shaped like the MPC's: a lightly unstable plant with an affine term,
// positive definite costs with a cross term, the first 2 inputs boxed by +-umax (rows 0-3), 4 random
// general rows on state and inputs 0-1 (rows 4-7, offsets near `row_room`) softened by inputs 2 and 3,
// which rows 8-9 keep >= -row_room, so that every problem is feasible. Every stage's data differ, so
// that a stage's data mapped into a neighbour's rows or variables changes the solution.
struct Problem {
  int n = 20;
  std::vector<Horizon::Stage> st;
  MatX p;
  VecX x0;
};

Problem randomProblem(std::mt19937& rng, double umax, double row_room) {
  std::normal_distribution<double> nd(0, 1);
  auto rnd = [&](auto& mat, double scale) {
    for (int i = 0; i < mat.rows(); ++i) {
      for (int j = 0; j < mat.cols(); ++j) mat(i, j) = scale * nd(rng);
    }
  };
  Problem pr;
  pr.st.resize(pr.n);
  MatX a0;
  rnd(a0, 0.03);
  a0 += MatX::Identity();
  MatXU b0;
  rnd(b0, 0.3);
  for (int k = 0; k < pr.n; ++k) {
    Horizon::Stage& g = pr.st[k];
    MatX da;
    rnd(da, 0.005);
    g.a = a0 + da;
    MatXU db;
    rnd(db, 0.05);
    g.b = b0 + db;
    g.b.rightCols<2>().setZero();  // inputs 2 and 3 are violations, as in the MPC: no effect on the plant
    rnd(g.c, 0.02);
    MatX lq;
    rnd(lq, 0.3);
    g.q = lq * lq.transpose() + 0.5 * MatX::Identity();
    Eigen::Matrix<double, kU, kU> lr;
    rnd(lr, 0.3);
    g.r = lr * lr.transpose() + 0.5 * Eigen::Matrix<double, kU, kU>::Identity();
    rnd(g.m, 0.05);
    rnd(g.ql, 0.1);
    rnd(g.rl, 0.1);
    g.cc.setZero();
    g.dd.setZero();
    g.dd(0, 0) = 1;
    g.dd(1, 0) = -1;
    g.dd(2, 1) = 1;
    g.dd(3, 1) = -1;
    for (int i = 0; i < 4; ++i) g.e(i) = umax * (1 + 0.1 * nd(rng) * (umax < 100));
    for (int i = 4; i < 8; ++i) {
      for (int j = 0; j < kX; ++j) g.cc(i, j) = 0.3 * nd(rng);
      for (int j = 0; j < 2; ++j) g.dd(i, j) = 0.3 * nd(rng);
      g.dd(i, i < 6 ? 2 : 3) = -1;  // softened by inputs 2 and 3, as the MPC's alpha_e and V rows
      g.e(i) = row_room * (1 + 0.2 * std::abs(nd(rng)));
    }
    g.dd(8, 2) = -1;
    g.dd(9, 3) = -1;
    g.e(8) = g.e(9) = row_room;
  }
  pr.p = 3 * pr.st.back().q;
  rnd(pr.x0, 1.0);
  return pr;
}

void fill(const Problem& pr, Horizon* h) {
  h->setStages(pr.n);
  for (int k = 0; k < pr.n; ++k) h->stage(k) = pr.st[k];
  h->terminalP() = pr.p;
  h->terminalLinear().setZero();
  h->initialState() = pr.x0;
}

// finite-horizon LQR of the time-varying affine problem by the textbook backward recursion on the
// value function V_k(z) = 1/2 z' P z + p' z, then the rollout: u_0 .. u_{N-1}
std::vector<VecU> lqrInputs(const Problem& pr) {
  std::vector<Eigen::Matrix<double, kU, kX>> gain(pr.n);
  std::vector<VecU> ff(pr.n);
  MatX p = pr.p;
  VecX pl = VecX::Zero();
  for (int k = pr.n - 1; k >= 0; --k) {
    const Horizon::Stage& g = pr.st[k];
    const VecX pc = p * g.c + pl;  // the next value's gradient at the affine term
    const Eigen::Matrix<double, kU, kU> huu = g.r + g.b.transpose() * p * g.b;
    const Eigen::Matrix<double, kU, kX> hux = g.m.transpose() + g.b.transpose() * p * g.a;
    const VecU hu = g.rl + g.b.transpose() * pc;
    const Eigen::LDLT<Eigen::Matrix<double, kU, kU>> f(huu);
    gain[k] = f.solve(hux);
    ff[k] = f.solve(hu);
    const MatX hxx = g.q + g.a.transpose() * p * g.a;
    const VecX hx = g.ql + g.a.transpose() * pc;
    p = hxx - hux.transpose() * gain[k];
    p = 0.5 * (p + p.transpose()).eval();
    pl = hx - hux.transpose() * ff[k];
  }
  std::vector<VecU> u(pr.n);
  VecX z = pr.x0;
  for (int k = 0; k < pr.n; ++k) {
    u[k] = -gain[k] * z - ff[k];
    z = pr.st[k].a * z + pr.st[k].b * u[k] + pr.st[k].c;
  }
  return u;
}

// the reference solver, allowed more iterations than the MPC gives it
LqHorizonSettings referenceSettings() {
  LqHorizonSettings s;
  s.max_iter = 200;
  return s;
}

// the set-up every test shares: a problem drawn by randomProblem, a horizon filled with it, and the
// structured solver set up on that horizon. The solver keeps a pointer to the horizon and reads its
// data at every solve (the warm-start test changes them in place), so a Case is built where it is used
// and never copied or moved.
struct Case {
  Problem pr;
  Horizon h{Problem().n};
  Structured s;
};

::testing::AssertionResult setUp(std::mt19937& rng, double umax, double row_room, Case* c,
                                 const StructuredIpmSettings& settings = recedingHorizonIpmSettings()) {
  c->pr = randomProblem(rng, umax, row_room);
  fill(c->pr, &c->h);
  std::string error;
  if (!c->s.setup(c->h, settings, &error)) return ::testing::AssertionFailure() << "setup: " << error;
  return ::testing::AssertionSuccess();
}

TEST(StructuredHorizon, InactiveLimitsReproduceFiniteHorizonLqr) {
  std::mt19937 rng(7);
  Case c;
  ASSERT_TRUE(setUp(rng, 1e4, 1e4, &c));  // limits far from the LQR inputs
  const Problem& pr = c.pr;
  Structured& s = c.s;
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
    // tighter than the MPC's 1e-9: the comparison is of the optima, which some draws leave
    // ill-conditioned enough that 1e-9 moves an input by 2e-6
    StructuredIpmSettings tight = recedingHorizonIpmSettings();
    tight.tol = 1e-12;
    Case c;
    ASSERT_TRUE(setUp(rng, 0.5, 0.4, &c, tight)) << "trial " << trial;
    const Problem& pr = c.pr;
    Horizon& h = c.h;
    Structured& s = c.s;
    // the reference solve leaves the horizon's data as they are: the structured solver reads the same
    const LqHorizonResult ref = h.solve(referenceSettings(), false);
    ASSERT_TRUE(usable(ref.status)) << "trial " << trial << ": status " << static_cast<int>(ref.status);
    const StructuredHorizonResult res = s.solve(false, 0, 200);
    ASSERT_EQ(res.status, SolveStatus::Solved) << "trial " << trial << ": " << res.message;
    bool bound = false;
    for (int k = 0; k < pr.n; ++k) {
      EXPECT_LT((s.input(k) - h.input(k)).cwiseAbs().maxCoeff(), 1e-6)
          << "trial " << trial << " stage " << k << ", riccati status " << static_cast<int>(ref.status) << " in "
          << ref.iterations << " iterations (mu " << ref.mu << "), structured in " << res.iterations;
      EXPECT_GT(s.slack(k).minCoeff(), -1e-8) << "trial " << trial << " stage " << k;
      bound = bound || h.slack(k).minCoeff() < 1e-6;
    }
    binding += bound;
  }
  EXPECT_GE(binding, 25);  // the comparison is about binding limits, not the unconstrained optimum
}

TEST(StructuredHorizon, WarmStartFromTheShiftedSolutionConverges) {
  std::mt19937 rng(3);
  Case c;
  ASSERT_TRUE(setUp(rng, 0.5, 0.4, &c));
  const Problem& pr = c.pr;
  Horizon& h = c.h;
  Structured& s = c.s;
  const StructuredHorizonResult cold = s.solve(false, 0, 200);
  ASSERT_EQ(cold.status, SolveStatus::Solved);
  // the plant moves one step under the first input; the next update starts from there
  // and the horizon recedes: stage k takes stage k + 1's data, the last stage's repeat
  h.initialState() = pr.st[0].a * pr.x0 + pr.st[0].b * s.input(0) + pr.st[0].c;
  for (int k = 0; k + 1 < pr.n; ++k) h.stage(k) = pr.st[k + 1];
  const StructuredHorizonResult warm = s.solve(true, 0, 200);
  ASSERT_EQ(warm.status, SolveStatus::Solved);
  // the shifted start is close to the new optimum: a broken shift would cost a cold start's iterations
  EXPECT_LT(warm.iterations, cold.iterations) << "cold " << cold.iterations << ", warm " << warm.iterations;
  ASSERT_EQ(h.solve(referenceSettings(), false).status, SolveStatus::Solved);
  for (int k = 0; k < pr.n; ++k) EXPECT_LT((s.input(k) - h.input(k)).cwiseAbs().maxCoeff(), 1e-6) << k;
}

TEST(StructuredHorizon, IterationLimitAndTimeBudgetAreStatuses) {
  std::mt19937 rng(5);
  Case c;
  ASSERT_TRUE(setUp(rng, 0.5, 0.4, &c));
  Structured& s = c.s;
  EXPECT_EQ(s.solve(false, 0, 2).status, SolveStatus::IterationLimit);
  const StructuredHorizonResult late = s.solve(false, 1e-9, 200);  // over budget before the first step
  EXPECT_EQ(late.status, SolveStatus::IterationLimit);
  EXPECT_TRUE(late.timed_out);
  EXPECT_EQ(s.solve(false, 0, 200).status, SolveStatus::Solved);  // and nothing left behind
}

TEST(StructuredHorizon, ALimitThatVanishesSetsTheSolverUpAgain) {
  // an actuator without a range gives an infinite bound: the row stops being a row, the KKT layout
  // changes, and the solve must still be right (the Riccati IPM treats the bound as very far)
  std::mt19937 rng(13);
  Case c;
  ASSERT_TRUE(setUp(rng, 0.5, 0.4, &c));
  const Problem& pr = c.pr;
  Horizon& h = c.h;
  Structured& s = c.s;
  ASSERT_EQ(s.solve(false, 0, 200).status, SolveStatus::Solved);
  for (int k = 0; k < pr.n; ++k) h.stage(k).e(0) = INFINITY;
  const StructuredHorizonResult r = s.solve(true, 0, 200);
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  EXPECT_TRUE(r.resetup);
  for (int k = 0; k < pr.n; ++k) h.stage(k).e(0) = 1e6;
  ASSERT_TRUE(usable(h.solve(referenceSettings(), false).status));
  for (int k = 0; k < pr.n; ++k) EXPECT_LT((s.input(k) - h.input(k)).cwiseAbs().maxCoeff(), 1e-6) << k;
}

}  // namespace
}  // namespace tiltwing
