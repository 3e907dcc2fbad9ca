// The refinement step of planTransition: Algorithm 1's plan as the start of the full-dynamics refinement.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "common/format.h"
#include "planner/planner.h"
#include "planner/planner_steps.h"

namespace tiltwing {

namespace {

constexpr double kDeg = 180.0 / M_PI;

}  // namespace

void refineStep(const AircraftParams& p, const Path& path, const BoundaryConditions& bc, const PlannerSettings& s,
                PlanResult* res, const PlanLog& log) {
  res->algorithm1_status = res->status;
  res->algorithm1_diagnosis = res->diagnosis;
  res->algorithm1_alt_gain = res->alt_gain;
  res->algorithm1_alt_drop = res->alt_drop;
  if (res->plan.size() > 2) res->algorithm1_residuals = dynamicsResiduals(p, res->plan);
  res->residuals = res->algorithm1_residuals;
  if (!s.refine.enabled || !usable(res->status)) return;

  RefineLimits lim;
  lim.alpha_e_max = s.tube.alpha_e_max;
  lim.v_min = s.p1.v_min;
  lim.time_weight = s.p1.time_weight;
  RefineResult r = refineTrajectory(p, path, bc, lim, s.refine, res->plan);
  res->time_total += r.time_s;
  if (log) {
    log(strprintf("refinement (full dynamics, %zu nodes): %s in %d %s iterations, objective %.6f (energy %.6f + "
                  "w_t x %.3f s) = %.4f x P1, plus path term %.3g and regularisation %.3g; max |alt - path| %.3f m, "
                  "%.3f s",
                  res->plan.size(), toString(r.status), r.iterations, s.refine.structured ? "structured IPM" : "IPOPT",
                  r.objective, r.energy_term, r.duration,
                  res->p1_objective > 0 ? r.objective / res->p1_objective : 0.0, r.path_term, r.regularisation,
                  r.max_path_dev, r.time_s));
  }
  res->status = r.status;
  res->diagnosis = r.diagnosis;
  if (!usable(r.status)) {
    res->refinement = std::move(r);
    return;  // never a silent fall-back to Algorithm 1's plan
  }
  res->refined = true;
  res->plan = std::move(r.plan);
  r.plan = Plan();
  res->refinement = std::move(r);
  res->residuals = res->refinement.residuals;
  planExtremes(res);
  if (log) {
    log(strprintf("refined plan: t_f %.2f s, altitude %+.2f / -%.2f m, max alpha_e %.2f deg, max T %.0f N, max |M| %.1f N m "
             "(%.0f%% of the time at its bound), residuals (1) %.2g g, (2) %.2g g, (3) %.2g M_bar RMS",
             res->duration, res->alt_gain, res->alt_drop, res->max_alpha_e * kDeg, res->max_thrust,
             res->refinement.max_torque, 100 * res->refinement.torque_saturation, res->residuals.accel_rms_g,
             res->residuals.normal_rms_g, res->residuals.torque_rms));
  }
}

}  // namespace tiltwing
