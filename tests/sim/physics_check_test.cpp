// Acceptance 2: the accelerations in sim.csv, by finite differences, agree with the paper's equations
// of motion (1)-(3) applied to the logged states and inputs (tests/sim/paper_reference.h, no sim code).
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "paper_reference.h"
#include "sim/aircraft_loader.h"
#include "sim/simulator.h"

namespace tiltwing {
namespace {

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

struct Residuals {
  double vdot_rms_g = 0;      // (1): RMS of dV/dt residual / g (air-relative, calm air only)
  double normal_rms_g = 0;    // (2): RMS of V dgamma/dt residual / g (calm air only)
  double accel_rms_g = 0;     // (1)-(2) in the world frame: RMS |a_fd - F/m| / g (any wind)
  double iw_rms = 0;          // (3): RMS of the i_w'' residual / (M_bar / J_w)
  size_t rows = 0;
};

// world-frame acceleration from the logged air-relative state and thrust: (1)-(2) as a force balance
void forceAccel(const SimLog& l, size_t k, double thrust, double a[2]) {
  const double v = l.v[k], g = l.gamma[k];
  const double alpha = l.iw[k] + l.theta[k] - l.gamma[k];  // (5), from the logged angles
  const ref::Wake w = ref::wake(v, alpha, thrust);
  const double axis = alpha + g;
  a[0] = (thrust * std::cos(axis) - w.lift * std::sin(g) - w.drag * std::cos(g)) / ref::kMass;
  a[1] = (thrust * std::sin(axis) + w.lift * std::cos(g) - w.drag * std::sin(g)) / ref::kMass - ref::kG;
}

Residuals check(const SimLog& l, bool calm) {
  Residuals r;
  double s_v = 0, s_n = 0, s_a = 0, s_i = 0;
  const size_t n = l.size();
  for (size_t k = 1; k + 1 < n; ++k) {
    const double h = l.t[k + 1] - l.t[k];
    // inputs are held over each log interval: T_{k-1} before row k, T_k after it
    if (calm) {
      const double tk = l.thrust[k], mk = l.torque[k];
      const ref::Rates r0 = ref::eom(l.v[k], l.gamma[k], l.iw[k] + l.theta[k] - l.gamma[k], tk, mk);
      const ref::Rates r1 = ref::eom(l.v[k + 1], l.gamma[k + 1], l.iw[k + 1] + l.theta[k + 1] - l.gamma[k + 1], tk, mk);
      const double vdot = (l.v[k + 1] - l.v[k]) / h;
      const double ndot = 0.5 * (l.v[k] + l.v[k + 1]) * (l.gamma[k + 1] - l.gamma[k]) / h;
      s_v += std::pow(vdot - 0.5 * (r0.vdot + r1.vdot), 2);
      s_n += std::pow(ndot - 0.5 * (l.v[k] * r0.gammadot + l.v[k + 1] * r1.gammadot), 2);
    }
    double a0[2], a1[2];
    forceAccel(l, k, l.thrust[k - 1], a0);
    forceAccel(l, k, l.thrust[k], a1);
    const double ax = (l.x[k + 1] - 2 * l.x[k] + l.x[k - 1]) / (h * h);
    const double az = (l.alt[k + 1] - 2 * l.alt[k] + l.alt[k - 1]) / (h * h);
    s_a += std::pow(ax - 0.5 * (a0[0] + a1[0]), 2) + std::pow(az - 0.5 * (a0[1] + a1[1]), 2);
    const double iwdd = (l.iw[k + 1] - 2 * l.iw[k] + l.iw[k - 1]) / (h * h);
    s_i += std::pow(iwdd - 0.5 * (l.torque[k - 1] + l.torque[k]) / ref::kJw, 2);
    ++r.rows;
  }
  r.vdot_rms_g = std::sqrt(s_v / r.rows) / ref::kG;
  r.normal_rms_g = std::sqrt(s_n / r.rows) / ref::kG;
  r.accel_rms_g = std::sqrt(s_a / r.rows) / ref::kG;
  r.iw_rms = std::sqrt(s_i / r.rows) / (ref::kMmax / ref::kJw);
  return r;
}

class PhysicsCheck : public ::testing::Test {
 protected:
  SimLog runAndReadBack(const Plan& plan, const WindSettings& w, const std::string& name) {
    const UniqueMjModel m = loadModel(kModel);
    const AircraftParams p = readAircraftParams(m.get(), kModel);
    SimSettings s;
    s.initial_tilt_rate = 0;
    const SimResult r = simulate(m.get(), p, plan, s, w, ControllerSettings{});
    EXPECT_EQ(r.status, SimStatus::Ok) << r.message;
    const std::string path = ::testing::TempDir() + name;
    writeSimCsv(r.log, path);
    return readSimCsv(path);  // check what the file says, at its precision
  }
};

void report(const char* name, const Residuals& r) {
  std::printf("%-30s %zu rows: dV/dt %.2e g, V dgamma/dt %.2e g, world accel %.2e g, i_w'' %.2e of M_bar/J_w\n",
              name, r.rows, r.vdot_rms_g, r.normal_rms_g, r.accel_rms_g, r.iw_rms);
}

TEST_F(PhysicsCheck, CalmAirMatchesEquationsOfMotion) {
  const SimLog l = runAndReadBack(ref::integratedPlan(0.5, 30, 30, 5, 0.02), {}, "physics_calm.csv");
  const Residuals r = check(l, true);
  report("integrated plan, calm, tvlqr", r);
  EXPECT_GT(r.rows, 3000u);
  EXPECT_LT(r.vdot_rms_g, 0.01);
  EXPECT_LT(r.normal_rms_g, 0.01);
  EXPECT_LT(r.accel_rms_g, 0.01);
  EXPECT_LT(r.iw_rms, 0.01);
}

TEST_F(PhysicsCheck, GustMatchesEquationsOfMotion) {
  WindSettings w;
  w.gust.enabled = true;
  w.gust.amplitude_mps = 5;
  w.gust.start_m = 150;
  const SimLog l = runAndReadBack(ref::integratedPlan(0.5, 30, 30, 5, 0.02), w, "physics_gust.csv");
  const Residuals r = check(l, false);
  report("integrated plan, 5 m/s gust", r);
  EXPECT_LT(r.accel_rms_g, 0.01);
  EXPECT_LT(r.iw_rms, 0.01);
}

TEST_F(PhysicsCheck, TurbulenceMatchesEquationsOfMotionWithinAFewPercent) {
  // Dryden w has a white-noise-driven slope: the wind is rough at its 100 Hz sampling, so a 10 ms
  // finite difference no longer sees the instantaneous force (here about 1.3% of g for light turbulence)
  WindSettings w;
  w.dryden.enabled = true;
  w.dryden.w20_mps = 7.7;
  const SimLog l = runAndReadBack(ref::integratedPlan(0.5, 30, 30, 5, 0.02), w, "physics_dryden.csv");
  const Residuals r = check(l, false);
  report("integrated plan, light Dryden", r);
  EXPECT_LT(r.accel_rms_g, 0.03);
  EXPECT_LT(r.iw_rms, 0.01);
}

TEST_F(PhysicsCheck, TheCheckCanFail) {
  // the same log judged with a 5% heavier aircraft must fail: the check is not vacuous
  SimLog l = runAndReadBack(ref::integratedPlan(0.5, 30, 30, 5, 0.02), {}, "physics_fail.csv");
  for (double& t : l.thrust) t *= 0.95;
  const Residuals r = check(l, true);
  report("thrust misread by 5%", r);
  EXPECT_GT(r.accel_rms_g, 0.01);
}

}  // namespace
}  // namespace tiltwing
