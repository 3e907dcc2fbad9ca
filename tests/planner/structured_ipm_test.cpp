// The structured interior-point method: its block-tridiagonal factorisation against a dense solve, and
// P2-double-dagger against IPOPT (the independent solver) on hundreds of generated problems, feasible and
// infeasible; and P1-dagger (the speed profile) against IPOPT on every shipped scenario.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "eval/scenario.h"
#include "planner/block_tridiagonal.h"
#include "planner/planner.h"
#include "planner/planner_steps.h"
#include "planner/refinement.h"
#include "planner/speed_profile.h"
#include "planner/speed_profile_internal.h"
#include "planner/tube_program.h"
#include "sim/aircraft_loader.h"
#include "tests/support/meshed_scenario.h"
#include "planner/structured_ipm.h"
#include "planner/tnlp_stage_program.h"
#include "planner/tube_nlp.h"

namespace tiltwing {
namespace {

constexpr double kDeg = M_PI / 180;

TEST(StructuredIpm, BlockTridiagonalLdltMatchesDenseSolve) {
  constexpr int NB = 8, NX = 6;
  const int blocks = 40, n = NB * blocks;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1, 1);
  BlockTridiagonalLdlt<NB> kkt;
  kkt.resize(blocks);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  // quasi-definite: positive definite primal slots, negative definite dual slots, random couplings
  for (int k = 0; k < blocks; ++k) {
    Eigen::Matrix<double, NB, NB> a = Eigen::Matrix<double, NB, NB>::Zero();
    Eigen::Matrix<double, NX, NX> r = Eigen::Matrix<double, NX, NX>::NullaryExpr([&]() { return d(rng); });
    a.topLeftCorner<NX, NX>() = r * r.transpose() + 1e-3 * Eigen::Matrix<double, NX, NX>::Identity();
    a.bottomRightCorner<NB - NX, NB - NX>() = -1e-6 * Eigen::Matrix<double, NB - NX, NB - NX>::Identity();
    Eigen::Matrix<double, NB - NX, NX> j = Eigen::Matrix<double, NB - NX, NX>::NullaryExpr([&]() { return d(rng); });
    a.bottomLeftCorner<NB - NX, NX>() = j;
    a.topRightCorner<NX, NB - NX>() = j.transpose();
    kkt.diag(k) = a;
    dense.block<NB, NB>(NB * k, NB * k) = a;
    if (k + 1 < blocks) {
      // couplings of x_{k+1} with x_k (both primal) and with y_k (the dynamics rows of stage k)
      Eigen::Matrix<double, NB, NB> b = Eigen::Matrix<double, NB, NB>::Zero();
      b.topLeftCorner<NX, NX>() = 0.1 * Eigen::Matrix<double, NX, NX>::NullaryExpr([&]() { return d(rng); });
      b.topRightCorner<NX, NB - NX>() = Eigen::Matrix<double, NX, NB - NX>::NullaryExpr([&]() { return d(rng); });
      kkt.sub(k) = b;
      dense.block<NB, NB>(NB * (k + 1), NB * k) = b;
      dense.block<NB, NB>(NB * k, NB * (k + 1)) = b.transpose();
    }
  }
  // the primal block must stay positive definite for the inertia check: add the couplings' share
  for (int k = 0; k < blocks; ++k) {
    kkt.diag(k).topLeftCorner<NX, NX>() += Eigen::Matrix<double, NX, NX>::Identity();
    dense.block<NX, NX>(NB * k, NB * k) += Eigen::Matrix<double, NX, NX>::Identity();
  }
  ASSERT_TRUE(kkt.factorize(NX));
  Eigen::VectorXd rhs = Eigen::VectorXd::NullaryExpr(n, [&]() { return d(rng); });
  std::vector<BlockTridiagonalLdlt<NB>::Vec, Eigen::aligned_allocator<BlockTridiagonalLdlt<NB>::Vec>> x(blocks), y(blocks);
  for (int k = 0; k < blocks; ++k) x[k] = rhs.segment<NB>(NB * k);
  kkt.solve(x.data());
  const Eigen::VectorXd ref = dense.partialPivLu().solve(rhs);
  for (int k = 0; k < blocks; ++k) {
    for (int i = 0; i < NB; ++i) ASSERT_NEAR(x[k](i), ref(NB * k + i), 1e-8 * (1 + std::fabs(ref(NB * k + i))));
  }
  kkt.multiply(x.data(), y.data());
  for (int k = 0; k < blocks; ++k) EXPECT_LT((y[k] - rhs.segment<NB>(NB * k)).norm(), 1e-9);
  // a stage coupled to the previous one through its first 3 slots only: the same solve on 3-row couplings
  constexpr int kCoupled = 3;
  for (int k = 0; k + 1 < blocks; ++k) {
    kkt.sub(k).bottomRows<NB - kCoupled>().setZero();
    dense.block<NB - kCoupled, NB>(NB * (k + 1) + kCoupled, NB * k).setZero();
    dense.block<NB, NB - kCoupled>(NB * k, NB * (k + 1) + kCoupled).setZero();
  }
  kkt.setCoupledRows(kCoupled);
  ASSERT_TRUE(kkt.factorize(NX));
  for (int k = 0; k < blocks; ++k) x[k] = rhs.segment<NB>(NB * k);
  kkt.solve(x.data());
  const Eigen::VectorXd ref_coupled = dense.partialPivLu().solve(rhs);
  for (int k = 0; k < blocks; ++k) {
    for (int i = 0; i < NB; ++i) {
      ASSERT_NEAR(x[k](i), ref_coupled(NB * k + i), 1e-8 * (1 + std::fabs(ref_coupled(NB * k + i))));
    }
  }
  // the product on the coupled rows only, against the dense one
  {
    const Eigen::VectorXd dense_y = dense * ref_coupled;
    for (int k = 0; k < blocks; ++k) x[k] = ref_coupled.segment<NB>(NB * k);
    kkt.multiply(x.data(), y.data());
    for (int k = 0; k < blocks; ++k) EXPECT_LT((y[k] - dense_y.segment<NB>(NB * k)).norm(), 1e-9 * (1 + dense_y.norm()));
  }
  // an assembly into the lower triangles only, mirrored, is the same matrix: the same solve
  for (int k = 0; k < blocks; ++k) kkt.diag(k).triangularView<Eigen::StrictlyUpper>().setConstant(1e6);
  kkt.mirrorLower();
  for (int k = 0; k < blocks; ++k) EXPECT_TRUE((kkt.diag(k).array() == dense.block<NB, NB>(NB * k, NB * k).array()).all()) << k;
  // a wrong inertia is reported, not factorised
  kkt.diag(3)(0, 0) = -100;
  EXPECT_FALSE(kkt.factorize(NX));
}

// a random small tube program: convex quadratic refits around a trim-like guess, random boxes and speeds;
// `unreachable` asks for a final tilt angle the torque limit cannot reach in the length given
TubeProblem randomProblem(const AircraftParams& p, std::mt19937* rng, int n, bool unreachable, TubeSettings* ts) {
  std::uniform_real_distribution<double> u(0, 1);
  TubeProblem tp;
  const double mg = p.mass * p.gravity;
  const double v0 = 6 + 14 * u(*rng), acc = 2 * u(*rng);
  tp.delta.assign(n, 0.3 + 0.7 * u(*rng));
  tp.energy.resize(n + 1);
  tp.energy[0] = v0 * v0;
  for (int k = 0; k < n; ++k) tp.energy[k + 1] = tp.energy[k] + 2 * acc * tp.delta[k];
  tp.tau.assign(n, 1500 + 1000 * u(*rng));
  const double gref = (u(*rng) - 0.5) * 4 * kDeg;
  tp.gamma_ref.assign(n, gref);
  const double a0 = (5 + 40 * u(*rng)) * kDeg;
  tp.alpha_lo.resize(n);
  tp.alpha_hi.resize(n);
  tp.g.resize(n);
  tp.h.resize(n);
  for (int k = 0; k < n; ++k) {
    tp.alpha_lo[k] = a0 - (4 + 20 * u(*rng)) * kDeg;
    tp.alpha_hi[k] = a0 + (4 + 20 * u(*rng)) * kDeg;
    Quadratic g, h;
    g.a0 = h.a0 = a0;
    const double f0 = mg * (1 + 0.05 * (u(*rng) - 0.5)), f1 = mg * (0.5 + 2 * u(*rng));
    g.c2 = mg * 2 * u(*rng);
    h.c2 = mg * 2 * u(*rng);
    h.c0 = mg * u(*rng);
    g.c0 = f0 + h.c0;
    h.c1 = mg * (u(*rng) - 0.5);
    g.c1 = f1 + h.c1;
    tp.g[k] = g;
    tp.h[k] = h;
  }
  tp.gamma0 = gref + (u(*rng) - 0.5) * 2 * kDeg;
  tp.iw0 = a0 + tp.gamma0;
  tp.zeta0 = (u(*rng) - 0.5) * 0.01;
  tp.gamma_guess.assign(n + 1, tp.gamma0);
  tp.iw_guess.assign(n + 1, tp.iw0);
  tp.zeta_guess.assign(n + 1, 0.0);
  tp.torque_guess.assign(n, 0.0);
  ts->thrust_limit = u(*rng) < 0.5;
  ts->exact_tilt_step = u(*rng) < 0.5;
  ts->has_iw_final = unreachable || u(*rng) < 0.1;
  ts->iw_final = tp.iw0 + (unreachable ? (u(*rng) < 0.5 ? -1 : 1) * (10 + 20 * u(*rng)) : 0.02 * (u(*rng) - 0.5)) * kDeg;
  return tp;
}

TEST(StructuredIpm, MatchesIpoptOnGeneratedTubePrograms) {
  const AircraftParams p;
  std::mt19937 rng(2027);
  int solved = 0, infeasible = 0, other = 0, its_a = 0, its_b = 0, structured_inaccurate = 0;
  double time_a = 0, time_b = 0;
  // IPOPT takes ~0.25 s on an infeasible instance (restoration phase): keep those few and short
  const int instances = 200;
  for (int t = 0; t < instances; ++t) {
    const bool unreachable = t % 16 == 15;
    const int n = unreachable ? 4 + t % 3 : 4 + t % 17;
    TubeSettings ts;
    const TubeProblem tp = randomProblem(p, &rng, n, unreachable, &ts);
    TubeSettings ref = ts;
    ref.solver = TubeSolver::Ipopt;
    ref.tol = 1e-10;  // the reference: IPOPT converged tightly
    TubeSettings st = ts;
    st.solver = TubeSolver::Structured;
    st.structured_tol = 1e-10;  // both converged tightly: the comparison is of the optima
    const auto t0 = std::chrono::steady_clock::now();
    const TubeSolution a = solveTubeProgram(p, tp, ref);
    const auto t1 = std::chrono::steady_clock::now();
    const TubeSolution b = solveTubeProgram(p, tp, st);
    time_a += std::chrono::duration<double>(t1 - t0).count();
    time_b += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    if (std::getenv("IPM_DEBUG")) {
      std::printf("%d N=%d %s(%d) %.4f s, %s(%d) %.4f s\n", t, n, toString(a.status), a.iterations,
                  std::chrono::duration<double>(t1 - t0).count(), toString(b.status), b.iterations,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
    }
    
    SCOPED_TRACE("instance " + std::to_string(t) + ", N = " + std::to_string(n) + ", IPOPT: " + toString(a.status) +
                 " " + a.message + "; structured: " + toString(b.status) + " " + b.message);
    if (a.status == SolveStatus::Solved) {
      ++solved;
      its_a += a.iterations;
      its_b += b.iterations;
      ASSERT_TRUE(usable(b.status));
      structured_inaccurate += b.status == SolveStatus::Inaccurate;
      // 1e-6 relative, or 1e-9 of the scaled objective (where 1 is a 1-degree deviation along the whole path)
      // when the optimum is nearly zero
      double wsum = 0;
      for (int k = 0; k < n; ++k) wsum += tp.delta[k] / std::sqrt(tp.energy[k]);
      ASSERT_NEAR(b.objective, a.objective, 1e-6 * a.objective + 1e-9 * wsum * kDeg * kDeg);
      // the solved tube bounds are outer bounds, free where no theta row binds; the tube the planner reports
      // is the tight one propagated from i_w, unique with it
      std::vector<double> alo, ahi, blo, bhi;
      tightTube(p, tp, a.iw, &alo, &ahi);
      tightTube(p, tp, b.iw, &blo, &bhi);
      for (int k = 0; k <= n; ++k) {
        // i_w at the last two points is not unique: only the tube at the last point, outside the objective,
        // depends on them, so neither is compared, nor that last tube
        if (k == n) continue;
        if (k < n - 1) {
          ASSERT_NEAR(b.iw[k], a.iw[k], 1e-4 * kDeg) << "k = " << k;
        }
        ASSERT_NEAR(bhi[k], ahi[k], 1e-4 * kDeg) << "k = " << k;
        ASSERT_NEAR(blo[k], alo[k], 1e-4 * kDeg) << "k = " << k;
        ASSERT_NEAR(bhi[k] - blo[k], ahi[k] - alo[k], 1e-6 * kDeg) << "k = " << k;
      }
    } else if (a.status == SolveStatus::Infeasible) {
      ++infeasible;
      ASSERT_EQ(b.status, SolveStatus::Infeasible);
      EXPECT_NE(b.message.find("step k = "), std::string::npos);
    } else {
      ++other;
    }
  }
  // the generator must exercise both outcomes, and IPOPT must decide almost every instance
  EXPECT_GE(solved, instances / 3);
  EXPECT_GE(infeasible, instances / 20);
  EXPECT_LE(other, instances / 50);
  EXPECT_LE(structured_inaccurate, instances / 50);
  std::printf("generated tube programs: %d solved (IPOPT %d, structured %d iterations; %d only to the acceptable "
              "tolerance), %d infeasible, %d undecided by IPOPT; %.3f s in IPOPT, %.3f s structured\n", solved, its_a, its_b,
              structured_inaccurate, infeasible, other, time_a, time_b);
}

// the first two P2 solves of Algorithm 1 on every shipped scenario (coarse mesh, 100 uniform steps before
// grading), by the structured solver against IPOPT converged tightly; the second solve of each starts warm
// from that solver's own first solution, around the guess rolled out with IPOPT's torque
TEST(StructuredIpm, MatchesIpoptOnEveryShippedScenario) {
  const std::vector<std::string> files = shippedScenarioFiles();
  ASSERT_GE(files.size(), 8u);
  // scenarios that differ only outside P2 (gusts, evaluation) give the same programs: solved once
  std::vector<std::vector<double>> seen;
  int compared = 0;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    MeshedScenario ms;
    ASSERT_TRUE(meshScenario(loadScenario(file), 100, &ms)) << ms.res.diagnosis;
    const AircraftParams& p = ms.params;
    const PlannerSettings& s = ms.settings;
    const PlannerContext c = ms.context();
    const DcDecomposition* dc = ms.dc.get();
    const MeshedP1& m = ms.p1;
    PlanResult& res = ms.res;
    const Reference ref{m.ps.gamma, m.ps.gamma_rate};
    Guess guess;
    guess.energy = m.p1.energy;
    InitialGuess ig;
    ASSERT_TRUE(initialGuess(c, *dc, m.ps, m.p1.tau, ref, &guess, &ig, &res)) << res.diagnosis;
    TubeProblem tp = tubeProblem(c, m.ps, m.p1.tau, ref, ig.trim);
    TubeSetUpCache cache;
    TubeWarmStart warm_a, warm_b;
    for (int inner = 1; inner <= 2; ++inner) {
      SCOPED_TRACE("inner iteration " + std::to_string(inner));
      setUpTube(c, *dc, guess, &cache, &tp, &res);
      const int n = static_cast<int>(tp.delta.size());
      if (inner == 1) {
        // the program's fingerprint: its data and the tube settings that shape it
        std::vector<double> key = tp.energy;
        key.insert(key.end(), tp.tau.begin(), tp.tau.end());
        key.insert(key.end(), tp.gamma_ref.begin(), tp.gamma_ref.end());
        key.insert(key.end(), tp.alpha_lo.begin(), tp.alpha_lo.end());
        key.insert(key.end(), tp.alpha_hi.begin(), tp.alpha_hi.end());
        key.insert(key.end(), {tp.iw0, tp.zeta0, tp.gamma0, s.tube.alpha_e_max, double(s.tube.thrust_limit),
                               double(s.tube.exact_tilt_step), s.tube.refit_half_width, double(s.tube.has_iw_final),
                               s.tube.iw_final});
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) break;
        seen.push_back(key);
      }
      TubeSettings ta = s.tube, tb = s.tube;
      ta.solver = TubeSolver::Ipopt;
      ta.tol = 1e-12;  // the reference, converged more tightly than the comparison needs (1e-10 is not enough)
      tb.solver = TubeSolver::Structured;
      tb.structured_tol = 1e-10;
      const TubeSolution a = solveTubeProgram(p, tp, ta, &warm_a);
      const TubeSolution b = solveTubeProgram(p, tp, tb, &warm_b);
      ASSERT_EQ(a.status, SolveStatus::Solved) << a.message;
      ASSERT_EQ(b.status, SolveStatus::Solved) << b.message;
      ++compared;
      EXPECT_NEAR(b.objective, a.objective, 1e-6 * std::fabs(a.objective));
      std::vector<double> alo, ahi, blo, bhi;
      tightTube(p, tp, a.iw, &alo, &ahi);
      tightTube(p, tp, b.iw, &blo, &bhi);
      // as on the generated programs: i_w at the last two points and the last tube are outside the objective
      for (int k = 0; k < n; ++k) {
        if (k < n - 1) {
          ASSERT_NEAR(b.iw[k], a.iw[k], 1e-4 * kDeg) << "k = " << k;
        }
        ASSERT_NEAR(bhi[k], ahi[k], 1e-4 * kDeg) << "k = " << k;
        ASSERT_NEAR(blo[k], alo[k], 1e-4 * kDeg) << "k = " << k;
        ASSERT_NEAR(bhi[k] - blo[k], ahi[k] - alo[k], 1e-6 * kDeg) << "k = " << k;
      }
      rolloutGuess(c, m.ps, tp.tau, [&](size_t k, double, double) { return a.torque[k]; }, s.loop.update_energy,
                   &guess);
    }
  }
  // forward and backward, paper and practical: at least four distinct programs, two solves each
  std::printf("%d P2 solves compared\n", compared);
  EXPECT_GE(compared, 8);
}

