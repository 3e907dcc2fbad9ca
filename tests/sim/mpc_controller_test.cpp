// The mpc controller in closed loop on plans built independently (tests/sim/paper_reference.h): it
// tracks like tvlqr in calm air, rejects a gust, counts its solves, and a failing solver falls back to
// tvlqr without a crash.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include <gtest/gtest.h>

#include "paper_reference.h"
#include "sim/simulator.h"
#include "tests/sim/aircraft_model_test.h"

namespace tiltwing {
namespace {

class MpcControllerTest : public AircraftModelTest {
 protected:
  static SimResult run(const Plan& plan, ControllerSettings c, const WindSettings& wind = {}) { return fly(plan, c, wind); }
  static ControllerSettings settings(const char* type) {
    ControllerSettings c;
    c.type.name = type;
    c.mpc.time_budget_ms = 0;  // deterministic: no fallback from the machine's load
    return c;
  }
};

void print(const char* name, const TrackingMetrics& m) {
  std::printf("%-22s %-6s alt %.3f m, V err %.3f m/s, ae %.2f deg, solves %ld (mean %.3f ms, p99 %.3f ms, max %.3f ms, "
              "%.1f iterations), fallbacks %ld, active %.3f, x%.1f real time\n",
              name, m.controller.c_str(), m.max_alt_dev_m, m.max_speed_err_mps, m.max_alpha_e_deg, m.mpc_solves,
              m.mpc_solve_mean_ms, m.mpc_solve_p99_ms, m.mpc_solve_max_ms, m.mpc_iterations_mean, m.mpc_fallbacks,
              m.mpc_active_fraction, m.real_time_factor);
}

WindSettings verticalGust() {
  WindSettings w;
  w.gust.enabled = true;
  w.gust.amplitude_mps = 5;
  w.gust.start_m = 150;
  w.gust.gradient_length_m = 30;
  w.gust.direction_deg = 90;
  return w;
}

// the integrated plans fly alpha_e up to 22 deg: their limit here is above that
ControllerSettings mpcAbovePlan() {
  ControllerSettings c;
  c.type.name = "mpc";
  c.mpc.time_budget_ms = 0;
  c.mpc.alpha_e_max_deg = 30;
  return c;
}

TEST_F(MpcControllerTest, TracksAnIntegratedPlanLikeTvlqr) {
  const Plan plan = ref::integratedPlan(0.5, 30, 30, 5, 0.02);
  const SimResult lqr = run(plan, settings("tvlqr"));
  const SimResult mpc = run(plan, mpcAbovePlan());
  ASSERT_EQ(lqr.status, SimStatus::Ok) << lqr.message;
  ASSERT_EQ(mpc.status, SimStatus::Ok) << mpc.message;
  print("integrated plan", lqr.metrics);
  print("integrated plan", mpc.metrics);
  EXPECT_LT(mpc.metrics.max_alt_dev_m, 0.02);
  EXPECT_LT(mpc.metrics.max_speed_err_mps, 0.02);
  // one solve per update at 20 Hz over the 35 s plan, none failed
  EXPECT_NEAR(mpc.metrics.mpc_solves, 35 * 20 + 1, 1);
  EXPECT_EQ(mpc.metrics.mpc_fallbacks, 0);
  EXPECT_GT(mpc.metrics.mpc_solve_mean_ms, 0);
  EXPECT_LE(mpc.metrics.mpc_solve_mean_ms, mpc.metrics.mpc_solve_p99_ms);
  EXPECT_LE(mpc.metrics.mpc_solve_p99_ms, mpc.metrics.mpc_solve_max_ms);
  EXPECT_EQ(lqr.metrics.mpc_solves, 0);  // tvlqr has no solver figures
}

TEST_F(MpcControllerTest, PrestabilisedWithInactiveLimitsFliesTvlqrsInputs) {
  // with no limit binding, the best held correction on top of tvlqr's feedback is zero: the flight is
  // tvlqr's, input for input. Without prestabilisation the mpc is a 20 Hz sampled-data controller
  // and differs from tvlqr by far more than the tolerance, so the comparison can fail. Level cruise
  // with a mild updraft: feedback to do, far from every limit
  const Plan plan = ref::trimPlan(25, 8, 0.02);
  WindSettings wind = verticalGust();
  wind.gust.amplitude_mps = 1;
  wind.gust.start_m = 40;
  const SimResult lqr = run(plan, settings("tvlqr"), wind);
  ControllerSettings pre = mpcAbovePlan();
  pre.mpc.prestabilised = true;
  ControllerSettings held = pre;
  held.mpc.prestabilised = false;
  ControllerSettings riccati = pre;
  riccati.mpc.solver = MpcSolver::Riccati;
  const SimResult mpc = run(plan, pre, wind);
  const SimResult by_riccati = run(plan, riccati, wind);
  const SimResult sampled = run(plan, held, wind);
  ASSERT_EQ(by_riccati.status, SimStatus::Ok) << by_riccati.message;
  ASSERT_EQ(by_riccati.log.size(), lqr.log.size());
  ASSERT_EQ(lqr.status, SimStatus::Ok) << lqr.message;
  ASSERT_EQ(mpc.status, SimStatus::Ok) << mpc.message;
  ASSERT_EQ(sampled.status, SimStatus::Ok) << sampled.message;
  ASSERT_EQ(mpc.log.size(), lqr.log.size());
  EXPECT_EQ(mpc.metrics.mpc_fallbacks, 0);
  EXPECT_EQ(mpc.metrics.mpc_active_fraction, 0);  // the premise: no limit binds
  EXPECT_GT(lqr.metrics.max_alt_dev_m, 0.05);     // and the feedback has work to do
  double worst = 0, worst_sampled = 0, worst_riccati = 0;
  for (size_t i = 0; i < lqr.log.size(); ++i) {
    worst_riccati = std::max({worst_riccati, std::abs(by_riccati.log.thrust[i] - lqr.log.thrust[i]) / 8000,
                              std::abs(by_riccati.log.torque[i] - lqr.log.torque[i]) / 50});
    worst = std::max({worst, std::abs(mpc.log.thrust[i] - lqr.log.thrust[i]) / 8000,
                      std::abs(mpc.log.torque[i] - lqr.log.torque[i]) / 50});
    worst_sampled = std::max({worst_sampled, std::abs(sampled.log.thrust[i] - lqr.log.thrust[i]) / 8000,
                              std::abs(sampled.log.torque[i] - lqr.log.torque[i]) / 50});
  }
  std::printf("max input difference from tvlqr, as a share of 8000 N / 50 N m: prestabilised %.3g, held %.3g\n",
              worst, worst_sampled);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_riccati, 1e-6) << "the Riccati solver's flight";
  EXPECT_GT(worst_sampled, 1e-4);
}

TEST_F(MpcControllerTest, RejectsAGustAtLeastAsWellAsTvlqr) {
  const Plan plan = ref::integratedPlan(0.5, 30, 30, 5, 0.02);
  const SimResult lqr = run(plan, settings("tvlqr"), verticalGust());
  const SimResult mpc = run(plan, mpcAbovePlan(), verticalGust());
  ASSERT_EQ(lqr.status, SimStatus::Ok) << lqr.message;
  ASSERT_EQ(mpc.status, SimStatus::Ok) << mpc.message;
  print("integrated plan + gust", lqr.metrics);
  print("integrated plan + gust", mpc.metrics);
  EXPECT_LT(mpc.metrics.max_alt_dev_m, 1.05 * lqr.metrics.max_alt_dev_m);
  EXPECT_EQ(mpc.metrics.mpc_fallbacks, 0);
}

TEST_F(MpcControllerTest, KeepsTheAlphaELimitTvlqrBreaks) {
  // the integrated plan itself flies alpha_e to 22 deg; tvlqr follows it, the mpc holds 15 deg
  // (a soft limit: within a degree), giving up some tracking for it
  const Plan plan = ref::integratedPlan(0.5, 30, 30, 5, 0.02);
  const SimResult lqr = run(plan, settings("tvlqr"));
  const SimResult mpc = run(plan, settings("mpc"));
  ASSERT_EQ(lqr.status, SimStatus::Ok) << lqr.message;
  ASSERT_EQ(mpc.status, SimStatus::Ok) << mpc.message;
  print("alpha_e limit 15 deg", lqr.metrics);
  print("alpha_e limit 15 deg", mpc.metrics);
  EXPECT_GT(lqr.metrics.max_alpha_e_deg, 20);
  EXPECT_LT(mpc.metrics.max_alpha_e_deg, 16);
  EXPECT_GT(mpc.metrics.mpc_active_fraction, 0);
  EXPECT_EQ(mpc.metrics.mpc_fallbacks, 0);
}

TEST_F(MpcControllerTest, AFailingSolverFliesTvlqrAndCountsTheFallbacks) {
  // max_iter 0: every solve stops at its iteration limit, so every update flies tvlqr, and the
  // flight is tvlqr's exactly
  const Plan plan = ref::integratedPlan(0.5, 20, 15, 2, 0.05);
  ControllerSettings c = settings("mpc");
  c.mpc.max_iter = 0;
  const SimResult mpc = run(plan, c, verticalGust());
  const SimResult lqr = run(plan, settings("tvlqr"), verticalGust());
  ASSERT_EQ(mpc.status, SimStatus::Ok) << mpc.message;
  ASSERT_EQ(lqr.status, SimStatus::Ok) << lqr.message;
  print("max_iter 0", mpc.metrics);
  EXPECT_GT(mpc.metrics.mpc_solves, 300);
  EXPECT_EQ(mpc.metrics.mpc_fallbacks, mpc.metrics.mpc_solves);
  ASSERT_EQ(mpc.log.size(), lqr.log.size());
  for (size_t i = 0; i < mpc.log.size(); ++i) {
    ASSERT_EQ(mpc.log.thrust[i], lqr.log.thrust[i]) << "t = " << mpc.log.t[i];
    ASSERT_EQ(mpc.log.alt[i], lqr.log.alt[i]) << "t = " << mpc.log.t[i];
  }
  // a budget no solve can meet: the same fallback, for the time reason
  c.mpc.max_iter = 30;
  c.mpc.time_budget_ms = 1e-6;
  const SimResult late = run(plan, c);
  ASSERT_EQ(late.status, SimStatus::Ok) << late.message;
  EXPECT_EQ(late.metrics.mpc_fallbacks, late.metrics.mpc_solves);
}

TEST_F(MpcControllerTest, FlightsOnThreadsShareOneDesign) {
  // a batch shares the designed controller read-only; each flight keeps its own solver and warm start
  const Plan plan = ref::integratedPlan(0.5, 20, 15, 2, 0.05);
  SimSettings s;
  s.initial_tilt_rate = 0;
  const TrackingDesign design(model_, params_, plan, s, mpcAbovePlan());
  ASSERT_EQ(design.status(), SimStatus::Ok) << design.message();
  WindSettings calm, gust = verticalGust();
  SimResult alone, a, b;
  Simulator(model_, s).run(design, params_, gust, &alone);
  std::thread ta([&] { Simulator(model_, s).run(design, params_, gust, &a); });
  std::thread tb([&] { Simulator(model_, s).run(design, params_, calm, &b); });
  ta.join();
  tb.join();
  ASSERT_EQ(alone.status, SimStatus::Ok) << alone.message;
  ASSERT_EQ(a.status, SimStatus::Ok) << a.message;
  ASSERT_EQ(b.status, SimStatus::Ok) << b.message;
  ASSERT_EQ(a.log.size(), alone.log.size());
  for (size_t i = 0; i < a.log.size(); ++i) ASSERT_EQ(a.log.alt[i], alone.log.alt[i]) << "t = " << a.log.t[i];
  EXPECT_EQ(a.metrics.mpc_solves, alone.metrics.mpc_solves);
  EXPECT_GT(a.metrics.max_alt_dev_m, 10 * b.metrics.max_alt_dev_m);  // the other flight flew calm air
}

TEST_F(MpcControllerTest, AnUpdateRateThatDoesNotDivideTheControlRateFailsTheDesign) {
  const Plan plan = ref::trimPlan(0.5, 1, 0.1);
  ControllerSettings c = settings("mpc");
  c.mpc.update_hz = 30;  // 100 Hz / 30 Hz is not whole
  const SimResult r = run(plan, c);
  EXPECT_EQ(r.status, SimStatus::DesignFailed);
  EXPECT_NE(r.message.find("update_hz"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace tiltwing
