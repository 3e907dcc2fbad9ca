#include "planner/plan_integrity.h"

#include <algorithm>
#include <cmath>

#include "common/format.h"
#include "planner/plan_csv.h"

namespace tiltwing {

PlanIntegrity measurePlanIntegrity(const Plan& p) {
  PlanIntegrity r;
  const size_t n = p.size();
  double weighted = 0;
  for (size_t k = 0; k + 1 < n; ++k) {
    const double dt = p.t[k + 1] - p.t[k];
    const double ds_dt = (p.s[k + 1] - p.s[k]) / dt;
    const double v = 0.5 * (p.v[k] + p.v[k + 1]);
    const double scale = std::max(ds_dt, v);
    // relative, so that it reads the same at hover speeds and at cruise; bounded by 1
    const double e = scale > 0 ? std::fabs(ds_dt - v) / scale : 0;
    weighted += e * dt;
    if (e > r.max_speed_residual) {
      r.max_speed_residual = e;
      r.worst_step = k;
    }
  }
  const double duration = p.t[n - 1] - p.t[0];
  r.mean_speed_residual = duration > 0 ? weighted / duration : 0;
  r.rows_per_s = duration > 0 ? static_cast<double>(n - 1) / duration : 0;
  return r;
}

std::vector<std::string> checkPlanIntegrity(const Plan& plan, const std::string& name,
                                            const PlanIntegrityLimits& lim) {
  const PlanIntegrity m = measurePlanIntegrity(plan);
  const double duration = plan.t.back() - plan.t.front();
  const std::string rows = strprintf("%zu rows over %g s of flight (t_s %g to %g)", plan.size(), duration,
                                     plan.t.front(), plan.t.back());
  // too few rows first: then the speeds of the few steps there are say little
  if (m.rows_per_s < lim.refuse_rows_per_s) {
    throw PlanFileError(strprintf("%s: %s: %.3g rows per second, fewer than the %g a plan needs (the simulator "
                                  "interpolates linearly between rows)",
                                  name.c_str(), rows.c_str(), m.rows_per_s, lim.refuse_rows_per_s));
  }
  if (m.mean_speed_residual > lim.refuse_mean_speed_residual) {
    const size_t k = m.worst_step;
    throw PlanFileError(strprintf(
        "%s: the plan contradicts itself: its s_m and t_s columns give a ground speed ds/dt that differs from its "
        "V_mps column by %.0f%% on average (more than the %.0f%% allowed; e.g. lines %zu-%zu: ds/dt = %g m/s, "
        "V = %g m/s); was a column rescaled or edited?",
        name.c_str(), 100 * m.mean_speed_residual, 100 * lim.refuse_mean_speed_residual, k + 2, k + 3,
        (plan.s[k + 1] - plan.s[k]) / (plan.t[k + 1] - plan.t[k]), 0.5 * (plan.v[k] + plan.v[k + 1])));
  }
  std::vector<std::string> warnings;
  if (m.mean_speed_residual > lim.warn_mean_speed_residual) {
    warnings.push_back(strprintf("%s: its ground speed ds/dt differs from its V_mps column by %.1f%% on average "
                                 "(the planner's plans: under 3%%)",
                                 name.c_str(), 100 * m.mean_speed_residual));
  }
  if (m.max_speed_residual > lim.warn_step_speed_residual) {
    const size_t k = m.worst_step;
    warnings.push_back(strprintf("%s:%zu-%zu: ds/dt = %g m/s but V = %g m/s on this step", name.c_str(), k + 2,
                                 k + 3, (plan.s[k + 1] - plan.s[k]) / (plan.t[k + 1] - plan.t[k]),
                                 0.5 * (plan.v[k] + plan.v[k + 1])));
  }
  if (m.rows_per_s < lim.warn_rows_per_s || plan.size() < lim.warn_rows) {
    warnings.push_back(strprintf("%s: %s: %.3g rows per second (a warning below %g per second or %zu rows; the "
                                 "planner writes about 50 per second)",
                                 name.c_str(), rows.c_str(), m.rows_per_s, lim.warn_rows_per_s, lim.warn_rows));
  }
  return warnings;
}

}  // namespace tiltwing
