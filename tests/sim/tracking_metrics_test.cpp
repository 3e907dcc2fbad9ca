// The metrics that judge a flight, on hand-built logs where the right answer is known: alpha_e is
// judged only where the wing carries load, speeds are judged over the ground, and the final speed is
// a mean over the last second.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "planner/aerodynamics.h"
#include "planner/aircraft_params.h"
#include "sim/tracking_metrics.h"

namespace tiltwing {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kRowDt = 0.01;  // 100 Hz, the default log rate

// a level plan at constant speed v for `duration` seconds, one point per 0.1 s
Plan levelPlan(double v, double duration) {
  Plan p;
  const size_t n = static_cast<size_t>(std::lround(duration / 0.1)) + 1;
  p.resize(n);
  for (size_t k = 0; k < n; ++k) {
    p.t[k] = 0.1 * static_cast<double>(k);
    p.s[k] = p.x[k] = v * p.t[k];
    p.v[k] = v;
    p.gamma_lo[k] = -1, p.gamma_hi[k] = 1;
  }
  return p;
}

// a log that flies `plan` exactly over the ground, in a steady horizontal wind wind_x (air speed
// v - wind_x), at thrust T and angle of attack alpha on every row
SimLog exactLog(const Plan& plan, const AircraftParams& p, double wind_x, double thrust, double alpha) {
  SimLog log;
  const double v = plan.v[0], duration = plan.t.back();
  const size_t n = static_cast<size_t>(std::lround(duration / kRowDt)) + 1;
  log.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double t = kRowDt * static_cast<double>(i);
    log.t[i] = t;
    log.x[i] = log.x_ref[i] = v * t;
    log.v_ref[i] = v;
    log.wind_x[i] = wind_x;
    log.v[i] = v - wind_x;
    log.alpha[i] = alpha;
    log.thrust[i] = thrust;
    log.alpha_e[i] = wingForces(p, log.v[i], alpha, thrust).alpha_e;
    log.gamma_lo[i] = -1, log.gamma_hi[i] = 1;
  }
  return log;
}

TrackingMetrics metricsOf(const Plan& plan, const SimLog& log, const AircraftParams& p,
                          const MetricSettings& ms = {}) {
  return computeTrackingMetrics(plan, log, kRowDt, 0, 0, 0, 0, p, ms);
}

double effectiveQ(const AircraftParams& p, double v, double alpha, double thrust) {
  const double ve = wingForces(p, v, alpha, thrust).ve;
  return 0.5 * p.rho * ve * ve;
}

TEST(TrackingMetrics, AlphaEIsJudgedOnlyWhereTheWingCarriesLoad) {
  const AircraftParams p;
  const double hover_thrust = p.mass * p.gravity;
  // hover at 0.5 m/s, alpha 75 deg (the forward transition's start): in the wake, alpha_e is small
  const Plan hover = levelPlan(0.5, 2);
  SimLog log = exactLog(hover, p, 0, hover_thrust, 75 * kDeg);
  const double hover_ae = std::abs(log.alpha_e[0]) / kDeg;
  ASSERT_LT(hover_ae, 5);
  ASSERT_GT(effectiveQ(p, 0.5, 75 * kDeg, hover_thrust), 600);  // m g / (A n) = 650 Pa

  // a thrust cut at hover: no wake, so alpha_e is the air-relative alpha, at 0.15 Pa
  const size_t cut = log.size() / 2;
  log.thrust[cut] = 0;
  log.alpha[cut] = 85 * kDeg;
  log.alpha_e[cut] = wingForces(p, log.v[cut], log.alpha[cut], 0).alpha_e;
  ASSERT_NEAR(log.alpha_e[cut] / kDeg, 85, 1e-9);
  ASSERT_LT(effectiveQ(p, 0.5, 85 * kDeg, 0), 0.2);
  TrackingMetrics m = metricsOf(hover, log, p);
  EXPECT_NEAR(m.max_alpha_e_deg, 85, 1e-9);             // every row
  EXPECT_NEAR(m.max_loaded_alpha_e_deg, hover_ae, 1e-9);  // the cut is not judged
  EXPECT_NEAR(m.low_q_fraction, 1.0 / static_cast<double>(log.size()), 1e-12);
  // judging every row (threshold 0) sees it again
  MetricSettings all;
  all.alpha_e_min_q_pa = 0;
  EXPECT_NEAR(metricsOf(hover, log, p, all).max_loaded_alpha_e_deg, 85, 1e-9);
  EXPECT_EQ(metricsOf(hover, log, p, all).low_q_fraction, 0);

  // the same alpha_e at cruise dynamic pressure (40 m/s, 980 Pa, thrust cut too) is judged
  const Plan cruise = levelPlan(40, 2);
  SimLog fast = exactLog(cruise, p, 0, 500, 5 * kDeg);
  fast.thrust[cut] = 0;
  fast.alpha[cut] = 85 * kDeg;
  fast.alpha_e[cut] = wingForces(p, fast.v[cut], fast.alpha[cut], 0).alpha_e;
  ASSERT_NEAR(fast.alpha_e[cut] / kDeg, 85, 1e-9);
  m = metricsOf(cruise, fast, p);
  EXPECT_NEAR(m.max_loaded_alpha_e_deg, 85, 1e-9);
  EXPECT_EQ(m.low_q_fraction, 0);

  // the threshold is on the effective dynamic pressure, the wake's included: at 0.5 m/s, a thrust
  // that brings q_e just above 20 Pa is judged, just below it is not
  const double t20 = (20 - 0.5 * p.rho * 0.25) * p.disk_area * p.prop_count;
  for (double f : {0.999, 1.001}) {
    SimLog edge = exactLog(hover, p, 0, hover_thrust, 75 * kDeg);
    edge.thrust[cut] = f * t20;
    edge.alpha_e[cut] = 30 * kDeg;  // a stand-in value: only the row's q_e decides whether it counts
    EXPECT_EQ(metricsOf(hover, edge, p).max_loaded_alpha_e_deg > 29, f > 1) << f;
  }
}