// The structured solver's set-up travels with the warm start and is reused while the program's structure
// stays; only its bounds are re-read. A solve with the reused set-up must equal, to the last bit, one from
// a fresh set-up at the same warm point, and a program of another mesh must set the solver up again
TEST(StructuredIpm, AReusedSetUpSolvesAsAFreshOne) {
  const std::string file = std::string(TILTWING_SOURCE_DIR) + "/scenarios/paper_forward.yaml";
  MeshedScenario ms;
  ASSERT_TRUE(meshScenario(loadScenario(file), 100, &ms)) << ms.res.diagnosis;
  const PlannerContext c = ms.context();
  Guess guess;
  InitialGuess ig;
  TubeSetUpCache cache;
  TubeProblem tp;
  ASSERT_TRUE(meshedTubeProgram(&ms, &guess, &ig, &cache, &tp)) << ms.res.diagnosis;
  TubeSettings ts = ms.settings.tube;
  ts.solver = TubeSolver::Structured;
  TubeWarmStart chain;
  const TubeSolution first = solveTubeProgram(ms.params, tp, ts, &chain);
  ASSERT_EQ(first.status, SolveStatus::Solved) << first.message;
  ASSERT_TRUE(chain.structured);
  const StructuredTubeSetUp* kept = chain.structured.get();
  // the next inner iteration: new refits and alpha bounds on the same mesh
  rolloutGuess(c, ms.p1.ps, tp.tau, [&](size_t k, double, double) { return first.torque[k]; },
               ms.settings.loop.update_energy, &guess);
  setUpTube(c, *ms.dc, guess, &cache, &tp, &ms.res);
  // and bounds that move (within an outer iteration the alpha bounds stay; a receding horizon moves them)
  for (size_t k = 1; k < tp.alpha_hi.size(); ++k) tp.alpha_hi[k] = std::max(tp.alpha_lo[k] + 0.2 * kDeg, tp.alpha_hi[k] - 2 * kDeg);
  TubeWarmStart fresh = chain;
  fresh.structured.reset();
  const TubeSolution reused = solveTubeProgram(ms.params, tp, ts, &chain);
  const TubeSolution again = solveTubeProgram(ms.params, tp, ts, &fresh);
  ASSERT_EQ(reused.status, SolveStatus::Solved) << reused.message;
  EXPECT_EQ(chain.structured.get(), kept);
  EXPECT_GT(reused.iterations, 0);
  EXPECT_EQ(reused.iterations, again.iterations);
  EXPECT_EQ(reused.objective, again.objective);
  EXPECT_EQ(reused.iw, again.iw);
  EXPECT_EQ(reused.torque, again.torque);
  // another mesh through the same chain: its warm point does not fit, so a cold solve on a new set-up
  MeshedScenario other;
  ASSERT_TRUE(meshScenario(loadScenario(file), 80, &other)) << other.res.diagnosis;
  Guess og;
  InitialGuess oig;
  TubeSetUpCache ocache;
  TubeProblem otp;
  ASSERT_TRUE(meshedTubeProgram(&other, &og, &oig, &ocache, &otp)) << other.res.diagnosis;
  ASSERT_NE(otp.delta.size(), tp.delta.size());
  TubeWarmStart none;
  const TubeSolution cold = solveTubeProgram(other.params, otp, ts, &none);
  const TubeSolution through = solveTubeProgram(other.params, otp, ts, &chain);
  ASSERT_EQ(cold.status, SolveStatus::Solved) << cold.message;
  EXPECT_EQ(through.iterations, cold.iterations);
  EXPECT_EQ(through.objective, cold.objective);
  EXPECT_EQ(through.iw, cold.iw);
}

