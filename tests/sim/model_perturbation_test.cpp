// Each model perturbation is really applied to the simulated plant: a heavier aircraft needs more
// thrust to hover, a stiffer wing turns slower, a lower thrust limit clamps, scaled coefficients
// scale the callback's lift and drag; and a perturbed plant flies differently through Simulator.
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "paper_reference.h"
#include "sim/aero_callback.h"
#include "sim/aircraft_loader.h"
#include "sim/model_perturbation.h"
#include "sim/simulator.h"

namespace tiltwing {
namespace {

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

class PerturbationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    nominal_ = loadModel(kModel);
    plant_.reset(mj_copyModel(nullptr, nominal_.get()));
    d_.reset(mj_makeData(plant_.get()));
    params_ = readAircraftParams(nominal_.get(), kModel);
    ix_ = findAircraftIndices(nominal_.get(), kModel);
  }
  // the perturbed plant and the aerodynamic parameters its callback uses
  AeroContext perturb(const ModelPerturbation& p) {
    applyPerturbation(nominal_.get(), p, plant_.get());
    AeroContext ctx;
    ctx.params = perturbParams(params_, p);
    ctx.ids = ix_;
    return ctx;
  }
  // qacc after mj_forward with the plant at (iw, ground velocity vx, vz) and inputs T, M
  void forward(const AeroContext& ctx, double iw, double vx, double vz, double thrust, double torque) {
    AeroCallbackGuard guard(&ctx);
    mj_resetData(plant_.get(), d_.get());
    d_->qpos[ix_.qpos_tilt] = iw;
    d_->qvel[ix_.dof_x] = vx;
    d_->qvel[ix_.dof_z] = vz;
    d_->ctrl[ix_.act_thrust] = thrust;
    d_->ctrl[ix_.act_tilt] = torque;
    d_->ctrl[ix_.act_pitch] = torque;
    mj_forward(plant_.get(), d_.get());
  }
  // thrust for zero vertical acceleration at hover attitude (i_w = 90 deg, at rest): at V = 0 the
  // wake's forces are linear in T, so two evaluations give it exactly
  double hoverTrimThrust(const AeroContext& ctx) {
    forward(ctx, M_PI / 2, 0, 0, 0, 0);
    const double a0 = d_->qacc[ix_.dof_z];
    forward(ctx, M_PI / 2, 0, 0, 8000, 0);
    const double a1 = d_->qacc[ix_.dof_z];
    const double t = -a0 * 8000 / (a1 - a0);
    forward(ctx, M_PI / 2, 0, 0, t, 0);
    EXPECT_NEAR(d_->qacc[ix_.dof_z], 0, 1e-9);
    return t;
  }
  UniqueMjModel nominal_, plant_;
  UniqueMjData d_;
  AircraftParams params_;
  AircraftIndices ix_;
};

TEST_F(PerturbationTest, HeavierAircraftNeedsProportionallyMoreHoverThrust) {
  const double t0 = hoverTrimThrust(perturb({}));
  ModelPerturbation p;
  p.mass = 1.1;
  const double t1 = hoverTrimThrust(perturb(p));
  EXPECT_GT(t0, 7000);  // about m g plus the wake's drag
  EXPECT_NEAR(t1 / t0, 1.1, 1e-9);
  // the model itself is heavier: the loader reads 1.1 m back from the mass matrix
  const AircraftParams read = readAircraftParams(plant_.get(), "perturbed");
  EXPECT_NEAR(read.mass, 1.1 * params_.mass, 1e-9);
  EXPECT_NEAR(read.wing_inertia, params_.wing_inertia, 1e-9);
}

