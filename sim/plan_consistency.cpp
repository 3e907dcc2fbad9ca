#include "sim/plan_consistency.h"

#include <algorithm>
#include <cmath>

#include "planner/aerodynamics.h"

namespace tiltwing {

PlanConsistency planConsistency(const AircraftParams& p, const Plan& plan) {
  PlanConsistency c;
  double s_v = 0, s_n = 0, total = 0;
  const double mg = p.mass * p.gravity;
  for (size_t k = 0; k + 1 < plan.size(); ++k) {
    const double dt = plan.t[k + 1] - plan.t[k];
    const double v = plan.v[k], g = plan.gamma[k], a = plan.alpha[k], t = plan.thrust[k];
    const WingForces w = wingForces(p, v, a, t);
    const double vdot = (t * std::cos(a) - w.drag - mg * std::sin(g)) / p.mass;
    const double ndot = (t * std::sin(a) + w.lift - mg * std::cos(g)) / p.mass;  // V gamma'
    const double ev = ((plan.v[k + 1] - v) / dt - vdot) / p.gravity;
    const double en = (v * (plan.gamma[k + 1] - g) / dt - ndot) / p.gravity;
    s_v += ev * ev * dt;
    s_n += en * en * dt;
    total += dt;
    if (std::abs(ev) > c.vdot_max_g) {
      c.vdot_max_g = std::abs(ev);
      c.t_vdot_max = plan.t[k];
    }
    c.normal_max_g = std::max(c.normal_max_g, std::abs(en));
  }
  if (total > 0) {
    c.vdot_rms_g = std::sqrt(s_v / total);
    c.normal_rms_g = std::sqrt(s_n / total);
  }
  return c;
}

}  // namespace tiltwing
