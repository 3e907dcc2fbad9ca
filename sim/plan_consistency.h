// How well a plan satisfies the paper's equations of motion (1)-(2) on its own, in time: a plan whose
// speed profile its thrust cannot produce cannot be tracked by any controller, and this says so.
#pragma once

#include "planner/aircraft_params.h"
#include "planner/plan.h"

namespace tiltwing {

/// RMS and worst residuals of (1) and (2) over the plan's steps, by finite differences of V and gamma
/// against the right-hand sides at the step's start (inputs of step k), in units of g.
struct PlanConsistency {
  double vdot_rms_g = 0, vdot_max_g = 0;      // (1): dV/dt - (T cos a - D - m g sin gamma)/m
  double normal_rms_g = 0, normal_max_g = 0;  // (2): V dgamma/dt - (T sin a + L - m g cos gamma)/m
  double t_vdot_max = 0;                      // time of the worst (1) residual [s]
};

/// Residuals of a plan (time weighted over its steps).
PlanConsistency planConsistency(const AircraftParams& p, const Plan& plan);

}  // namespace tiltwing