TEST_F(PerturbationTest, StifferWingTurnsSlowerUnderTheSameTorque) {
  const AeroContext nominal = perturb({});
  forward(nominal, 0.5, 10, 0, 2000, 40);
  const double acc0 = d_->qacc[ix_.dof_tilt];
  ModelPerturbation p;
  p.wing_inertia = 1.1;
  const AeroContext ctx = perturb(p);
  forward(ctx, 0.5, 10, 0, 2000, 40);
  EXPECT_NEAR(acc0, 40 / params_.wing_inertia, 1e-9);  // J_w i_w'' = M (3)
  EXPECT_NEAR(d_->qacc[ix_.dof_tilt], acc0 / 1.1, 1e-9);
  EXPECT_NEAR(readAircraftParams(plant_.get(), "perturbed").wing_inertia, 1.1 * params_.wing_inertia, 1e-9);
  EXPECT_NEAR(ctx.params.wing_inertia, 1.1 * params_.wing_inertia, 1e-9);
}

TEST_F(PerturbationTest, LowerThrustLimitClampsTheActuatorAndTheWake) {
  ModelPerturbation p;
  p.thrust_limit = 0.9;
  const AeroContext ctx = perturb(p);
  EXPECT_NEAR(plant_->actuator_ctrlrange[2 * ix_.act_thrust + 1], 0.9 * 8855, 1e-9);
  EXPECT_EQ(plant_->actuator_ctrlrange[2 * ix_.act_thrust], nominal_->actuator_ctrlrange[2 * ix_.act_thrust]);
  forward(ctx, M_PI / 2, 0, 0, 8855, 0);
  EXPECT_NEAR(d_->actuator_force[ix_.act_thrust], 0.9 * 8855, 1e-9);
  // the aerodynamics see the clamped thrust too
  double wind[2];
  const AeroState a = evaluateAero(plant_.get(), d_.get(), ctx, wind);
  forward(ctx, M_PI / 2, 0, 0, 0.9 * 8855, 0);
  const AeroState b = evaluateAero(plant_.get(), d_.get(), ctx, wind);
  EXPECT_NEAR(a.drag, b.drag, 1e-9);
  EXPECT_NEAR(ctx.params.thrust_max, 0.9 * params_.thrust_max, 1e-9);
}

TEST_F(PerturbationTest, CoefficientFactorsScaleTheCallbacksLiftAndDrag) {
  // level flight at 20 m/s: lift is +z, drag is -x, so qfrc_passive separates them
  const AeroContext nominal = perturb({});
  forward(nominal, 0.2, 20, 0, 1500, 0);
  const double lift0 = d_->qfrc_passive[ix_.dof_z], drag0 = -d_->qfrc_passive[ix_.dof_x];
  ASSERT_GT(lift0, 1000);
  ASSERT_GT(drag0, 10);
  ModelPerturbation lift;
  lift.lift = 1.1;
  forward(perturb(lift), 0.2, 20, 0, 1500, 0);
  EXPECT_NEAR(d_->qfrc_passive[ix_.dof_z], 1.1 * lift0, 1e-9 * lift0);
  EXPECT_NEAR(-d_->qfrc_passive[ix_.dof_x], drag0, 1e-9 * drag0);
  ModelPerturbation drag;
  drag.drag = 1.1;
  forward(perturb(drag), 0.2, 20, 0, 1500, 0);
  EXPECT_NEAR(d_->qfrc_passive[ix_.dof_z], lift0, 1e-9 * lift0);
  EXPECT_NEAR(-d_->qfrc_passive[ix_.dof_x], 1.1 * drag0, 1e-9 * drag0);
}

TEST_F(PerturbationTest, ApplyingAgainStartsFromTheNominalModel) {
  ModelPerturbation p;
  p.mass = 1.2;
  p.wing_inertia = 0.8;
  p.thrust_limit = 0.9;
  perturb(p);
  perturb(p);  // the same factors again: not 1.44
  EXPECT_NEAR(readAircraftParams(plant_.get(), "perturbed").mass, 1.2 * params_.mass, 1e-9);
  perturb({});
  for (int b = 0; b < nominal_->nbody; ++b) EXPECT_EQ(plant_->body_mass[b], nominal_->body_mass[b]);
  for (int i = 0; i < 3 * nominal_->nbody; ++i) EXPECT_EQ(plant_->body_inertia[i], nominal_->body_inertia[i]);
  EXPECT_EQ(plant_->actuator_ctrlrange[2 * ix_.act_thrust + 1], nominal_->actuator_ctrlrange[2 * ix_.act_thrust + 1]);
  ModelPerturbation bad;
  bad.drag = 0;
  EXPECT_THROW(perturb(bad), std::invalid_argument);
  EXPECT_EQ(describePerturbation(p), "mass x1.2, J_w x0.8, T_bar x0.9");
}