// P1 of every shipped scenario (its own w_t, on the graded mesh Algorithm 1 builds from 200 uniform steps)
// by the structured solver against IPOPT converged more tightly: the optimum and the speed profile
TEST(StructuredIpm, P1MatchesIpoptOnEveryShippedScenario) {
  const std::vector<std::string> files = shippedScenarioFiles();
  ASSERT_GE(files.size(), 8u);
  double worst_obj = 0, worst_v = 0;
  int compared = 0, its_a = 0, its_b = 0;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    MeshedScenario ms;
    ASSERT_TRUE(meshScenario(loadScenario(file), 200, &ms)) << ms.res.diagnosis;
    const AircraftParams& p = ms.params;
    const Scenario& sc = ms.scenario;
    const MeshedP1& m = ms.p1;
    PlannerSettings sa = ms.settings, sb = ms.settings;
    sa.p1.solver = SpeedProfileSettings::Solver::Ipopt;
    sa.p1.tol = 1e-12;  // the reference, converged more tightly than the comparison
    sb.p1.solver = SpeedProfileSettings::Solver::Structured;
    sb.p1.tol = 1e-10;
    const Reference ref{m.ps.gamma, m.ps.gamma_rate};
    const SpeedProfileResult a = solveP1({p, sc.boundary, sa, {}}, m.ps, ref);
    const SpeedProfileResult b = solveP1({p, sc.boundary, sb, {}}, m.ps, ref);
    ASSERT_EQ(a.status, SolveStatus::Solved) << a.message;
    ASSERT_EQ(b.status, SolveStatus::Solved) << b.message;
    EXPECT_EQ(b.solver, "structured");
    ASSERT_EQ(a.energy.size(), b.energy.size());
    ++compared;
    its_a += a.iterations;
    its_b += b.iterations;
    const double dobj = std::fabs(b.objective - a.objective) / std::fabs(a.objective);
    worst_obj = std::max(worst_obj, dobj);
    EXPECT_LE(dobj, 1e-6) << "objective " << b.objective << " vs IPOPT " << a.objective;
    for (size_t k = 0; k < a.energy.size(); ++k) {
      const double va = std::sqrt(a.energy[k]), vb = std::sqrt(b.energy[k]);
      const double dv = std::fabs(vb - va) / va;
      worst_v = std::max(worst_v, dv);
      ASSERT_LE(dv, 1e-6) << "V_k at k = " << k << ": " << vb << " vs IPOPT " << va;
    }
  }
  std::printf("%d P1 programs: worst relative difference to IPOPT %.2e (objective), %.2e (V_k); %d IPOPT, %d "
              "structured iterations\n", compared, worst_obj, worst_v, its_a, its_b);
  EXPECT_EQ(compared, static_cast<int>(files.size()));
}

