// open_loop: the plan's thrust and torque, with no feedback.
#include "sim/controller_registry.h"

namespace tiltwing {

namespace {

class OpenLoopController : public Controller {
 public:
  using Controller::Controller;
  bool design(const mjModel*, double, std::string*) override { return true; }
  ControlInputs compute(double t, const mjData*) const override {
    const ReferenceSample r = ref_.at(t);
    return {r.thrust, r.torque};
  }
};

}  // namespace

std::unique_ptr<Controller> makeOpenLoopController(const ControllerContext& c) {
  return std::make_unique<OpenLoopController>(c);
}

}  // namespace tiltwing
