// Algorithm 1 step by step on a small forward start (0.5 -> 3 m/s on a 15 m level path, 30 steps):
// each step of planner_steps.h alone, then the chain, against its own definition.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eval/scenario.h"
#include "planner/aerodynamics.h"
#include "planner/bisect.h"
#include "planner/initial_guess.h"
#include "planner/planner_steps.h"
#include "tests/support/meshed_scenario.h"

namespace tiltwing {
namespace {

constexpr double kRad = M_PI / 180;

struct SmallCase {
  AircraftParams p;
  BoundaryConditions bc;
  PlannerSettings s;
  PathSpec spec;
  SmallCase() {
    bc.v0 = 0.5;
    bc.vf = 3;
    spec.length_m = 15;
    s.mesh.steps = 30;
    s.p1.time_weight = 0.05;
  }
  PlannerContext context() const { return {p, bc, s, {}}; }
};

// a short acceleration at cruise speed, where the wing carries the weight: 30 -> 33 m/s on 60 m, 30 steps
SmallCase cruiseCase() {
  SmallCase c;
  c.bc.v0 = 30;
  c.bc.vf = 33;
  c.bc.iw0 = 7 * kRad;
  c.spec.length_m = 60;
  return c;
}

TEST(Bisect, FindsARootAndKeepsTheSides) {
  const Bracket b = bisect(0, 2, 60, [](double x) { return x * x < 2; });
  EXPECT_NEAR(b.mid(), std::sqrt(2.0), 1e-12);
  EXPECT_LT(b.a * b.a, 2);
  EXPECT_GE(b.b * b.b, 2);
  // a above b: the bracket still closes on the edge, from the predicate's side
  const Bracket down = bisect(3, 1, 60, [](double x) { return x > 2; });
  EXPECT_GT(down.a, 2);
  EXPECT_NEAR(down.a, 2, 1e-12);
}

TEST(PlannerSteps, MaxDeviationOverTheShorterLength) {
  EXPECT_DOUBLE_EQ(maxDeviation({0, 1, -3}, {0.5, 1}), 0.5);
  EXPECT_DOUBLE_EQ(maxDeviation({0, 1, -3}, {0, 1, 2}), 5);
  EXPECT_DOUBLE_EQ(maxDeviation({}, {1}), 0);
}

TEST(PlannerSteps, InputsCheckCountsStepsAndRefusesBadInput) {
  SmallCase c;
  const Path path(c.spec);
  EXPECT_EQ(checkPlannerInputs(c.context(), path), 30);
  c.s.mesh.step_m = 0.25;
  EXPECT_EQ(checkPlannerInputs(c.context(), path), 60);
  c.s.mesh.max_points = 50;
  EXPECT_THROW(checkPlannerInputs(c.context(), path), PlannerInputError);
  SmallCase bad;
  bad.bc.v0 = -1;
  EXPECT_THROW(checkPlannerInputs(bad.context(), path), PlannerInputError);
  bad.bc.v0 = 0.5;
  bad.bc.iw0 = 120 * kRad;
  EXPECT_THROW(checkPlannerInputs(bad.context(), path), PlannerInputError);
}

TEST(PlannerSteps, TrimTauTrimsAndSaysWhenNothingDoes) {
  const AircraftParams p;
  const double alpha = 75 * kRad, e = 0.25, target = p.mass * p.gravity;
  const double tau = trimTau(p, alpha, e, target);
  ASSERT_TRUE(std::isfinite(tau));
  EXPECT_NEAR(normalForce(p, alpha, e, tau), target, 1e-6 * target);
  EXPECT_TRUE(std::isnan(trimTau(p, alpha, e, 100 * target)));
}

TEST(PlannerSteps, AlphaBoundsHoldTheEffectiveAngleBound) {
  const AircraftParams p;
  const DcDecomposition dc(p, DcSettings{});
  const double amax = 15 * kRad, e = 100, tau = 2000;
  double lo = 0, hi = 0;
  ASSERT_TRUE(alphaBounds(p, dc, amax, e, tau, 5 * kRad, &lo, &hi));
  EXPECT_LT(lo, 5 * kRad);
  EXPECT_GT(hi, 5 * kRad);
  for (double a : {lo, hi, 0.5 * (lo + hi)}) EXPECT_LE(std::fabs(effectiveAlpha(p, a, e, tau)), amax + 1e-9);
  // just outside an edge that is not the fit range's, the bound is broken
  if (hi < dc.alphaHi() - 1e-6) {
    EXPECT_GT(std::fabs(effectiveAlpha(p, hi + 1e-4, e, tau)), amax);
  }
}

TEST(PlannerSteps, P1OnTheGradedMeshRefinesTheSlowStart) {
  SmallCase c;
  const Path path(c.spec);
  PlanResult res;
  const auto dc = buildDcSplit(c.context(), &res);
  EXPECT_TRUE(res.dc_report.convex);
  MeshedP1 m;
  ASSERT_TRUE(solveP1OnGradedMesh(c.context(), path, *dc, 30, &m, &res)) << res.diagnosis;
  EXPECT_EQ(res.uniform_points, 31u);
  EXPECT_GT(res.mesh_points, res.uniform_points);  // the low-speed steps are split
  EXPECT_LT(res.min_step, 0.1);
  EXPECT_EQ(m.ps.delta.size() + 1, m.mesh.size());
  EXPECT_NEAR(m.p1.energy.front(), 0.25, 1e-9);
  EXPECT_NEAR(m.p1.energy.back(), 9, 1e-6);
  // the bound is far below the uniform step where the speed is low, and grows with the speed
  MeshedP1 coarse;
  coarse.mesh = m.mesh;
  coarse.ps = m.ps;
  coarse.p1 = m.p1;
  const auto bound = gradedStepBound(c.context(), *dc, coarse, 1.0);
  EXPECT_LT(bound(0), 0.1);
  EXPECT_LT(bound(0), bound(14));
  EXPECT_LE(bound(14), 1.0);
}

TEST(PlannerSteps, RolloutFollowsTheTiltDynamics) {
  SmallCase c;
  c.bc.omega0 = 0;
  PathSamples ps;
  ps.delta.assign(4, 0.5);
  Guess g;
  g.energy.assign(5, 100);
  const std::vector<double> tau(4, 2000);
  rolloutGuess(c.context(), ps, tau, [](size_t, double, double) { return 0.0; }, false, &g);
  // no torque and no tilt rate: the wing stays where it started
  for (double iw : g.iw) EXPECT_DOUBLE_EQ(iw, c.bc.iw0);
  for (double z : g.zeta) EXPECT_DOUBLE_EQ(z, 0);
  EXPECT_DOUBLE_EQ(g.gamma[0], c.bc.gamma0);
  // a torque turns the wing from the step after it
  rolloutGuess(c.context(), ps, tau, [](size_t, double, double) { return 50.0; }, false, &g);
  EXPECT_DOUBLE_EQ(g.iw[1], c.bc.iw0);
  EXPECT_GT(g.zeta[1], 0);
  EXPECT_GT(g.iw[2], c.bc.iw0);
  for (double m : g.torque) EXPECT_EQ(m, 50.0);
}

TEST(PlannerSteps, OuterTestAndReferenceUpdate) {
  SmallCase c;
  PathSamples ps;
  ps.delta = {1, 2, 1};
  Reference ref{{0, 0, 0}, {0, 0, 0}};
  Guess g;
  g.gamma = {0, 0.01, 0.03, 0.5};  // the last point is not a step's
  PlanResult res;
  c.s.loop.eps_outer = 0.02;
  EXPECT_FALSE(outerConverged(c.context(), ref, g, &res));
  EXPECT_DOUBLE_EQ(res.max_gamma_dev, 0.03);
  updateReference(ps, g, &ref);
  EXPECT_EQ(ref.gamma, (std::vector<double>{0, 0.01, 0.03}));
  EXPECT_DOUBLE_EQ(ref.gamma_rate[0], 0.01);
  EXPECT_DOUBLE_EQ(ref.gamma_rate[1], 0.01);
  EXPECT_DOUBLE_EQ(ref.gamma_rate[2], ref.gamma_rate[1]);
  EXPECT_TRUE(outerConverged(c.context(), ref, g, &res));
}

TEST(PlannerSteps, ReconstructionIntegratesTimeAndPosition) {
  SmallCase c;
  PathSamples ps;
  ps.s = {0, 10, 20};
  ps.delta = {10, 10};
  ps.x = {0, 0, 0};
  ps.alt = {5, 5, 5};
  Reference ref{{0, 0}, {0, 0}};
  Guess g;
  g.energy.assign(3, 400);  // 20 m/s
  g.gamma = {0, 0.1, 0.1};
  g.iw = {0.2, 0.2, 0.2};
  g.zeta.assign(3, 0);
  g.torque = {1, 2};
  Tube tube{{-1, -1, 0.2}, {1, 1, 1}};
  PlanResult res;
  reconstructPlan(c.context(), ps, {1000, 1100}, ref, g, tube, &res);
  const Plan& pl = res.plan;
  ASSERT_EQ(pl.size(), 3u);
  EXPECT_DOUBLE_EQ(pl.t[2], 1.0);
  EXPECT_DOUBLE_EQ(pl.x[1], 10);
  EXPECT_NEAR(pl.alt[2], 5 + 10 * std::sin(0.1), 1e-12);
  EXPECT_DOUBLE_EQ(pl.torque[2], 2);  // inputs on the last point repeat the last step's
  EXPECT_DOUBLE_EQ(pl.tau[2], 1100);
  EXPECT_DOUBLE_EQ(res.duration, 1.0);
  EXPECT_NEAR(res.alt_gain, 10 * std::sin(0.1), 1e-12);
  EXPECT_NEAR(res.tube_excursion, 0.1, 1e-12);  // gamma 0.1 below the last point's lower edge 0.2
}

TEST(PlannerSteps, FinalStatusFlagsAnOpenTube) {
  SmallCase c;
  PlanResult res;
  res.final_tube_width = 0.5 * c.s.loop.eps_tube;
  finalStatus(c.context(), &res);
  EXPECT_EQ(res.status, SolveStatus::Solved);
  res.final_tube_width = 2 * c.s.loop.eps_tube;
  finalStatus(c.context(), &res);
  EXPECT_EQ(res.status, SolveStatus::Inaccurate);
  EXPECT_NE(res.diagnosis.find("tube width"), std::string::npos);
}

// The trim by Newton's method from the previous step's trim against SLSQP alone (the closest root to it), on
// every shipped scenario: the same angles, in fewer evaluations of the wing model
TEST(PlannerSteps, NewtonTrimMatchesSlsqpOnEveryShippedScenario) {
  const std::vector<std::string> files = shippedScenarioFiles();
  ASSERT_GE(files.size(), 8u);
  long evals_newton = 0, evals_slsqp = 0;
  double worst = 0;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    MeshedScenario ms;
    ASSERT_TRUE(meshScenario(loadScenario(file), 200, &ms)) << ms.res.diagnosis;
    const AircraftParams& p = ms.params;
    const std::vector<double>& e = ms.p1.p1.energy;
    const std::vector<double>& tau = ms.p1.p1.tau;
    const std::vector<double>& gam = ms.p1.ps.gamma;
    const std::vector<double>& rate = ms.p1.ps.gamma_rate;
    std::vector<double> target(ms.p1.ps.delta.size());
    for (size_t k = 0; k < target.size(); ++k) {
      target[k] = p.mass * p.gravity * std::cos(gam[k]) + p.mass * e[k] * rate[k];  // m g cos gamma* + m E gamma*'
    }
    long* counter = nullptr;
    const auto f = [&](int k, double a) {
      ++*counter;
      return normalForce(p, a, e[k], tau[k]);
    };
    const auto bounds = [&](int k, double a_ref, double* lo, double* hi) {
      return alphaBounds(p, *ms.dc, ms.settings.tube.alpha_e_max, e[k], tau[k], a_ref, lo, hi);
    };
    const double start = ms.scenario.boundary.iw0 - ms.scenario.boundary.gamma0;
    counter = &evals_newton;
    const TrimResult a = trimAngles(f, target, bounds, start, true);
    counter = &evals_slsqp;
    const TrimResult b = trimAngles(f, target, bounds, start, false);
    ASSERT_EQ(a.empty_step, b.empty_step);
    ASSERT_EQ(a.alpha.size(), b.alpha.size());
    EXPECT_EQ(a.untrimmed, b.untrimmed);
    for (size_t k = 0; k < a.alpha.size(); ++k) {
      ASSERT_NEAR(a.alpha[k], b.alpha[k], 1e-7) << "k = " << k;
      ASSERT_NEAR(a.alpha_lo[k], b.alpha_lo[k], 1e-6) << "k = " << k;
      ASSERT_NEAR(a.alpha_hi[k], b.alpha_hi[k], 1e-6) << "k = " << k;
      worst = std::max(worst, std::fabs(a.alpha[k] - b.alpha[k]));
    }
  }
  std::printf("trim: largest difference %.2e rad; wing-model evaluations %ld by Newton first, %ld by SLSQP alone\n",
              worst, evals_newton, evals_slsqp);
  EXPECT_LT(2 * evals_newton, evals_slsqp);
}

// the middle of the chain on the cruise case: initial guess, tube set-up, inner loop
TEST(PlannerSteps, GuessTubeAndInnerLoopOnTheCruiseCase) {
  const SmallCase c = cruiseCase();
  const Path path(c.spec);
  PlanResult res;
  const auto dc = buildDcSplit(c.context(), &res);
  MeshedP1 m;
  ASSERT_TRUE(solveP1OnGradedMesh(c.context(), path, *dc, 30, &m, &res)) << res.diagnosis;
  const size_t n = m.ps.delta.size();
  const Reference ref{m.ps.gamma, m.ps.gamma_rate};
  Guess guess;
  guess.energy = m.p1.energy;
  InitialGuess ig;
  ASSERT_TRUE(initialGuess(c.context(), *dc, m.ps, m.p1.tau, ref, &guess, &ig, &res)) << res.diagnosis;
  ASSERT_EQ(guess.gamma.size(), n + 1);
  EXPECT_DOUBLE_EQ(guess.iw[0], c.bc.iw0);
  for (double t : guess.torque) {
    EXPECT_GE(t, c.p.torque_min);
    EXPECT_LE(t, c.p.torque_max);
  }
  TubeProblem tp = tubeProblem(c.context(), m.ps, m.p1.tau, ref, ig.trim);
  TubeSetUpCache cache;
  setUpTube(c.context(), *dc, guess, &cache, &tp, &res);
  EXPECT_EQ(tp.energy, guess.energy);
  ASSERT_EQ(cache.energy.size(), n);
  for (size_t k = 0; k < n; ++k) {
    EXPECT_EQ(cache.energy[k], guess.energy[k]);
    EXPECT_LE(tp.alpha_lo[k], tp.alpha_hi[k]);
  }
  Tube tube;
  ASSERT_TRUE(innerLoop(c.context(), *dc, m.ps, ref, ig, 1, &tp, &guess, &tube, &res)) << res.diagnosis;
  ASSERT_FALSE(res.iterations.empty());
  EXPECT_EQ(tube.lo.size(), n + 1);
  for (size_t k = 0; k <= n; ++k) EXPECT_LE(tube.lo[k], tube.hi[k]);
  EXPECT_NEAR(res.final_tube_width * 180 / M_PI, res.iterations.back().tube_width_max_deg, 1e-9);
}

// the set-up's cache of alpha intervals (seeded from the trim, then its own) against walking every
// interval out afresh, on a shipped scenario: at the guess, and at a guess whose alpha moved
TEST(PlannerSteps, CachedAlphaIntervalsMatchAFreshSetUp) {
  MeshedScenario ms;
  ASSERT_TRUE(meshScenario(loadScenario(std::string(TILTWING_SOURCE_DIR) + "/scenarios/forward.yaml"), 100, &ms))
      << ms.res.diagnosis;
  const PlannerContext c = ms.context();
  const Reference ref = meshedReference(ms);
  Guess guess;
  InitialGuess ig;
  ASSERT_TRUE(meshedInitialGuess(&ms, &guess, &ig)) << ms.res.diagnosis;
  const size_t n = ms.p1.ps.delta.size();
  TubeSetUpCache cached = tubeSetUpCache(ig, n);
  ASSERT_EQ(cached.alpha_lo.size(), n);
  int inside = 0;  // steps whose guess flies inside the trim's interval: the seeded entries that are used
  for (size_t k = 0; k < n; ++k) {
    const double a = guess.iw[k] - guess.gamma[k];
    inside += a >= ig.trim.alpha_lo[k] && a <= ig.trim.alpha_hi[k];
  }
  EXPECT_GT(inside, static_cast<int>(n / 2));
  // rounds: the seeded cache; the cache filled by round 0 at the same guess; a guess higher in i_w by the
  // median room to the upper edges (about half the steps leave their interval); E 1% higher (all stale)
  for (int round = 0; round < 4; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    if (round == 2) {
      std::vector<double> room(n);
      for (size_t k = 0; k < n; ++k) room[k] = cached.alpha_hi[k] - (guess.iw[k] - guess.gamma[k]);
      std::nth_element(room.begin(), room.begin() + n / 2, room.end());
      for (double& iw : guess.iw) iw += room[n / 2];
      int left = 0;
      for (size_t k = 0; k < n; ++k) {
        const double a = guess.iw[k] - guess.gamma[k];
        left += a < cached.alpha_lo[k] || a > cached.alpha_hi[k];
      }
      EXPECT_GT(left, 0);
      EXPECT_LT(left, static_cast<int>(n));
    }
    if (round == 3) {
      for (double& e : guess.energy) e *= 1.01;
    }
    TubeProblem ta = tubeProblem(c, ms.p1.ps, ms.p1.p1.tau, ref, ig.trim), tb = ta;
    TubeSetUpCache fresh;
    setUpTube(c, *ms.dc, guess, &cached, &ta, &ms.res);
    setUpTube(c, *ms.dc, guess, &fresh, &tb, &ms.res);
    for (size_t k = 0; k < n; ++k) {
      EXPECT_NEAR(ta.alpha_lo[k], tb.alpha_lo[k], 1e-12) << "k = " << k;
      EXPECT_NEAR(ta.alpha_hi[k], tb.alpha_hi[k], 1e-12) << "k = " << k;
    }
  }
}

TEST(PlannerSteps, TheChainPlansTheCruiseCase) {
  const SmallCase c = cruiseCase();
  const PlanResult r = planTransition(c.p, Path(c.spec), c.bc, c.s);
  ASSERT_TRUE(usable(r.status)) << r.diagnosis;
  EXPECT_NEAR(r.plan.v.front(), 30, 1e-9);
  EXPECT_NEAR(r.plan.v.back(), 33, 1e-6);
  EXPECT_EQ(r.outer_iterations, 1);
  EXPECT_GT(r.duration, 0);
}

}  // namespace
}  // namespace tiltwing