// on the shipped scenarios the acceleration and thrust limits pin most of P1's profile (a break that
// triples w_t inside the structured solver went unseen there); here, on paths long enough for the cost to
// choose a cruise speed (level and hilly, 0.5 -> 40 m/s over 500-1200 m; w_t = 0.005 cruises near 21 m/s,
// 0.02 near 33 m/s, 0.05 wants more than V_bar), it is the objective that decides
TEST(StructuredIpm, P1MatchesIpoptWhereTheCostShapesTheProfile) {
  const AircraftParams p;
  double worst_obj = 0, worst_v = 0;
  for (double length : {500.0, 1200.0}) {
    for (double hill : {0.0, 0.08}) {
      for (double wt : {0.005, 0.02, 0.05}) {
        SCOPED_TRACE("length " + std::to_string(length) + " hill " + std::to_string(hill) + " w_t " + std::to_string(wt));
        const int n = 200;
        SpeedProfileProblem prob;
        prob.delta.assign(n, length / n);
        for (int k = 0; k < n; ++k) {
          const double w = 2 * M_PI / length, s = (k + 0.5) * length / n;
          prob.gamma.push_back(hill * std::sin(w * s));
          prob.gamma_rate.push_back(hill * w * std::cos(w * s));
        }
        prob.e0 = 0.25;
        prob.ef = 1600;
        SpeedProfileSettings sa, sb;
        sa.time_weight = sb.time_weight = wt;
        sa.solver = SpeedProfileSettings::Solver::Ipopt;
        sa.tol = 1e-12;
        sb.solver = SpeedProfileSettings::Solver::Structured;
        sb.tol = 1e-10;
        const SpeedProfileResult a = solveSpeedProfile(p, prob, sa);
        const SpeedProfileResult b = solveSpeedProfile(p, prob, sb);
        ASSERT_EQ(a.status, SolveStatus::Solved) << a.message;
        ASSERT_EQ(b.status, SolveStatus::Solved) << b.message;
        const double dobj = std::fabs(b.objective - a.objective) / std::fabs(a.objective);
        worst_obj = std::max(worst_obj, dobj);
        EXPECT_LE(dobj, 1e-6) << "objective " << b.objective << " vs IPOPT " << a.objective;
        for (int k = 0; k <= n; ++k) {
          const double va = std::sqrt(a.energy[k]), vb = std::sqrt(b.energy[k]);
          const double dv = std::fabs(vb - va) / va;
          worst_v = std::max(worst_v, dv);
          ASSERT_LE(dv, 1e-6) << "V_k at k = " << k << ": " << vb << " vs IPOPT " << va;
        }
      }
    }
  }
  std::printf("12 generated P1 programs: worst relative difference to IPOPT %.2e (objective), %.2e (V_k)\n", worst_obj,
              worst_v);
}

