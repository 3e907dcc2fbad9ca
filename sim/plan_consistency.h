// How well a plan satisfies the paper's equations of motion (1)-(2) on its own, in time: a plan whose
// speed profile its thrust cannot produce cannot be tracked by any controller, and this says so.
#pragma once

#include "planner/aircraft_params.h"
#include "planner/plan.h"

namespace tiltwing {

/// RMS and worst residuals of (1) and (2) over the plan's steps in units of g, and of (3) in M_bar, in the
/// plan's own discretisation (trapezoidal rule with the thrust linear between points, torque held per step).
struct PlanConsistency {
  double vdot_rms_g = 0, vdot_max_g = 0;      // (1): dV/dt - (T cos a - D - m g sin gamma)/m
  double normal_rms_g = 0, normal_max_g = 0;  // (2): V dgamma/dt - (T sin a + L - m g cos gamma)/m
  double torque_rms = 0;                      // (3): J_w d2 i_w/dt2 - M, over M_bar
};

/// Residuals of a plan (time weighted over its steps).
PlanConsistency planConsistency(const AircraftParams& p, const Plan& plan);

}  // namespace tiltwing
