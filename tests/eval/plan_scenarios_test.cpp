// Whole planner runs of the shipped scenarios, checked against the paper's claims as docs/paper-notes.md reads
// them and against an independent evaluation of the equations of motion (tests/sim/paper_reference.h,
// written from the paper and sharing no code with planner/).
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <gtest/gtest.h>

#include "eval/scenario.h"
#include "planner/planner.h"
#include "planner/speed_profile.h"
#include "sim/aircraft_loader.h"
#include "tests/sim/paper_reference.h"

namespace tiltwing {
namespace {

constexpr double kDeg = M_PI / 180;
const std::string kDir = std::string(TILTWING_SOURCE_DIR) + "/scenarios/";

struct PlannedRun {
  Scenario sc;
  AircraftParams params;
  PlanResult res;
};

// each scenario is planned once per test binary
const PlannedRun& planned(const std::string& name) {
  static std::map<std::string, std::unique_ptr<PlannedRun>> cache;
  auto& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<PlannedRun>();
    slot->sc = loadScenario(kDir + name + ".yaml");
    slot->params = loadAircraftParams(slot->sc.aircraft);
    slot->res = planTransition(slot->params, Path(slot->sc.path), slot->sc.boundary, slot->sc.planner);
  }
  return *slot;
}

// RMS over the plan's rows of the residuals of (1)-(3), by forward differences in time (the planner's
// explicit steps are forward steps): forces relative to m g, torque relative to M_bar.
// `p1_model`: evaluate (1) as P1 assumes it, with gamma* in the gravity term and the linear drag (a2 = 0).
struct EomResidual {
  double f1 = 0, f2 = 0, m3 = 0;
};
EomResidual eomResidual(const Plan& pl, bool p1_model = false) {
  EomResidual r;
  const size_t n = pl.size() - 1;
  double t1 = 0, t3 = 0;
  for (size_t k = 0; k < n; ++k) {
    const double dt = pl.t[k + 1] - pl.t[k];
    const ref::Rates rates = ref::eom(pl.v[k], pl.gamma[k], pl.alpha[k], pl.thrust[k], pl.torque[k]);
    double model_vdot = rates.vdot;
    if (p1_model) {
      const ref::Wake w = ref::wake(pl.v[k], pl.alpha[k], pl.thrust[k]);
      const double ad = w.alpha_e * 180 / M_PI;
      const double drag_lin = 0.5 * ref::kRho * ref::kS * (ref::kA1 * ad + ref::kA0) * w.ve * w.ve;
      model_vdot = (pl.thrust[k] * std::cos(pl.alpha[k]) - drag_lin - ref::kMass * ref::kG * std::sin(pl.gamma_ref[k])) / ref::kMass;
    }
    const double vdot = (pl.v[k + 1] - pl.v[k]) / dt, gdot = (pl.gamma[k + 1] - pl.gamma[k]) / dt;
    const double e1 = (vdot - model_vdot) / ref::kG;
    const double e2 = pl.v[k] * (gdot - rates.gammadot) / ref::kG;
    r.f1 += e1 * e1;
    r.f2 += e2 * e2;
    t1 += 1;
    if (k + 2 <= n) {
      const double w0 = (pl.iw[k + 1] - pl.iw[k]) / dt, w1 = (pl.iw[k + 2] - pl.iw[k + 1]) / (pl.t[k + 2] - pl.t[k + 1]);
      const double e3 = (ref::kJw * (w1 - w0) / dt - pl.torque[k]) / ref::kMmax;
      r.m3 += e3 * e3;
      t3 += 1;
    }
  }
  r.f1 = std::sqrt(r.f1 / t1);
  r.f2 = std::sqrt(r.f2 / t1);
  r.m3 = std::sqrt(r.m3 / t3);
  return r;
}

// `path_accel`: Algorithm 1's plans keep (19) in the path coordinate; refined plans keep dV/dt at their nodes
void expectWithinTableOne(const Plan& pl, double alpha_e_max, bool path_accel = true) {
  for (size_t k = 0; k < pl.size(); ++k) {
    EXPECT_GE(pl.thrust[k], 0);
    EXPECT_LE(pl.thrust[k], 8855 * (1 + 1e-6)) << "k = " << k;
    EXPECT_LE(std::fabs(pl.torque[k]), 50 * (1 + 1e-9));
    EXPECT_LE(pl.v[k], 40 * (1 + 1e-9));
    EXPECT_GE(pl.iw[k], -1e-9);
    EXPECT_LE(pl.iw[k], 100 * kDeg + 1e-9);
    EXPECT_LE(std::fabs(pl.alpha[k]), 90 * kDeg);
    EXPECT_LE(std::fabs(pl.gamma[k]), 90 * kDeg);
    // the exact-f trajectory may leave the tube by a few hundredths of a degree
    EXPECT_LE(std::fabs(pl.alpha_e[k]), alpha_e_max + 0.05 * kDeg) << "k = " << k;
    if (!path_accel) {
      const double a = ref::eom(pl.v[k], pl.gamma[k], pl.alpha[k], pl.thrust[k], pl.torque[k]).vdot;
      EXPECT_LE(std::fabs(a), 0.3 * 9.81 * (1 + 1e-6)) << "k = " << k;
    } else if (k + 1 < pl.size()) {
      // (19): a_lo <= E'/2 <= a_hi, the paper's form in the path coordinate
      const double a = (pl.v[k + 1] * pl.v[k + 1] - pl.v[k] * pl.v[k]) / (2 * (pl.s[k + 1] - pl.s[k]));
      EXPECT_LE(a, 0.3 * 9.81 * (1 + 1e-6)) << "k = " << k;
      EXPECT_GE(a, -0.3 * 9.81 * (1 + 1e-6)) << "k = " << k;
    }
  }
}

TEST(PlanScenarios, PaperForwardMeetsBoundaryConditionsAndLimits) {
  const PlannedRun& r = planned("paper_forward");
  // one outer iteration leaves gamma 31 deg from the gamma* that P1 assumed: usable, not solved
  ASSERT_EQ(r.res.status, SolveStatus::Inaccurate) << r.res.diagnosis;
  EXPECT_NE(r.res.diagnosis.find("outer loop"), std::string::npos) << r.res.diagnosis;
  EXPECT_FALSE(r.res.refined);
  const Plan& pl = r.res.plan;
  const size_t n = pl.size() - 1;
  EXPECT_NEAR(pl.v[0], 0.5, 1e-12);
  EXPECT_NEAR(pl.v[n], 40, 1e-6);
  EXPECT_NEAR(pl.iw[0], 75 * kDeg, 1e-12);
  EXPECT_NEAR(pl.gamma[0], 0, 1e-12);
  EXPECT_NEAR((pl.iw[1] - pl.iw[0]) / (pl.t[1] - pl.t[0]), 0, 1e-12);  // Omega_0 = 0
  expectWithinTableOne(pl, 15 * kDeg);
}

TEST(PlanScenarios, PaperForwardSatisfiesTheEquationsOfMotionAsItsP1Assumes) {
  // (2) and (3) hold; (1) holds with P1's assumptions (gamma = gamma*, linear drag) but not with the
  // flown gamma: P1's speed assumes level flight while the faithful plan climbs 34 m (docs/paper-notes.md).
  // This is the method's limitation when gamma leaves gamma*, not a numerical error.
  const PlannedRun& r = planned("paper_forward");
  const EomResidual e = eomResidual(r.res.plan);
  const EomResidual e_p1 = eomResidual(r.res.plan, true);
  std::printf("paper_forward EOM residual RMS: (1) %.4f m g [%.4f with P1's gamma* and linear drag], (2) %.5f m g, "
              "(3) %.4f M_bar\n", e.f1, e_p1.f1, e.f2, e.m3);
  EXPECT_LT(e_p1.f1, 0.01);
  EXPECT_LT(e.f2, 0.01);
  EXPECT_LT(e.m3, 0.05);
  EXPECT_GT(e.f1, 0.1);  // the climb's gravity term, m g sin(gamma) with gamma up to 31 deg
}

TEST(PlanScenarios, PaperForwardP1MatchesAnIndependentSolve) {
  // the same P1 (same mesh, path angles, fixed initial trim) by the cutting-plane LP method
  const PlannedRun& r = planned("paper_forward");
  const Plan& pl = r.res.plan;
  SpeedProfileProblem prob;
  const size_t n = pl.size() - 1;
  for (size_t k = 0; k < n; ++k) {
    prob.delta.push_back(pl.s[k + 1] - pl.s[k]);
    prob.gamma.push_back(pl.gamma_ref[k]);
    prob.gamma_rate.push_back(0);  // level path
  }
  prob.e0 = 0.25;
  prob.ef = 1600;
  prob.fixed_tau_index = {0, 1};
  prob.fixed_tau_value = {pl.tau[0], pl.tau[1]};
  SpeedProfileSettings s = r.sc.planner.p1;
  s.solver = SpeedProfileSettings::Solver::CuttingPlane;
  const SpeedProfileResult cp = solveSpeedProfile(r.params, prob, s);
  ASSERT_TRUE(usable(cp.status)) << cp.message;
  EXPECT_NEAR(r.res.p1_objective, cp.objective, 0.01 * cp.objective);
  EXPECT_NEAR(r.res.p1_objective, cp.objective, 1e-6 * cp.objective);
  // docs/paper-notes.md's uniform-mesh value without the trim is 3.108358; the graded mesh shortens the first
  // step's time (0.5 m at 0.5 m/s counts 1 s on the uniform mesh), which costs w_t x 0.6 s less
  std::printf("paper_forward P1: %.6f here, %.6f cutting plane, paper-notes 3.108358 (uniform, no trim)\n",
              r.res.p1_objective, cp.objective);
}

TEST(PlanScenarios, PaperForwardTubeConvergesAndContainsTheTrajectory) {
  const PlannedRun& r = planned("paper_forward");
  EXPECT_LT(r.res.final_tube_width, 0.1 * kDeg);
  int inner = 0;
  for (const auto& it : r.res.iterations) inner = std::max(inner, it.inner);
  EXPECT_LE(inner, 3);
  // the nonlinear (exact f) gamma lies within the tube up to the DC model error
  EXPECT_LT(r.res.tube_excursion, 0.05 * kDeg);
}

TEST(PlanScenarios, PaperForwardReproducesTheReferenceClimb) {
  // docs/paper-notes.md: the mesh-converged faithful plan climbs 33.4-34.1 m because P1 commands 0.3 g at once
  // while the tilt torque limit holds i_w near 75 deg; the paper's "about 4 m" is not reproducible with
  // faithful settings (docs/planner.md). This checks that we reproduce the reference, not the paper.
  const PlannedRun& r = planned("paper_forward");
  std::printf("paper_forward: climb %.2f m, drop %.2f m, max T %.0f N\n", r.res.alt_gain, r.res.alt_drop, r.res.max_thrust);
  EXPECT_GT(r.res.alt_gain, 30);
  EXPECT_LT(r.res.alt_gain, 38);
  EXPECT_LT(r.res.alt_drop, 1);
  EXPECT_NEAR(r.res.max_thrust, 8544, 50);  // docs/paper-notes.md: max T 8,544 N with the thrust limit imposed
}

// RMS over the plan's steps, weighted by time, of (1)-(2) by the trapezoidal rule, the refined plan's own
// convention (thrust linear between points), with the independent reference evaluation of the equations
struct TrapezoidResidual {
  double f1 = 0, f2 = 0;
};
TrapezoidResidual trapezoidResidual(const Plan& pl) {
  TrapezoidResidual r;
  double w = 0;
  for (size_t k = 0; k + 1 < pl.size(); ++k) {
    const double h = pl.t[k + 1] - pl.t[k];
    const ref::Rates a = ref::eom(pl.v[k], pl.gamma[k], pl.alpha[k], pl.thrust[k], pl.torque[k]);
    const ref::Rates b = ref::eom(pl.v[k + 1], pl.gamma[k + 1], pl.alpha[k + 1], pl.thrust[k + 1], pl.torque[k]);
    const double e1 = ((pl.v[k + 1] - pl.v[k]) / h - 0.5 * (a.vdot + b.vdot)) / ref::kG;
    const double vm = 0.5 * (pl.v[k] + pl.v[k + 1]);
    const double e2 = vm * ((pl.gamma[k + 1] - pl.gamma[k]) / h - 0.5 * (a.gammadot + b.gammadot)) / ref::kG;
    r.f1 += h * e1 * e1;
    r.f2 += h * e2 * e2;
    w += h;
  }
  r.f1 = std::sqrt(r.f1 / w);
  r.f2 = std::sqrt(r.f2 / w);
  return r;
}

// the refined plan's limits, margins included
void expectWithinRefineLimits(const PlannedRun& r) {
  const Plan& pl = r.res.plan;
  const RefineSettings& rs = r.sc.planner.refine;
  const Path path(r.sc.path);
  for (size_t k = 0; k < pl.size(); ++k) {
    EXPECT_LE(pl.thrust[k], (1 - rs.input_margin) * 8855 * (1 + 1e-6)) << "k = " << k;
    EXPECT_LE(std::fabs(pl.torque[k]), (1 - rs.input_margin) * 50 * (1 + 1e-6)) << "k = " << k;
    EXPECT_LE(std::fabs(pl.alpha_e[k]), r.sc.planner.tube.alpha_e_max - rs.alpha_e_margin + 1e-6) << "k = " << k;
    EXPECT_LE(std::fabs(pl.gamma[k]), rs.gamma_max + 1e-9) << "k = " << k;
    EXPECT_LE(std::fabs(pl.alt[k] - path.altitude(pl.x[k])), rs.path_band_m + 1e-6) << "k = " << k;
  }
}

TEST(PlanScenarios, ForwardIsRefinedIntoAFlyableNearLevelPlan) {
  // at the paper's limits (alpha_e <= 15 deg, no tilt-aware start): Algorithm 1 climbs some 34 m, the
  // refinement brings the plan within a few metres of the level path and onto the equations of motion
  const PlannedRun& f = planned("forward");
  ASSERT_EQ(f.res.status, SolveStatus::Solved) << f.res.diagnosis;
  ASSERT_TRUE(f.res.refined);
  EXPECT_NEAR(f.sc.planner.tube.alpha_e_max, 15 * kDeg, 1e-12);
  EXPECT_EQ(f.sc.planner.p1.start_jerk, 0);
  EXPECT_GT(f.res.algorithm1_alt_gain, 20);  // what the refinement removes
  const TrapezoidResidual e = trapezoidResidual(f.res.plan);
  std::printf("forward: max |alt - path| %.2f m (Algorithm 1: climb %.2f m), objective %.4f x P1, t_f %.2f s, "
              "EOM RMS (1) %.2g (2) %.2g g, (3) %.2g M_bar\n",
              f.res.refinement.max_path_dev, f.res.algorithm1_alt_gain,
              f.res.refinement.objective / f.res.p1_objective, f.res.duration, e.f1, e.f2, f.res.residuals.torque_rms);
  EXPECT_LE(e.f1, 0.005);
  EXPECT_LE(e.f2, 0.005);
  EXPECT_LE(f.res.residuals.torque_rms, 0.01);
  EXPECT_LE(f.res.refinement.objective, 1.06 * f.res.p1_objective);
  EXPECT_LE(f.res.refinement.max_path_dev, 5);
  expectWithinTableOne(f.res.plan, 15 * kDeg, false);
  expectWithinRefineLimits(f);
  EXPECT_NEAR(f.res.plan.v.back(), 40, 1e-6);
  EXPECT_NEAR(f.res.plan.alt.back(), 0, 1e-6);  // the final altitude is on the path
}

TEST(PlanScenarios, PaperBackwardConvergesWithItsClimb) {
  const PlannedRun& r = planned("paper_backward");
  ASSERT_EQ(r.res.status, SolveStatus::Solved) << r.res.diagnosis;
  const Plan& pl = r.res.plan;
  const size_t n = pl.size() - 1;
  EXPECT_NEAR(pl.v[0], 40, 1e-12);
  EXPECT_NEAR(pl.v[n], 0.1, 1e-6);
  EXPECT_NEAR(pl.iw[0], 0, 1e-12);
  EXPECT_NEAR(pl.gamma[0], 0, 1e-12);
  expectWithinTableOne(pl, 15 * kDeg);
  const EomResidual e = eomResidual(pl);
  std::printf("paper_backward: climb %.2f m, max alpha_e %.2f deg, EOM RMS (1) %.4f (2) %.4f m g, (3) %.4f\n",
              pl.alt[n] - pl.alt[0], r.res.max_alpha_e / kDeg, e.f1, e.f2, e.m3);
  EXPECT_LT(e.f1, 0.05);
  EXPECT_LT(e.f2, 0.01);
  // (31)'s first-order factor 1 - Delta E / (2 E) errs by O((Delta E / E)^2) per step, which the 4 ms
  // steps near 0.1 m/s turn into a large J di_w''/dt - M; backward.yaml's exact step removes it (below)
  EXPECT_LT(e.m3, 1.0);
  // docs/paper-notes.md best run: 180.7 m; the paper: about 200 m
  EXPECT_GT(pl.alt[n] - pl.alt[0], 150);
  EXPECT_LT(pl.alt[n] - pl.alt[0], 230);
  EXPECT_LE(r.res.max_gamma_dev, r.sc.planner.loop.eps_outer);
}

TEST(PlanScenarios, BackwardIsRefinedIntoAFlyablePlanWithThePapersClimb) {
  const PlannedRun& r = planned("backward");
  ASSERT_EQ(r.res.status, SolveStatus::Solved) << r.res.diagnosis;
  ASSERT_TRUE(r.res.refined);
  const Plan& pl = r.res.plan;
  const size_t n = pl.size() - 1;
  const TrapezoidResidual e = trapezoidResidual(pl);
  std::printf("backward: climb %.2f m, max |alt - path| %.2f m, objective %.4f x P1, max alpha_e %.2f deg, EOM RMS "
              "(1) %.2g (2) %.2g g, (3) %.2g M_bar\n",
              pl.alt[n] - pl.alt[0], r.res.refinement.max_path_dev, r.res.refinement.objective / r.res.p1_objective,
              r.res.max_alpha_e / kDeg, e.f1, e.f2, r.res.residuals.torque_rms);
  expectWithinTableOne(pl, 15 * kDeg, false);
  expectWithinRefineLimits(r);
  EXPECT_NEAR(pl.v[n], 0.1, 1e-6);
  EXPECT_LE(e.f1, 0.005);
  EXPECT_LE(e.f2, 0.005);
  EXPECT_LE(r.res.residuals.torque_rms, 0.01);
  EXPECT_LE(r.res.refinement.objective, 1.06 * r.res.p1_objective);
  // on the eased climb the torque-limited wing keeps up with the path (9.8 m below the cosine climb)
  EXPECT_LE(r.res.refinement.max_path_dev, 5.0);
  // paper_backward's Algorithm 1 plan climbs 180.7 m (docs/paper-notes.md): within 10%
  EXPECT_NEAR(pl.alt[n] - pl.alt[0], 180.7, 18.07);
}

}  // namespace
}  // namespace tiltwing