// a short level path on which 40 m/s cannot be reached from hover under a_hi: both solvers say infeasible,
// through solveSpeedProfile (its checks) and, for the structured solver, from its own iterations
TEST(StructuredIpm, P1InfeasibleIsReportedByBothSolvers) {
  const AircraftParams p;
  SpeedProfileProblem prob;
  const int n = 40;
  prob.delta.assign(n, 2.0);  // 80 m; 0.5 -> 40 m/s at a_hi = 2.94 m/s^2 needs 272 m
  prob.gamma.assign(n, 0.0);
  prob.gamma_rate.assign(n, 0.0);
  prob.e0 = 0.25;
  prob.ef = 1600;
  for (auto solver : {SpeedProfileSettings::Solver::Ipopt, SpeedProfileSettings::Solver::Structured}) {
    SpeedProfileSettings s;
    s.solver = solver;
    const SpeedProfileResult r = solveSpeedProfile(p, prob, s);
    EXPECT_EQ(r.status, SolveStatus::Infeasible) << r.solver << ": " << r.message;
  }
  // the backends alone, without the exact checks in front of them
  SpeedProfileSettings s;
  const p1::Data data = p1::buildData(p, prob, s);
  ASSERT_FALSE(p1::reachabilityDiagnosis(data).empty());
  SpeedProfileResult a, b;
  p1::solveIpopt(data, s, &a);
  p1::solveStructured(data, s, &b);
  EXPECT_EQ(a.status, SolveStatus::Infeasible) << a.message;
  EXPECT_EQ(b.status, SolveStatus::Infeasible) << b.message;
  std::printf("infeasible P1: IPOPT %d iterations (%s), structured %d (%s)\n", a.iterations, a.message.c_str(),
              b.iterations, b.message.c_str());
}

// A chain x_{k+1} = x_k + h_k t with one global variable t in every row, and a bilinear cost coupling t
// to each x_k: min sum q_k (x_k - a_k)^2 / 2 + c_k x_k t + q_t (t - b)^2 / 2, optionally t <= t_max.
class GlobalChainProgram : public StageProgram {
 public:
  GlobalChainProgram(int stages, unsigned seed) : K_(stages) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < K_; ++k) {
      q_.push_back(1.5 + u(rng));
      a_.push_back(3 * u(rng));
      c_.push_back(0.1 * u(rng));
      h_.push_back(0.5 + 0.4 * u(rng));
    }
    qt_ = 2 + 0.5 * u(rng);
    b_ = 2 * u(rng);
  }
  int numVars() override { return K_ + 1; }
  int numRows() override { return K_ - 1; }
  int numStages() override { return K_; }
  int varStage(int i) override { return i < K_ ? i : -1; }
  int varSlot(int) override { return 0; }
  int rowStage(int r) override { return r; }
  bool bounds(double* xl, double* xu, double* gl, double* gu) override {
    for (int i = 0; i <= K_; ++i) xl[i] = -1e20, xu[i] = 1e20;
    xu[K_] = t_max_;
    for (int r = 0; r + 1 < K_; ++r) gl[r] = gu[r] = 0;
    return true;
  }
  bool startingPoint(double* x) override {
    std::fill(x, x + K_ + 1, 0.0);
    x[K_] = std::min(0.0, t_max_ - 1);
    return true;
  }
  bool objective(const double* x, double* f) override {
    double v = 0.5 * qt_ * (x[K_] - b_) * (x[K_] - b_);
    for (int k = 0; k < K_; ++k) v += 0.5 * q_[k] * (x[k] - a_[k]) * (x[k] - a_[k]) + c_[k] * x[k] * x[K_];
    *f = v;
    return true;
  }
  bool gradient(const double* x, double* g) override {
    g[K_] = qt_ * (x[K_] - b_);
    for (int k = 0; k < K_; ++k) {
      g[k] = q_[k] * (x[k] - a_[k]) + c_[k] * x[K_];
      g[K_] += c_[k] * x[k];
    }
    return true;
  }
  bool rows(const double* x, double* g) override {
    for (int r = 0; r + 1 < K_; ++r) g[r] = x[r + 1] - x[r] - h_[r] * x[K_];
    return true;
  }
  int jacobianNonzeros() override { return 3 * (K_ - 1); }
  bool jacobianStructure(int* row, int* col) override {
    for (int r = 0; r + 1 < K_; ++r) {
      row[3 * r] = row[3 * r + 1] = row[3 * r + 2] = r;
      col[3 * r] = r, col[3 * r + 1] = r + 1, col[3 * r + 2] = K_;
    }
    return true;
  }
  bool jacobianValues(const double*, double* v) override {
    for (int r = 0; r + 1 < K_; ++r) v[3 * r] = -1, v[3 * r + 1] = 1, v[3 * r + 2] = -h_[r];
    return true;
  }
  int hessianNonzeros() override { return 2 * K_ + 1; }
  bool hessianStructure(int* row, int* col) override {
    for (int k = 0; k < K_; ++k) {
      row[2 * k] = col[2 * k] = k;
      row[2 * k + 1] = K_, col[2 * k + 1] = k;
    }
    row[2 * K_] = col[2 * K_] = K_;
    return true;
  }
  bool hessianValues(const double*, double of, const double*, double* v) override {
    for (int k = 0; k < K_; ++k) v[2 * k] = of * q_[k], v[2 * k + 1] = of * c_[k];
    v[2 * K_] = of * qt_;
    return true;
  }

  /// The optimum by a dense KKT solve, with t fixed at `t_fix` if given.
  Eigen::VectorXd denseOptimum(const double* t_fix) const {
    const int n = K_ + 1, m = K_ - 1 + (t_fix ? 1 : 0);
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
    for (int k = 0; k < K_; ++k) {
      kkt(k, k) = q_[k];
      kkt(k, K_) = kkt(K_, k) = c_[k];
      rhs(k) = q_[k] * a_[k];
    }
    kkt(K_, K_) = qt_;
    rhs(K_) = qt_ * b_;
    for (int r = 0; r + 1 < K_; ++r) {
      kkt(n + r, r) = kkt(r, n + r) = -1;
      kkt(n + r, r + 1) = kkt(r + 1, n + r) = 1;
      kkt(n + r, K_) = kkt(K_, n + r) = -h_[r];
    }
    if (t_fix) {
      kkt(n + m - 1, K_) = kkt(K_, n + m - 1) = 1;
      rhs(n + m - 1) = *t_fix;
    }
    return kkt.fullPivLu().solve(rhs).head(n);
  }
  void setTMax(double t) { t_max_ = t; }

 private:
  int K_;
  std::vector<double> q_, a_, c_, h_;
  double qt_ = 2, b_ = 0, t_max_ = 1e20;
};

