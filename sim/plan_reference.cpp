#include "sim/plan_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tiltwing {

PlanReference::PlanReference(const Plan& plan) : plan_(plan), t_(plan.t) {
  const size_t n = plan.size();
  if (n < 2) throw std::invalid_argument("PlanReference: a plan needs at least 2 points");
  iw_rate_.resize(n);
  for (size_t k = 0; k + 1 < n; ++k) iw_rate_[k] = (plan.iw[k + 1] - plan.iw[k]) / (t_[k + 1] - t_[k]);
  iw_rate_[n - 1] = iw_rate_[n - 2];
}

ReferenceSample PlanReference::at(double t) const {
  const size_t n = t_.size();
  // segment k with t_k <= t < t_{k+1}
  size_t k = 0;
  double f = 0;
  if (t >= t_.back()) {
    k = n - 2;
    f = 1;
  } else if (t > t_.front()) {
    k = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    f = (t - t_[k]) / (t_[k + 1] - t_[k]);
  }
  auto lerp = [&](const std::vector<double>& c) { return c[k] + f * (c[k + 1] - c[k]); };
  ReferenceSample r;
  r.x = lerp(plan_.x);
  r.alt = lerp(plan_.alt);
  r.v = lerp(plan_.v);
  r.gamma = lerp(plan_.gamma);
  r.vx = r.v * std::cos(r.gamma);
  r.vz = r.v * std::sin(r.gamma);
  r.iw = lerp(plan_.iw);
  r.thrust = lerp(plan_.thrust);
  // the torque of step k; from the end on, the wing is held (no torque, no rate)
  const bool after = t >= t_.back();
  r.torque = after ? 0.0 : plan_.torque[k];
  r.iw_rate = after ? 0.0 : iw_rate_[k];
  return r;
}

}  // namespace tiltwing
