#include "sim/tracking_controller.h"

#include <algorithm>

namespace tiltwing {

Controller::Controller(const ControllerContext& c) : s_(c.settings), ref_(c.ref), ix_(c.ix) {
  controlRange(c.model, c.ix.act_thrust, &lo_[0], &hi_[0]);
  controlRange(c.model, c.ix.act_tilt, &lo_[1], &hi_[1]);
}

ControlCommand Controller::command(double t, const mjData* d, ControllerFlight* flight) const {
  const ReferenceSample r = ref_.at(t);
  const ControlInputs u = flight ? flight->compute(t, d) : compute(t, d);
  ControlCommand c;
  c.thrust_ff = r.thrust;
  c.torque_ff = r.torque;
  c.thrust = std::clamp(u.thrust, lo_[0], hi_[0]);
  c.torque = std::clamp(u.torque, lo_[1], hi_[1]);
  c.thrust_saturated = u.thrust < lo_[0] || u.thrust > hi_[0];
  c.torque_saturated = u.torque < lo_[1] || u.torque > hi_[1];
  return c;
}

}  // namespace tiltwing