// A global variable borders the block-tridiagonal KKT matrix: the optimum against a dense KKT solve, with
// the global free (by both modes) and with its bound active
TEST(StructuredIpm, GlobalVariableMatchesADenseSolve) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    GlobalChainProgram prog(30 + 7 * seed, seed);
    const Eigen::VectorXd free = prog.denseOptimum(nullptr);
    StructuredIpm<2, 1> ipm;
    std::string err;
    ASSERT_TRUE(ipm.setup(prog, &err)) << err;
    IpmPoint pt;
    StructuredIpmResult r = ipm.solve(prog, &pt, false);
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    for (int i = 0; i < free.size(); ++i) EXPECT_NEAR(pt.x[i], free(i), 1e-7) << i;
    // the nonconvex mode (monotone barrier, inertia correction) finds the same optimum of this convex program
    StructuredIpmSettings nc;
    nc.nonconvex = true;
    StructuredIpm<2, 1> ipm_nc(nc);
    ASSERT_TRUE(ipm_nc.setup(prog, &err)) << err;
    IpmPoint pt_nc;
    r = ipm_nc.solve(prog, &pt_nc, false);
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    for (int i = 0; i < free.size(); ++i) EXPECT_NEAR(pt_nc.x[i], free(i), 1e-7) << i;
    // the bound on t active half a unit below the free optimum
    const double t_max = free(free.size() - 1) - 0.5;
    prog.setTMax(t_max);
    const Eigen::VectorXd bound = prog.denseOptimum(&t_max);
    StructuredIpm<2, 1> ipm2;
    ASSERT_TRUE(ipm2.setup(prog, &err)) << err;
    r = ipm2.solve(prog, &pt, false);
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    for (int i = 0; i < bound.size(); ++i) EXPECT_NEAR(pt.x[i], bound(i), 1e-7) << i;
    EXPECT_GT(pt.z_upper.back(), 1e-3);  // the bound holds the optimum: its multiplier is positive
  }
}

// A dense convex QP handed over as a stage program: min z^T H z / 2 - h^T z s.t. A z = 0 (row r in stage r)
// and g^T z <= cap (in the last stage); z = (x_0 .. x_{K-1}, t, u) with two globals t and u that appear
// in every row, in the cost's border and corner, and in the inequality row.
class DenseStageQp : public StageProgram {
 public:
  DenseStageQp(int stages, unsigned seed) : K_(stages), n_(stages + 2) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    H_ = Eigen::MatrixXd::Zero(n_, n_);
    for (int k = 0; k < K_; ++k) {
      H_(k, k) = 1.5 + u(rng);
      H_(K_, k) = H_(k, K_) = 0.1 * u(rng);
      H_(K_ + 1, k) = H_(k, K_ + 1) = 0.1 * u(rng);
    }
    H_(K_, K_) = 3 + u(rng);
    H_(K_ + 1, K_ + 1) = 3 + u(rng);
    H_(K_, K_ + 1) = H_(K_ + 1, K_) = 0.5 * u(rng);
    h_ = Eigen::VectorXd::NullaryExpr(n_, [&]() { return 3 * u(rng); });
    A_ = Eigen::MatrixXd::Zero(K_ - 1, n_);
    for (int r = 0; r + 1 < K_; ++r) {
      A_(r, r) = -1, A_(r, r + 1) = 1, A_(r, K_) = -(0.5 + 0.4 * u(rng)), A_(r, K_ + 1) = 0.3 * u(rng);
    }
    g_ = Eigen::VectorXd::Zero(n_);
    g_(K_ - 1) = 1, g_(K_ + 1) = 1, g_(K_) = 0.5;
  }
  int numVars() override { return n_; }
  int numRows() override { return K_; }
  int numStages() override { return K_; }
  int varStage(int i) override { return i < K_ ? i : -1; }
  int varSlot(int i) override { return i < K_ ? 0 : i - K_; }
  int rowStage(int r) override { return std::min(r, K_ - 1); }
  bool bounds(double* xl, double* xu, double* gl, double* gu) override {
    for (int i = 0; i < n_; ++i) xl[i] = -1e20, xu[i] = 1e20;
    for (int r = 0; r + 1 < K_; ++r) gl[r] = gu[r] = 0;
    gl[K_ - 1] = -1e20, gu[K_ - 1] = cap_;
    return true;
  }
  bool startingPoint(double* x) override {
    std::fill(x, x + n_, 0.0);
    return true;
  }
  bool objective(const double* x, double* f) override {
    const Eigen::Map<const Eigen::VectorXd> z(x, n_);
    *f = 0.5 * z.dot(H_ * z) - h_.dot(z);
    return true;
  }
  bool gradient(const double* x, double* g) override {
    Eigen::Map<Eigen::VectorXd>(g, n_) = H_ * Eigen::Map<const Eigen::VectorXd>(x, n_) - h_;
    return true;
  }
  bool rows(const double* x, double* g) override {
    const Eigen::Map<const Eigen::VectorXd> z(x, n_);
    Eigen::Map<Eigen::VectorXd>(g, K_ - 1) = A_ * z;
    g[K_ - 1] = g_.dot(z);
    return true;
  }
  int jacobianNonzeros() override { return static_cast<int>(jac().size()); }
  bool jacobianStructure(int* row, int* col) override {
    const auto e = jac();
    for (size_t i = 0; i < e.size(); ++i) row[i] = e[i].first, col[i] = e[i].second;
    return true;
  }
  bool jacobianValues(const double*, double* v) override {
    const auto e = jac();
    for (size_t i = 0; i < e.size(); ++i) v[i] = e[i].first < K_ - 1 ? A_(e[i].first, e[i].second) : g_(e[i].second);
    return true;
  }
  int hessianNonzeros() override { return static_cast<int>(hess().size()); }
  bool hessianStructure(int* row, int* col) override {
    const auto e = hess();
    for (size_t i = 0; i < e.size(); ++i) row[i] = e[i].first, col[i] = e[i].second;
    return true;
  }
  bool hessianValues(const double*, double of, const double*, double* v) override {
    const auto e = hess();
    for (size_t i = 0; i < e.size(); ++i) v[i] = of * H_(e[i].first, e[i].second);
    return true;
  }
  /// The optimum by a dense KKT solve, with the inequality row as an equality if `active`.
  Eigen::VectorXd denseOptimum(bool active) const {
    const int m = K_ - 1 + (active ? 1 : 0);
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n_ + m, n_ + m);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_ + m);
    kkt.topLeftCorner(n_, n_) = H_;
    kkt.block(n_, 0, K_ - 1, n_) = A_;
    kkt.block(0, n_, n_, K_ - 1) = A_.transpose();
    rhs.head(n_) = h_;
    if (active) {
      kkt.block(n_ + m - 1, 0, 1, n_) = g_.transpose();
      kkt.block(0, n_ + m - 1, n_, 1) = g_;
      rhs(n_ + m - 1) = cap_;
    }
    return kkt.fullPivLu().solve(rhs).head(n_);
  }
  double rowValue(const Eigen::VectorXd& z) const { return g_.dot(z); }
  void setCap(double c) { cap_ = c; }

 private:
  std::vector<std::pair<int, int>> jac() const {
    std::vector<std::pair<int, int>> e;
    for (int r = 0; r + 1 < K_; ++r)
      for (int c = 0; c < n_; ++c)
        if (A_(r, c) != 0) e.emplace_back(r, c);
    for (int c = 0; c < n_; ++c)
      if (g_(c) != 0) e.emplace_back(K_ - 1, c);
    return e;
  }
  std::vector<std::pair<int, int>> hess() const {
    std::vector<std::pair<int, int>> e;
    for (int a = 0; a < n_; ++a)
      for (int b = 0; b <= a; ++b)
        if (H_(a, b) != 0) e.emplace_back(a, b);
    return e;
  }
  int K_, n_;
  Eigen::MatrixXd H_, A_;
  Eigen::VectorXd h_, g_;
  double cap_ = 1e20;
};

