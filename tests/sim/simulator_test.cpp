// Whole simulations on plans built independently (tests/sim/paper_reference.h): trim holds, replay of
// a plan integrated from (1)-(3), determinism, timestep convergence and divergence as a status.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "paper_reference.h"
#include "sim/aircraft_loader.h"
#include "sim/plan_consistency.h"
#include "sim/simulator.h"
#include "tests/sim/aircraft_model_test.h"
#include "tests/support/cli_harness.h"

namespace tiltwing {
namespace {


class SimulatorTest : public AircraftModelTest {
 protected:
  static SimResult run(const Plan& plan, ControllerType type, const WindSettings& wind = {}, SimSettings s = {}) {
    ControllerSettings c;
    c.type = type;
    return fly(plan, c, wind, s);
  }
};

void print(const char* name, const TrackingMetrics& m) {
  std::printf("%-28s %-9s alt %.3f m, path rms %.3f m, V err %.3f m/s, final V %.3f, ae %.1f deg, sat %.3f, "
              "E %.3g J, %.0f steps/s (x%.0f real time), design %.2f s\n",
              name, m.controller.c_str(), m.max_alt_dev_m, m.rms_path_dev_m, m.max_speed_err_mps,
              m.final_speed_err_mps, m.max_alpha_e_deg, m.saturation_fraction, m.energy_J, m.steps_per_s,
              m.real_time_factor, m.design_s);
}

TEST_F(SimulatorTest, HoverTrimHoldsOpenLoop) {
  // the forward transition's initial condition: level trim at 0.5 m/s, constant T, M = 0
  const Plan plan = ref::trimPlan(0.5, 5, 0.1);
  const SimResult r = run(plan, ControllerType{"open_loop"});
  ASSERT_EQ(r.status, SimStatus::Ok) << r.message;
  print("hover trim", r.metrics);
  const SimLog& l = r.log;
  ASSERT_EQ(l.size(), 501u);
  for (size_t i = 0; i < l.size(); ++i) {
    EXPECT_NEAR(l.alt[i], 0, 1e-3) << "t = " << l.t[i];
    EXPECT_NEAR(l.x[i], 0.5 * l.t[i], 1e-3) << "t = " << l.t[i];
    EXPECT_NEAR(l.v[i], 0.5, 1e-5);
    EXPECT_NEAR(l.iw[i], plan.iw[0], 1e-9);
    EXPECT_NEAR(l.theta[i], 0, 1e-12);
  }
}

TEST_F(SimulatorTest, IntegratedPlanReplay) {
  // a plan integrated from (1)-(3) is replayed almost exactly open loop (the residual is the 100 Hz
  // hold of the linearly interpolated thrust), and tvlqr removes even that
  const Plan plan = ref::integratedPlan(0.5, 30, 30, 5, 0.02);
  ASSERT_NEAR(plan.v.back(), 30, 0.05);
  const SimResult ol = run(plan, ControllerType{"open_loop"});
  ASSERT_EQ(ol.status, SimStatus::Ok) << ol.message;
  print("integrated plan", ol.metrics);
  EXPECT_LT(ol.metrics.max_alt_dev_m, 0.1);
  EXPECT_LT(ol.metrics.max_speed_err_mps, 0.02);
  EXPECT_EQ(ol.metrics.saturation_fraction, 0);
  const SimResult cl = run(plan, ControllerType{"tvlqr"});
  ASSERT_EQ(cl.status, SimStatus::Ok) << cl.message;
  print("integrated plan", cl.metrics);
  EXPECT_LT(cl.metrics.max_alt_dev_m, 0.01);
  EXPECT_LT(cl.metrics.max_speed_err_mps, 0.01);
  EXPECT_LT(std::abs(cl.metrics.final_speed_err_mps), 0.01);
  EXPECT_LT(cl.metrics.max_theta_deg, 0.01);
  // energy: integral of T V cos(alpha) dt, recomputed from the plan's own rows
  double e = 0;
  for (size_t k = 0; k + 1 < plan.size(); ++k) {
    e += plan.thrust[k] * plan.v[k] * std::cos(plan.alpha[k]) * (plan.t[k + 1] - plan.t[k]);
  }
  EXPECT_NEAR(cl.metrics.energy_J, e, 0.01 * e);
  // more than many times real time
  EXPECT_GT(cl.metrics.real_time_factor, 20);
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

TEST_F(SimulatorTest, TvlqrRejectsAGustBetterThanOpenLoop) {
  const Plan plan = ref::integratedPlan(0.5, 30, 30, 5, 0.02);
  const SimResult ol = run(plan, ControllerType{"open_loop"}, verticalGust());
  const SimResult cl = run(plan, ControllerType{"tvlqr"}, verticalGust());
  ASSERT_EQ(ol.status, SimStatus::Ok) << ol.message;
  ASSERT_EQ(cl.status, SimStatus::Ok) << cl.message;
  print("integrated plan + gust", ol.metrics);
  print("integrated plan + gust", cl.metrics);
  // the gust is logged where the aircraft meets it
  double peak = 0;
  for (size_t i = 0; i < cl.log.size(); ++i) peak = std::max(peak, cl.log.wind_z[i]);
  EXPECT_NEAR(peak, 5, 0.01);
  EXPECT_LT(cl.metrics.max_alt_dev_m, 10);
  EXPECT_LT(cl.metrics.max_alt_dev_m, 0.5 * ol.metrics.max_alt_dev_m);
  EXPECT_LT(cl.metrics.rms_path_dev_m, 0.5 * ol.metrics.rms_path_dev_m);
}

TEST_F(SimulatorTest, SameSeedGivesIdenticalSimCsv) {
  const Plan plan = ref::integratedPlan(0.5, 20, 15, 0, 0.05);
  WindSettings w;
  w.dryden.enabled = true;
  w.dryden.w20_mps = 15.4;
  w.dryden.seed = 7;
  const std::string a = ::testing::TempDir() + "sim_seed_a.csv", b = ::testing::TempDir() + "sim_seed_b.csv",
                    c = ::testing::TempDir() + "sim_seed_c.csv";
  const SimResult ra = run(plan, ControllerType{"tvlqr"}, w);
  const SimResult rb = run(plan, ControllerType{"tvlqr"}, w);
  w.dryden.seed = 8;
  const SimResult rc = run(plan, ControllerType{"tvlqr"}, w);
  ASSERT_EQ(ra.status, SimStatus::Ok) << ra.message;
  writeSimCsv(ra.log, a);
  writeSimCsv(rb.log, b);
  writeSimCsv(rc.log, c);
  const std::string ta = test::slurp(a);
  EXPECT_GT(ta.size(), 10000u);
  EXPECT_EQ(ta, test::slurp(b));
  EXPECT_NE(ta, test::slurp(c));
  // the turbulence is really there
  double wmax = 0;
  for (double v : ra.log.wind_z) wmax = std::max(wmax, std::abs(v));
  EXPECT_GT(wmax, 0.5);
}

TEST_F(SimulatorTest, TrackingGroundSpeedIsTheAirVelocityPlusTheWind) {
  // in turbulence and a steady headwind, the ground speed the metrics take from the logged positions
  // is the logged air-relative velocity V (cos gamma, sin gamma) plus the logged wind
  const Plan plan = ref::integratedPlan(0.5, 20, 15, 2, 0.05);
  WindSettings w;
  w.constant_mps[0] = -4;
  w.dryden.enabled = true;
  w.dryden.w20_mps = 15.4;
  w.dryden.seed = 3;
  const SimResult r = run(plan, ControllerType{"tvlqr"}, w);
  ASSERT_EQ(r.status, SimStatus::Ok) << r.message;
  const SimLog& l = r.log;
  const std::vector<double> vg = groundSpeeds(l);
  double worst = 0, air_gap = 0;
  for (size_t i = 1; i + 1 < l.size(); ++i) {
    const double gx = l.v[i] * std::cos(l.gamma[i]) + l.wind_x[i], gz = l.v[i] * std::sin(l.gamma[i]) + l.wind_z[i];
    worst = std::max(worst, std::abs(vg[i] - std::hypot(gx, gz)));
    air_gap = std::max(air_gap, std::abs(vg[i] - l.v[i]));
  }
  std::printf("ground speed: max |differenced - (air + wind)| %.2e m/s; max |V_g - V| %.2f m/s\n", worst, air_gap);
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(air_gap, 3);  // the headwind alone is 4 m/s
  // the metrics: the air-relative error carries the headwind, the ground one does not
  EXPECT_GT(r.metrics.max_speed_err_mps, 3);
  EXPECT_LT(r.metrics.max_ground_speed_err_mps, r.metrics.max_speed_err_mps - 1);
}

TEST_F(SimulatorTest, SimCsvHasTheIssueColumnsAndRoundTrips) {
  const Plan plan = ref::trimPlan(0.5, 1, 0.1);
  const SimResult r = run(plan, ControllerType{"open_loop"});
  const std::string path = ::testing::TempDir() + "sim_cols.csv";
  writeSimCsv(r.log, path);
  const std::string text = test::slurp(path);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "t_s,x_m,alt_m,V_mps,gamma_deg,theta_deg,iw_deg,alpha_deg,alpha_e_deg,T_N,M_Nm,T_ff_N,M_ff_Nm,"
            "wind_x_mps,wind_z_mps,x_ref_m,alt_ref_m,V_ref_mps,iw_ref_deg,gamma_lo_deg,gamma_hi_deg");
  const SimLog back = readSimCsv(path);
  ASSERT_EQ(back.size(), 101u);
  EXPECT_NEAR(back.t[100], 1.0, 1e-12);
  EXPECT_NEAR(back.iw[50], r.log.iw[50], 1e-9);
  EXPECT_NEAR(back.gamma_hi[50] - back.gamma_lo[50], 1 * M_PI / 180, 1e-9);
}

TEST_F(SimulatorTest, LogRateIsFixedToTheLastRow) {
  // a plan ending between log ticks: the run goes on to the next tick, holding the last reference
  Plan plan = ref::trimPlan(0.5, 1, 0.1);
  plan.t.back() = 1.013;
  const SimResult r = run(plan, ControllerType{"tvlqr"});
  ASSERT_EQ(r.status, SimStatus::Ok) << r.message;
  ASSERT_EQ(r.log.size(), 103u);
  for (size_t i = 0; i < r.log.size(); ++i) EXPECT_NEAR(r.log.t[i], 0.01 * i, 1e-12);
}

TEST_F(SimulatorTest, TimestepConverged) {
  const Plan plan = ref::integratedPlan(0.5, 30, 30, 5, 0.02);
  SimSettings fine;
  fine.timestep_s = 0.001;
  const SimResult a = run(plan, ControllerType{"tvlqr"}, verticalGust());
  const SimResult b = run(plan, ControllerType{"tvlqr"}, verticalGust(), fine);
  ASSERT_EQ(a.status, SimStatus::Ok);
  ASSERT_EQ(b.status, SimStatus::Ok);
  ASSERT_EQ(a.log.size(), b.log.size());
  double dx = 0, dv = 0;
  for (size_t i = 0; i < a.log.size(); ++i) {
    dx = std::max(dx, std::hypot(a.log.x[i] - b.log.x[i], a.log.alt[i] - b.log.alt[i]));
    dv = std::max(dv, std::abs(a.log.v[i] - b.log.v[i]));
  }
  std::printf("2 ms vs 1 ms: max position difference %.3g m, speed %.3g m/s\n", dx, dv);
  EXPECT_LT(dx, 1e-3);
  EXPECT_LT(dv, 1e-4);
}

TEST_F(SimulatorTest, MujocoWarningIsAStatusNotACrash) {
  // a non-finite input (a buggy in-process plan; plan.csv rejects it) makes MuJoCo warn
  Plan plan = ref::trimPlan(0.5, 2, 0.1);
  for (size_t k = 10; k < plan.size(); ++k) plan.thrust[k] = NAN;
  auto* prev = mju_user_warning;
  mju_user_warning = nullptr;  // this test expects MuJoCo's warning
  const SimResult r = run(plan, ControllerType{"open_loop"});
  mju_user_warning = prev;
  EXPECT_EQ(r.status, SimStatus::MujocoWarning);
  EXPECT_NE(r.message.find("MuJoCo warning at t = 0.9"), std::string::npos) << r.message;
}

TEST_F(SimulatorTest, DivergenceIsAStatusNotACrash) {
  // no thrust: the aircraft falls away from the plan until the deviation guard stops the run
  Plan plan = ref::trimPlan(0.5, 60, 0.5);
  for (double& t : plan.thrust) t = 0;
  SimSettings s;
  s.max_deviation_m = 100;
  const SimResult r = run(plan, ControllerType{"open_loop"}, {}, s);
  EXPECT_EQ(r.status, SimStatus::Diverged);
  EXPECT_NE(r.message.find("from the reference"), std::string::npos) << r.message;
  EXPECT_LT(r.log.t.back(), 30);  // the wing's drag slows the fall, but it stops long before 60 s
}

TEST_F(SimulatorTest, PlanConsistencyFlagsAPlanItsInputsCannotFly) {
  // an integrated plan satisfies (1)-(2); a trim plan with 10% more thrust violates both by the
  // extra force, known in closed form
  const PlanConsistency ok = planConsistency(params_, ref::integratedPlan(0.5, 30, 30, 5, 0.02));
  EXPECT_LT(ok.vdot_rms_g, 2e-3);
  EXPECT_LT(ok.normal_rms_g, 2e-3);
  Plan plan = ref::trimPlan(20, 5, 0.1);
  for (double& t : plan.thrust) t *= 1.1;
  const PlanConsistency bad = planConsistency(params_, plan);
  const double a = plan.alpha[0], t = plan.thrust[0];
  const ref::Wake w0 = ref::wake(20, a, t / 1.1), w1 = ref::wake(20, a, t);
  const double ev = -(0.1 * t / 1.1 * std::cos(a) - (w1.drag - w0.drag)) / ref::kMass / ref::kG;
  const double en = -(0.1 * t / 1.1 * std::sin(a) + (w1.lift - w0.lift)) / ref::kMass / ref::kG;
  EXPECT_NEAR(bad.vdot_rms_g, std::abs(ev), 1e-9);
  EXPECT_NEAR(bad.normal_rms_g, std::abs(en), 1e-9);
}

TEST_F(SimulatorTest, InconsistentRatesAreInputErrors) {
  const Plan plan = ref::trimPlan(0.5, 1, 0.1);
  SimSettings s;
  s.log_hz = 300;  // 3.33 ms is not a multiple of 2 ms
  EXPECT_THROW(simulate(model_, params_, plan, s, {}, {}), SimInputError);
}

}  // namespace
}  // namespace tiltwing
