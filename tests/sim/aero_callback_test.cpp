// The passive callback applies exactly the forces of sim/aerodynamics.h at the aero centre, and in
// snapshot states MuJoCo's accelerations agree with the paper's (1)-(3) evaluated independently.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "paper_reference.h"
#include "sim/aero_callback.h"
#include "sim/aircraft_loader.h"

namespace tiltwing {
namespace {

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

class AeroCallbackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = loadModel(kModel);
    d_.reset(mj_makeData(m_.get()));
    ctx_.params = readAircraftParams(m_.get(), kModel);
    ctx_.ids = findAircraftIndices(m_.get(), kModel);
  }
  // state: position (x, z), pitch, tilt, ground velocity (vx, vz), pitch and tilt rates; inputs T, M
  void setState(double x, double z, double theta, double iw, double vx, double vz, double dtheta, double diw,
                double thrust, double torque) {
    const AircraftIndices& ix = ctx_.ids;
    mj_resetData(m_.get(), d_.get());
    d_->qpos[ix.qpos_x] = x;
    d_->qpos[ix.qpos_z] = z;
    d_->qpos[ix.qpos_pitch] = theta;
    d_->qpos[ix.qpos_tilt] = iw;
    d_->qvel[ix.dof_x] = vx;
    d_->qvel[ix.dof_z] = vz;
    d_->qvel[ix.dof_pitch] = dtheta;
    d_->qvel[ix.dof_tilt] = diw;
    d_->ctrl[ix.act_thrust] = thrust;
    d_->ctrl[ix.act_tilt] = torque;
    d_->ctrl[ix.act_pitch] = torque;  // the simulator's pitch-hold feedforward
  }
  UniqueMjModel m_;
  UniqueMjData d_;
  AeroContext ctx_;
};

TEST_F(AeroCallbackTest, AppliesExactlyTheAerodynamicForces) {
  AeroCallbackGuard guard(&ctx_);
  setState(10, 3, 0.02, 0.5, 18, 1.5, 0.1, -0.05, 2500, 20);
  mj_forward(m_.get(), d_.get());
  double wind[2];
  const AeroState a = evaluateAero(m_.get(), d_.get(), ctx_, wind);
  const AeroState expect = liftDragWorld(ctx_.params, std::hypot(18, 1.5), std::atan2(1.5, 18),
                                         0.02 + 0.5 - std::atan2(1.5, 18), 2500);
  EXPECT_NEAR(a.force[0], expect.force[0], 1e-9);
  EXPECT_NEAR(a.force[1], expect.force[1], 1e-9);
  const AircraftIndices& ix = ctx_.ids;
  // the model has no springs or dampers: qfrc_passive is the callback's force mapped by J^T
  EXPECT_NEAR(d_->qfrc_passive[ix.dof_x], a.force[0], 1e-9);
  EXPECT_NEAR(d_->qfrc_passive[ix.dof_z], a.force[1], 1e-9);
  EXPECT_NEAR(d_->qfrc_passive[ix.dof_pitch], 0, 1e-9);  // applied on the pitch axis
  EXPECT_NEAR(d_->qfrc_passive[ix.dof_tilt], 0, 1e-9);   // and on the hinge
  // persistent applied forces stay untouched
  for (int i = 0; i < 6 * m_->nbody; ++i) EXPECT_EQ(d_->xfrc_applied[i], 0);
}

TEST_F(AeroCallbackTest, GuardRestoresThePreviousCallback) {
  static int calls = 0;
  mjfGeneric dummy = [](const mjModel*, mjData*) { ++calls; };
  mjcb_passive = dummy;
  {
    AeroCallbackGuard guard(&ctx_);
    EXPECT_NE(mjcb_passive, dummy);
    {
      AeroContext other = ctx_;
      AeroCallbackGuard inner(&other);
    }
    setState(0, 0, 0, 1.0, 5, 0, 0, 0, 4000, 0);
    mj_forward(m_.get(), d_.get());
    EXPECT_NE(d_->qfrc_passive[ctx_.ids.dof_z], 0);
    EXPECT_EQ(calls, 0);
  }
  EXPECT_EQ(mjcb_passive, dummy);
  mj_forward(m_.get(), d_.get());
  EXPECT_EQ(calls, 1);
  mjcb_passive = nullptr;
}

TEST_F(AeroCallbackTest, NoCallbackMeansNoAerodynamics) {
  ASSERT_EQ(mjcb_passive, nullptr);
  setState(0, 0, 0, 1.0, 20, 0, 0, 0, 4000, 0);
  mj_forward(m_.get(), d_.get());
  for (int i = 0; i < m_->nv; ++i) EXPECT_EQ(d_->qfrc_passive[i], 0);
}