// Two globals, coupled to each other in the Hessian's corner and both in an inequality row: against a
// dense KKT solve with the row inactive, then active, in both modes
TEST(StructuredIpm, TwoGlobalsInTheCornerAndAnInequalityRowMatchADenseSolve) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    for (bool nonconvex : {false, true}) {
      SCOPED_TRACE(std::to_string(seed) + (nonconvex ? " nonconvex" : " convex"));
      DenseStageQp prog(20 + 5 * seed, seed);
      const Eigen::VectorXd free = prog.denseOptimum(false);
      StructuredIpmSettings st;
      st.nonconvex = nonconvex;
      for (int pass = 0; pass < 2; ++pass) {
        // pass 1: the row's cap one unit below its value at the free optimum, so it must bind
        const double cap = pass == 0 ? prog.rowValue(free) + 1 : prog.rowValue(free) - 1;
        prog.setCap(cap);
        const Eigen::VectorXd want = prog.denseOptimum(pass == 1);
        StructuredIpm<2, 1> ipm(st);
        std::string err;
        ASSERT_TRUE(ipm.setup(prog, &err)) << err;
        IpmPoint pt;
        const StructuredIpmResult r = ipm.solve(prog, &pt, false);
        ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
        for (int i = 0; i < want.size(); ++i) EXPECT_NEAR(pt.x[i], want(i), 1e-7) << "pass " << pass << " var " << i;
        if (pass == 1) {
          EXPECT_NEAR(prog.rowValue(Eigen::Map<const Eigen::VectorXd>(pt.x.data(), want.size())), cap, 1e-7);
        }
      }
    }
  }
}

// The first P2 program of Algorithm 1 on a shipped scenario at 100 uniform steps, with the guess and the
// set-up cache that the next inner iteration continues from
struct FirstTubeProgram {
  MeshedScenario ms;
  Guess guess;
  InitialGuess ig;
  TubeProblem tp;
  TubeSetUpCache cache;
};
void firstTubeProgram(const char* name, FirstTubeProgram* f) {
  ASSERT_TRUE(meshScenario(loadScenario(std::string(TILTWING_SOURCE_DIR) + "/scenarios/" + name), 100, &f->ms))
      << f->ms.res.diagnosis;
  const PlannerContext c = f->ms.context();
  ASSERT_TRUE(meshedInitialGuess(&f->ms, &f->guess, &f->ig)) << f->ms.res.diagnosis;
  f->tp = tubeProblem(c, f->ms.p1.ps, f->ms.p1.p1.tau, meshedReference(f->ms), f->ig.trim);
  f->cache = tubeSetUpCache(f->ig, f->tp.delta.size());
  setUpTube(c, *f->ms.dc, f->guess, &f->cache, &f->tp, &f->ms.res);
}

// the slack reset moves only auxiliary slacks: on the first P2 program of the practical and the paper's
// forward transition (100 uniform steps) the optimum is the same with and without it, in fewer iterations
TEST(StructuredIpm, SlackResetKeepsTheOptimumInFewerIterations) {
  for (const char* name : {"forward.yaml", "paper_forward.yaml"}) {
    SCOPED_TRACE(name);
    FirstTubeProgram f;
    ASSERT_NO_FATAL_FAILURE(firstTubeProgram(name, &f));
    MeshedScenario& ms = f.ms;
    const TubeProblem& tp = f.tp;
    Ipopt::SmartPtr<TubeNlp> nlp = new TubeNlp(ms.params, tp, ms.settings.tube, nullptr);
    TnlpStageProgram prog = tubeStageProgram(*nlp);
    StructuredIpmResult out[2];
    IpmPoint pt[2];
    for (int reset = 0; reset < 2; ++reset) {
      StructuredIpmSettings st;
      st.tol = 1e-10;
      st.slack_reset = reset == 0 ? 0.9 : 0.0;
      StructuredIpm<TubeNlp::kVarsPerStep, 2> ipm(st);
      std::string err;
      ASSERT_TRUE(ipm.setup(prog, &err)) << err;
      out[reset] = ipm.solve(prog, &pt[reset], false);
      ASSERT_EQ(out[reset].status, SolveStatus::Solved) << out[reset].message;
    }
    EXPECT_NEAR(out[0].objective, out[1].objective, 1e-8 * std::fabs(out[1].objective));
    for (int k = 0; k + 1 < static_cast<int>(tp.delta.size()); ++k) {
      EXPECT_NEAR(pt[0].x[TubeNlp::kVarsPerStep * k], pt[1].x[TubeNlp::kVarsPerStep * k], 1e-5 * kDeg) << "i_w, k = " << k;
    }
    EXPECT_LT(out[0].iterations, out[1].iterations);
    std::printf("%s: %d iterations with the slack reset, %d without\n", name, out[0].iterations, out[1].iterations);
  }
}

