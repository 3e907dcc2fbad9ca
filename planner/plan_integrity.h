// A plan's internal consistency, checked whenever plan.csv is read: its columns must agree with each
// other before any model is involved. A t_s column scaled by 1e-3 or a plan of two rows is not a
// transition, however well its cells parse. (How well the plan satisfies the equations of motion is
// a separate, model-based measure: sim/plan_consistency.h.)
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "planner/plan.h"

namespace tiltwing {

/// Thresholds of checkPlanIntegrity() (documented in docs/hardening.md, "Plans read from plan.csv").
struct PlanIntegrityLimits {
  // speed residual of a step: |ds/dt - (V_k + V_k+1)/2| / max(ds/dt, (V_k + V_k+1)/2), in [0, 1];
  // the shipped scenarios' plans: mean 0.003 to 0.026 (backward), largest step 0.12 (backward, near hover)
  double refuse_mean_speed_residual = 0.2;  // time-weighted mean above this: refused
  double warn_mean_speed_residual = 0.05;   // ... above this: a warning
  double warn_step_speed_residual = 0.5;    // one step above this: a warning naming its row
  // rows per second of flight, (rows - 1) / (t_last - t_first); the simulator interpolates between rows;
  // the shipped scenarios' plans have 49 to 56
  double refuse_rows_per_s = 2;  // below this: refused
  double warn_rows_per_s = 10;   // below this: a warning
  size_t warn_rows = 20;         // fewer rows than this: a warning, whatever their spacing
};

/// What checkPlanIntegrity() measured.
struct PlanIntegrity {
  double mean_speed_residual = 0;  // time-weighted over the steps
  double max_speed_residual = 0;
  size_t worst_step = 0;           // the step k (rows k, k+1) of the largest residual
  double rows_per_s = 0;
};

/// Measures a plan of at least 2 rows with s and t increasing.
PlanIntegrity measurePlanIntegrity(const Plan& plan);

/// Checks a plan read from `name` against `limits`: throws PlanFileError above a refusal threshold,
/// returns the warnings (each naming `name`) below it. Rows are named as plan.csv's lines (header = 1).
std::vector<std::string> checkPlanIntegrity(const Plan& plan, const std::string& name,
                                            const PlanIntegrityLimits& limits = PlanIntegrityLimits());

}  // namespace tiltwing
