// A smooth forward transition made up for render tests and the benchmark (not a planner result):
// V 0.5 -> 40 m/s, i_w 80 -> 5 deg, a 3 m climb, thrust falling from hover to cruise.
#pragma once

#include <algorithm>
#include <cmath>

#include "planner/plan.h"
#include "render/flight_log.h"

namespace tiltwing {
namespace testing_flight {

inline double smooth(double u) { return u <= 0 ? 0 : u >= 1 ? 1 : u * u * (3 - 2 * u); }

/// The plan: n points over `duration` seconds.
inline Plan plan(double duration = 30, int n = 301) {
  Plan p;
  p.resize(static_cast<size_t>(n));
  const double d = M_PI / 180;
  double x = 0;
  for (int k = 0; k < n; ++k) {
    const double t = duration * k / (n - 1), u = t / duration;
    const double v = 0.5 + 39.5 * smooth(u);
    if (k > 0) x += 0.5 * (v + p.v[k - 1]) * (t - p.t[k - 1]);
    p.t[k] = t;
    p.v[k] = v;
    p.x[k] = x;
    p.s[k] = x;
    p.alt[k] = 1.5 * (1 - std::cos(M_PI * u));
    p.iw[k] = (80 - 75 * smooth(u * 1.2)) * d;
    p.alpha[k] = (5 - 3 * u) * d;
    p.thrust[k] = 7400 - 5900 * smooth(u * 1.1);
    p.torque[k] = 20 * std::sin(2 * M_PI * u);
  }
  for (int k = 0; k < n; ++k) {
    const int a = k > 0 ? k - 1 : 0, b = k + 1 < n ? k + 1 : n - 1;
    p.gamma[k] = std::atan2(p.alt[b] - p.alt[a], std::max(p.x[b] - p.x[a], 1e-6));
    p.gamma_ref[k] = p.gamma[k];
    const double w = (2.5 - 2.0 * k / (n - 1.0)) * d;  // a tube narrowing from 2.5 to 0.5 deg
    p.gamma_lo[k] = p.gamma[k] - w;
    p.gamma_hi[k] = p.gamma[k] + w;
    p.alpha_e[k] = p.alpha[k] + p.iw[k];
    p.tau[k] = p.thrust[k];
  }
  return p;
}

/// A simulated flight following the plan with a small, smooth tracking error, logged at 100 Hz.
inline FlightLog log(const Plan& p, double rate_hz = 100) {
  FlightLog l;
  const double duration = p.t.back();
  const size_t n = static_cast<size_t>(duration * rate_hz) + 1;
  l.resize(n);
  size_t j = 0;
  for (size_t i = 0; i < n; ++i) {
    const double t = duration * i / (n - 1);
    while (j + 2 < p.size() && p.t[j + 1] < t) ++j;
    const double f = std::clamp((t - p.t[j]) / (p.t[j + 1] - p.t[j]), 0.0, 1.0);
    auto at = [&](const std::vector<double>& c) { return c[j] + f * (c[j + 1] - c[j]); };
    const double e = std::sin(0.7 * t);
    l.t[i] = t;
    l.x[i] = at(p.x);
    l.alt[i] = at(p.alt) + 0.4 * e;
    l.v[i] = at(p.v) + 0.3 * e;
    l.gamma[i] = at(p.gamma);
    l.theta[i] = at(p.gamma) + at(p.alpha);
    l.iw[i] = at(p.iw) + 0.01 * e;
    l.alpha[i] = at(p.alpha);
    l.alpha_e[i] = at(p.alpha_e);
    l.thrust[i] = at(p.thrust) * (1 + 0.03 * e);
    l.torque[i] = at(p.torque) + 5 * e;
    l.thrust_ff[i] = at(p.thrust);
    l.torque_ff[i] = at(p.torque);
    l.x_ref[i] = at(p.x);
    l.alt_ref[i] = at(p.alt);
    l.v_ref[i] = at(p.v);
    l.iw_ref[i] = at(p.iw);
    l.gamma_lo[i] = at(p.gamma_lo);
    l.gamma_hi[i] = at(p.gamma_hi);
  }
  return l;
}

}  // namespace testing_flight
}  // namespace tiltwing
