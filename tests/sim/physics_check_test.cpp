// Acceptance 2: the accelerations in sim.csv, by finite differences, agree with the paper's equations
// of motion (1)-(3) applied to the logged states and inputs (tests/sim/paper_reference.h, no sim code).
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "paper_reference.h"
#include "physics_residuals.h"
#include "sim/aircraft_loader.h"
#include "sim/simulator.h"

namespace tiltwing {
namespace {

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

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


TEST_F(PhysicsCheck, CalmAirMatchesEquationsOfMotion) {
  const SimLog l = runAndReadBack(ref::integratedPlan(0.5, 30, 30, 5, 0.02), {}, "physics_calm.csv");
  const ref::Residuals r = ref::physicsResiduals(l, true);
  ref::printResiduals("integrated plan, calm, tvlqr", r);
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
  const ref::Residuals r = ref::physicsResiduals(l, false);
  ref::printResiduals("integrated plan, 5 m/s gust", r);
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
  const ref::Residuals r = ref::physicsResiduals(l, false);
  ref::printResiduals("integrated plan, light Dryden", r);
  EXPECT_LT(r.accel_rms_g, 0.03);
  EXPECT_LT(r.iw_rms, 0.01);
}

TEST_F(PhysicsCheck, TheCheckCanFail) {
  // the same log judged with a 5% heavier aircraft must fail: the check is not vacuous
  SimLog l = runAndReadBack(ref::integratedPlan(0.5, 30, 30, 5, 0.02), {}, "physics_fail.csv");
  for (double& t : l.thrust) t *= 0.95;
  const ref::Residuals r = ref::physicsResiduals(l, true);
  ref::printResiduals("thrust misread by 5%", r);
  EXPECT_GT(r.accel_rms_g, 0.01);
}

}  // namespace
}  // namespace tiltwing