TEST_F(PerturbationTest, SimulatorFliesThePerturbedPlantWithTheNominalDesign) {
  // a level trim plan at 20 m/s, open loop: the nominal plant holds it, a 10% heavier one sinks
  const Plan plan = ref::trimPlan(20, 4, 0.05);
  SimSettings s;
  s.initial_tilt_rate = 0;
  ControllerSettings c;
  c.type = ControllerType{"open_loop"};
  const TrackingDesign design(nominal_.get(), params_, plan, s, c);
  ASSERT_EQ(design.status(), SimStatus::Ok);
  Simulator sim(nominal_.get(), s);
  SimResult nominal, heavy;
  sim.run(design, params_, {}, &nominal);
  ModelPerturbation p;
  p.mass = 1.1;
  applyPerturbation(nominal_.get(), p, sim.plant());
  sim.run(design, perturbParams(params_, p), {}, &heavy);
  ASSERT_EQ(nominal.status, SimStatus::Ok);
  ASSERT_EQ(heavy.status, SimStatus::Ok);
  EXPECT_LT(nominal.metrics.max_alt_dev_m, 0.01);
  // 10% of the weight unbalanced, 0.09 g at first; the growing angle of attack then adds lift, so
  // the sink is 2.1 m after 4 s rather than the 7 m of a constant 0.09 g
  EXPECT_LT(heavy.log.alt.back(), -1.5);
  EXPECT_GT(heavy.metrics.max_alt_dev_m, 100 * nominal.metrics.max_alt_dev_m);
  // the same workspace, back to nominal, reproduces the first run exactly
  applyPerturbation(nominal_.get(), {}, sim.plant());
  SimResult again;
  sim.run(design, params_, {}, &again);
  EXPECT_EQ(again.log.alt, nominal.log.alt);
  EXPECT_EQ(again.log.v, nominal.log.v);
}

TEST_F(PerturbationTest, ConcurrentSimulationsMatchSequentialOnes) {
  // the aerodynamic context and MuJoCo's hooks are per thread: two plants flown at once, in
  // different wind, each give exactly what they give alone
  const Plan plan = ref::trimPlan(20, 8, 0.05);  // long enough for the two runs to overlap
  SimSettings s;
  s.initial_tilt_rate = 0;
  const TrackingDesign design(nominal_.get(), params_, plan, s, ControllerSettings{});
  ASSERT_EQ(design.status(), SimStatus::Ok);
  ModelPerturbation p[2];
  p[1].mass = 1.1;
  p[1].lift = 0.9;
  WindSettings w[2];
  w[0].gust.enabled = true;
  w[1].dryden.enabled = true;
  SimResult alone[2], together[2];
  for (int k = 0; k < 2; ++k) {
    Simulator sim(nominal_.get(), s);
    applyPerturbation(nominal_.get(), p[k], sim.plant());
    sim.run(design, perturbParams(params_, p[k]), w[k], &alone[k]);
  }
  std::vector<std::thread> threads;
  for (int k = 0; k < 2; ++k) {
    threads.emplace_back([&, k] {
      Simulator sim(nominal_.get(), s);
      applyPerturbation(nominal_.get(), p[k], sim.plant());
      sim.run(design, perturbParams(params_, p[k]), w[k], &together[k]);
    });
  }
  for (auto& t : threads) t.join();
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(together[k].status, SimStatus::Ok) << together[k].message;
    EXPECT_EQ(together[k].log.alt, alone[k].log.alt);
    EXPECT_EQ(together[k].log.v, alone[k].log.v);
  }
  EXPECT_NE(alone[0].log.alt, alone[1].log.alt);
}

}  // namespace
}  // namespace tiltwing