TEST(TrackingMetrics, ConstantWindShiftsAirSpeedButNotGroundSpeed) {
  const AircraftParams p;
  const Plan plan = levelPlan(20, 5);
  // the plan flown exactly over the ground into a 5 m/s headwind: 25 m/s through the air
  const SimLog log = exactLog(plan, p, -5, 1000, 5 * kDeg);
  const TrackingMetrics m = metricsOf(plan, log, p);
  EXPECT_NEAR(m.max_speed_err_mps, 5, 1e-9);
  EXPECT_NEAR(m.final_speed_err_mps, 5, 1e-9);
  EXPECT_LT(m.max_ground_speed_err_mps, 1e-9);
  EXPECT_LT(std::abs(m.final_ground_speed_err_mps), 1e-9);

  // the ground criterion still sees a tracking error: 1 m/s slow over the ground in the same wind
  SimLog slow = log;
  for (size_t i = 0; i < slow.size(); ++i) {
    slow.x[i] = 19 * slow.t[i];
    slow.v[i] = 24;
  }
  const TrackingMetrics s = metricsOf(plan, slow, p);
  EXPECT_NEAR(s.max_ground_speed_err_mps, 1, 1e-9);
  EXPECT_NEAR(s.final_ground_speed_err_mps, -1, 1e-9);
  EXPECT_NEAR(s.max_speed_err_mps, 4, 1e-9);
}

TEST(TrackingMetrics, GroundSpeedsAreCentralDifferencesOfThePositions) {
  // a climbing, accelerating track: x = 10 t + t^2, alt = 3 t; V_g = |(10 + 2 t, 3)|
  SimLog log;
  log.resize(201);
  for (size_t i = 0; i < log.size(); ++i) {
    const double t = kRowDt * static_cast<double>(i);
    log.t[i] = t;
    log.x[i] = 10 * t + t * t;
    log.alt[i] = 3 * t;
  }
  const std::vector<double> vg = groundSpeeds(log);
  ASSERT_EQ(vg.size(), log.size());
  for (size_t i = 1; i + 1 < log.size(); ++i) {
    // exact for a quadratic
    EXPECT_NEAR(vg[i], std::hypot(10 + 2 * log.t[i], 3), 1e-9) << i;
  }
  // one-sided at the ends: off by a dt / 2 in x', i.e. below 0.01 m/s here
  EXPECT_NEAR(vg.front(), std::hypot(10, 3), 0.01);
  EXPECT_NEAR(vg.back(), std::hypot(14, 3), 0.01);
}

TEST(TrackingMetrics, FinalSpeedIsAMeanOverTheLastSecond) {
  const AircraftParams p;
  const Plan plan = levelPlan(40, 5);
  const SimLog exact = exactLog(plan, p, 0, 500, 5 * kDeg);

  // a gust spike of 5 m/s in the air speed on the last row: the instantaneous air-relative final
  // speed fails +-1 m/s, the mean ground speed does not see it
  SimLog gust = exact;
  gust.v.back() += 5;
  TrackingMetrics m = metricsOf(plan, gust, p);
  EXPECT_NEAR(m.final_speed_err_mps, 5, 1e-9);
  EXPECT_LT(std::abs(m.final_ground_speed_err_mps), 1e-9);

  // a single-sample spike in the ground track: the last position 5 cm ahead, 5 m/s for one row.
  // Over the last second's 101 rows the mean moves by (5 + 2.5) / 101 m/s
  SimLog spike = exact;
  spike.x.back() += 0.05;
  m = metricsOf(plan, spike, p);
  EXPECT_NEAR(groundSpeeds(spike).back() - 40, 5, 1e-9);
  EXPECT_NEAR(m.final_ground_speed_err_mps, 7.5 / 101, 1e-9);
  EXPECT_LT(std::abs(m.final_ground_speed_err_mps), 0.1);
  // with no window (the last row only) the same spike fails
  MetricSettings instant;
  instant.final_speed_window_s = 0;
  EXPECT_NEAR(metricsOf(plan, spike, p, instant).final_ground_speed_err_mps, 5, 1e-9);

  // a sustained error over the last second is not filtered away: 2 m/s slow from t = 4 s on
  SimLog slow = exact;
  for (size_t i = 0; i < slow.size(); ++i) {
    if (slow.t[i] > 4) slow.x[i] = 40 * 4 + 38 * (slow.t[i] - 4);
  }
  m = metricsOf(plan, slow, p);
  EXPECT_NEAR(m.final_ground_speed_err_mps, -2 + 1.0 / 101, 1e-9);  // row t = 4 s straddles the kink
  EXPECT_NEAR(m.max_ground_speed_err_mps, 2, 1e-9);
}

}  // namespace
}  // namespace tiltwing
