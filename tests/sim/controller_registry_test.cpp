// The controller interface and its registry: the built-in list, names from the registry, and a third
// controller added by one make function plus one registry entry, flown in a simulation.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "paper_reference.h"
#include "sim/aircraft_loader.h"
#include "sim/controller_registry.h"
#include "sim/simulator.h"

namespace tiltwing {
namespace {

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

// a trivial controller: the plan's thrust, and a tilt torque held at a constant the test can see
class ConstantTorqueController : public Controller {
 public:
  using Controller::Controller;
  static constexpr double kTorque = 3.5;  // [N m]
  bool design(const mjModel*, double, std::string*) override {
    designed = true;
    return true;
  }
  ControlInputs compute(double t, const mjData*) const override { return {reference().at(t).thrust, kTorque}; }
  bool designed = false;
};

std::unique_ptr<Controller> makeConstantTorque(const ControllerContext& c) {
  return std::make_unique<ConstantTorqueController>(c);
}

TEST(ControllerRegistry, ListsTheBuiltInControllersByName) {
  EXPECT_EQ(controllerNames(), "open_loop, tvlqr, plugin, mpc");
  ControllerType t;
  EXPECT_EQ(toString(t), std::string("tvlqr"));  // the default
  ASSERT_TRUE(parseControllerType("open_loop", &t));
  EXPECT_EQ(toString(t), std::string("open_loop"));
  ASSERT_TRUE(parseControllerType("mpc", &t));
  EXPECT_EQ(toString(t), std::string("mpc"));
  ASSERT_TRUE(parseControllerType("open_loop", &t));
  EXPECT_FALSE(parseControllerType("nmpc", &t));
  EXPECT_EQ(toString(t), std::string("open_loop"));  // unchanged on failure
}

TEST(ControllerRegistry, AThirdControllerIsOneMakeFunctionAndOneEntry) {
  const UniqueMjModel model = loadModel(kModel);
  const AircraftParams params = readAircraftParams(model.get(), kModel);
  ControllerRegistry registry = controllerRegistry();
  registry.push_back({"constant_torque", &makeConstantTorque});
  EXPECT_EQ(controllerNames(registry), "open_loop, tvlqr, plugin, mpc, constant_torque");

  const Plan plan = ref::trimPlan(20, 1, 0.1);
  SimSettings s;
  s.initial_tilt_rate = 0;
  ControllerSettings c;
  c.type.name = "constant_torque";
  const TrackingDesign design(model.get(), params, plan, s, c, registry);
  ASSERT_EQ(design.status(), SimStatus::Ok) << design.message();
  const auto* ctl = dynamic_cast<const ConstantTorqueController*>(&design.controller());
  ASSERT_NE(ctl, nullptr);
  EXPECT_TRUE(ctl->designed);

  Simulator sim(model.get(), s);
  SimResult r;
  sim.run(design, params, WindSettings{}, &r);
  ASSERT_EQ(r.status, SimStatus::Ok) << r.message;
  EXPECT_EQ(r.metrics.controller, "constant_torque");
  ASSERT_GT(r.log.size(), 2u);
  for (double m : r.log.torque) EXPECT_DOUBLE_EQ(m, ConstantTorqueController::kTorque);

  // the built-in registry does not know it
  EXPECT_THROW(TrackingDesign(model.get(), params, plan, s, c), SimInputError);
}

}  // namespace
}  // namespace tiltwing