// snapshot states (theta = 0, theta' = 0): V, gamma, i_w, T, M
struct Snapshot {
  double v, gamma, iw, thrust, torque, diw;
};

TEST_F(AeroCallbackTest, AccelerationsMatchThePapersEquationsOfMotion) {
  AeroCallbackGuard guard(&ctx_);
  const Snapshot cases[] = {
      {0.5, 0.0, 85 * M_PI / 180, 7200, 0, 0},          // hover-like start of the forward transition
      {12, 0.05, 40 * M_PI / 180, 4000, -50, -0.1},     // mid transition, climbing, max nose-down torque
      {38, -0.02, 3 * M_PI / 180, 900, 50, 0.02},       // near cruise, descending
      {25, 0.6, 20 * M_PI / 180, 8855, 10, 0.3},        // steep climb at full thrust
  };
  const AircraftIndices& ix = ctx_.ids;
  for (const auto& c : cases) {
    setState(3, -2, 0, c.iw, c.v * std::cos(c.gamma), c.v * std::sin(c.gamma), 0, c.diw, c.thrust, c.torque);
    mj_forward(m_.get(), d_.get());
    const ref::Rates r = ref::eom(c.v, c.gamma, c.iw - c.gamma, c.thrust, c.torque);
    double a[2];
    ref::cartesian(c.v, c.gamma, r.vdot, r.gammadot, a);
    EXPECT_NEAR(d_->qacc[ix.dof_x], a[0], 1e-9 * (1 + std::abs(a[0]))) << "V = " << c.v;
    EXPECT_NEAR(d_->qacc[ix.dof_z], a[1], 1e-9 * (1 + std::abs(a[1]))) << "V = " << c.v;
    EXPECT_NEAR(d_->qacc[ix.dof_tilt], r.iwddot, 1e-12) << "V = " << c.v;
    EXPECT_NEAR(d_->qacc[ix.dof_pitch], 0, 1e-12);
    // and in the paper's polar form
    const double g = c.gamma;
    EXPECT_NEAR(d_->qacc[ix.dof_x] * std::cos(g) + d_->qacc[ix.dof_z] * std::sin(g), r.vdot, 1e-9);
    EXPECT_NEAR((-d_->qacc[ix.dof_x] * std::sin(g) + d_->qacc[ix.dof_z] * std::cos(g)) / c.v, r.gammadot,
                1e-9 * (1 + std::abs(r.gammadot)));
  }
}

TEST_F(AeroCallbackTest, PitchedFuselageKeepsTranslationOnThePointMassModel) {
  // with theta != 0 the angle of attack is i_w + theta - gamma (5); translation stays (1)-(2)
  AeroCallbackGuard guard(&ctx_);
  const double theta = 0.01, iw = 0.3, v = 20, gamma = 0.1, thrust = 3000;
  setState(0, 0, theta, iw, v * std::cos(gamma), v * std::sin(gamma), 0.05, 0, thrust, 0);
  mj_forward(m_.get(), d_.get());
  const ref::Rates r = ref::eom(v, gamma, iw + theta - gamma, thrust, 0);
  double a[2];
  ref::cartesian(v, gamma, r.vdot, r.gammadot, a);
  EXPECT_NEAR(d_->qacc[ctx_.ids.dof_x], a[0], 1e-9 * (1 + std::abs(a[0])));
  EXPECT_NEAR(d_->qacc[ctx_.ids.dof_z], a[1], 1e-9 * (1 + std::abs(a[1])));
  // the pitch hold: I_f theta'' = -kp theta - kd theta' with I_f = 1500, kp = 96000, kd = 24000
  EXPECT_NEAR(d_->qacc[ctx_.ids.dof_pitch], (-96000 * theta - 24000 * 0.05) / 1500, 1e-9);
}

TEST_F(AeroCallbackTest, WindEntersAsAirRelativeVelocity) {
  WindSettings ws;
  ws.constant_mps[0] = -6;  // headwind
  ws.constant_mps[1] = 2;   // updraft
  WindField wind(ws);
  wind.reset(0, 20, 0);
  ctx_.wind = &wind;
  AeroCallbackGuard guard(&ctx_);
  setState(0, 0, 0, 0.2, 14, 0, 0, 0, 1500, 0);
  mj_forward(m_.get(), d_.get());
  // ground velocity (14, 0) in wind (-6, 2): air-relative (20, -2)
  const double v = std::hypot(20, -2), gamma = std::atan2(-2, 20);
  const AeroState e = liftDragWorld(ctx_.params, v, gamma, 0.2 - gamma, 1500);
  EXPECT_NEAR(d_->qfrc_passive[ctx_.ids.dof_x], e.force[0], 1e-9);
  EXPECT_NEAR(d_->qfrc_passive[ctx_.ids.dof_z], e.force[1], 1e-9);
}

}  // namespace
}  // namespace tiltwing
