#include "sim/plan_consistency.h"

#include "planner/refinement.h"

namespace tiltwing {

PlanConsistency planConsistency(const AircraftParams& p, const Plan& plan) {
  // one measure for the planner's summary and the simulator's: the plan's own discretisation
  const DynamicsResiduals r = dynamicsResiduals(p, plan);
  PlanConsistency c;
  c.vdot_rms_g = r.accel_rms_g;
  c.vdot_max_g = r.accel_max_g;
  c.normal_rms_g = r.normal_rms_g;
  c.normal_max_g = r.normal_max_g;
  c.torque_rms = r.torque_rms;
  return c;
}

}  // namespace tiltwing