// The warm start's floor on the multipliers of inactive bounds and rows (warm_mu_inactive) changes only
// the path to the optimum: the second inner program of Algorithm 1, warm from the first one's point, solved
// with the floor and without, must reach the same optimum. Its iterations are only printed: at 100 steps
// the floor saves none (26 / 25, 18 / 19, 32 / 32 with / without); what it saves at N = 1000 and 8000 is
// measured by the benchmarks
TEST(StructuredIpm, InactiveFloorKeepsTheWarmOptimum) {
  for (const char* name : {"forward.yaml", "paper_forward.yaml", "backward.yaml"}) {
    SCOPED_TRACE(name);
    FirstTubeProgram f;
    ASSERT_NO_FATAL_FAILURE(firstTubeProgram(name, &f));
    MeshedScenario& ms = f.ms;
    TubeProblem& tp = f.tp;
    const PlannerContext c = ms.context();
    // the first program, cold; its torque rolled out into the next guess, as Algorithm 1 does
    IpmPoint first;
    {
      Ipopt::SmartPtr<TubeNlp> nlp = new TubeNlp(ms.params, tp, ms.settings.tube, nullptr);
      TnlpStageProgram prog = tubeStageProgram(*nlp);
      StructuredIpmSettings st;
      st.tol = 1e-10;
      StructuredIpm<TubeNlp::kVarsPerStep, 2> ipm(st);
      std::string err;
      ASSERT_TRUE(ipm.setup(prog, &err)) << err;
      ASSERT_EQ(ipm.solve(prog, &first, false).status, SolveStatus::Solved);
    }
    TubeSettings ts = ms.settings.tube;
    ts.solver = TubeSolver::Ipopt;
    ts.tol = 1e-12;
    TubeWarmStart none;
    const TubeSolution a = solveTubeProgram(ms.params, tp, ts, &none);
    ASSERT_EQ(a.status, SolveStatus::Solved) << a.message;
    rolloutGuess(c, ms.p1.ps, tp.tau, [&](size_t k, double, double) { return a.torque[k]; },
                 ms.settings.loop.update_energy, &f.guess);
    setUpTube(c, *ms.dc, f.guess, &f.cache, &tp, &ms.res);
    Ipopt::SmartPtr<TubeNlp> nlp = new TubeNlp(ms.params, tp, ms.settings.tube, nullptr);
    TnlpStageProgram prog = tubeStageProgram(*nlp);
    StructuredIpmResult out[2];
    IpmPoint pt[2] = {first, first};
    for (int floor = 0; floor < 2; ++floor) {
      StructuredIpmSettings st;
      st.tol = 1e-10;
      if (floor == 1) st.warm_mu_inactive = 0;
      StructuredIpm<TubeNlp::kVarsPerStep, 2> ipm(st);
      std::string err;
      ASSERT_TRUE(ipm.setup(prog, &err)) << err;
      out[floor] = ipm.solve(prog, &pt[floor], true);
      ASSERT_EQ(out[floor].status, SolveStatus::Solved) << out[floor].message;
    }
    EXPECT_NEAR(out[0].objective, out[1].objective, 1e-8 * std::fabs(out[1].objective));
    for (int k = 0; k + 1 < static_cast<int>(tp.delta.size()); ++k) {
      EXPECT_NEAR(pt[0].x[TubeNlp::kVarsPerStep * k], pt[1].x[TubeNlp::kVarsPerStep * k], 1e-5 * kDeg) << "i_w, k = " << k;
    }
    std::printf("%s: warm solve in %d iterations with the floor, %d without\n", name, out[0].iterations,
                out[1].iterations);
  }
}

// The refinement's nonconvex collocation program by the structured interior point (nonconvex mode, t_f
// global) against IPOPT, from the same start, on the shipped refined scenarios at a coarse mesh; both at
// tol 1e-12 (at 1e-10 gamma differed by 1.0e-4 deg where it leaves its bound at 1.4 m/s: accuracy, not
// another optimum)
TEST(StructuredIpm, RefinementMatchesIpoptOnTheRefinedScenarios) {
  for (const char* name : {"forward.yaml", "backward.yaml"}) {
    SCOPED_TRACE(name);
    const Scenario sc = loadScenario(std::string(TILTWING_SOURCE_DIR) + "/scenarios/" + name);
    const AircraftParams p = loadAircraftParams(sc.aircraft);
    const Path path(sc.path);
    PlannerSettings s = sc.planner;
    s.mesh.steps = 200;
    s.mesh.step_m = 0;
    ASSERT_TRUE(s.refine.enabled);
    s.refine.enabled = false;  // Algorithm 1's plan: the start of both
    const PlanResult a1 = planTransition(p, path, sc.boundary, s);
    ASSERT_TRUE(usable(a1.status)) << a1.diagnosis;
    RefineLimits lim;
    lim.alpha_e_max = s.tube.alpha_e_max;
    lim.v_min = s.p1.v_min;
    lim.time_weight = s.p1.time_weight;
    RefineSettings ra = s.refine, rb = s.refine;
    ra.enabled = rb.enabled = true;
    ra.structured = false;
    ra.tol = 1e-12;
    rb.structured = true;
    rb.tol = 1e-12;
    const RefineResult a = refineTrajectory(p, path, sc.boundary, lim, ra, a1.plan);
    const RefineResult b = refineTrajectory(p, path, sc.boundary, lim, rb, a1.plan);
    ASSERT_EQ(a.status, SolveStatus::Solved) << a.diagnosis;
    ASSERT_EQ(b.status, SolveStatus::Solved) << b.diagnosis;
    EXPECT_NEAR(b.cost, a.cost, 1e-7 * a.cost);
    EXPECT_NEAR(b.duration, a.duration, 1e-6 * a.duration);
    ASSERT_EQ(a.plan.size(), b.plan.size());
    double dv = 0, dg = 0, di = 0, dalt = 0, dT = 0, dM = 0;
    for (size_t k = 0; k < a.plan.size(); ++k) {
      dv = std::max(dv, std::fabs(a.plan.v[k] - b.plan.v[k]));
      dg = std::max(dg, std::fabs(a.plan.gamma[k] - b.plan.gamma[k]));
      di = std::max(di, std::fabs(a.plan.iw[k] - b.plan.iw[k]));
      dalt = std::max(dalt, std::fabs(a.plan.alt[k] - b.plan.alt[k]));
      dT = std::max(dT, std::fabs(a.plan.thrust[k] - b.plan.thrust[k]));
      dM = std::max(dM, std::fabs(a.plan.torque[k] - b.plan.torque[k]));
    }
    std::printf("%s: IPOPT %d its, structured %d its; cost %.10f vs %.10f; max diff V %.2e m/s, gamma %.2e deg, "
                "i_w %.2e deg, alt %.2e m, T %.2e N, M %.2e N m\n",
                name, a.iterations, b.iterations, a.cost, b.cost, dv, dg / kDeg, di / kDeg, dalt, dT, dM);
    EXPECT_LT(dv, 1e-4);
    EXPECT_LT(dg, 1e-4 * kDeg);
    EXPECT_LT(di, 1e-4 * kDeg);
    EXPECT_LT(dalt, 1e-4);
    EXPECT_LT(dT, 1e-5 * p.thrust_max);
    EXPECT_LT(dM, 1e-3);
    EXPECT_LT(b.residuals.accel_rms_g, 1e-6);
    EXPECT_LT(b.residuals.normal_rms_g, 1e-6);
    EXPECT_LT(b.residuals.torque_rms, 1e-6);
  }
}

}  // namespace
}  // namespace tiltwing
