#include "render/flight_log.h"

#include <algorithm>
#include <vector>

namespace tiltwing {

namespace {
double lerp(const std::vector<double>& c, size_t i, double f) { return c[i] + f * (c[i + 1] - c[i]); }
}  // namespace

FlightSample sampleFlight(const FlightLog& log, double t, size_t* hint) {
  FlightSample s;
  const size_t n = log.size();
  if (n == 0) return s;
  size_t i = 0;
  double f = 0;
  if (n == 1 || t <= log.t.front()) {
    i = 0;
  } else if (t >= log.t.back()) {
    i = n - 2;
    f = 1;
  } else {
    // sequential playback moves forward a little per frame: walk from the hint, else bisect
    size_t k = hint ? std::min(*hint, n - 2) : 0;
    if (hint && log.t[k] <= t && t < log.t[k + 1]) {
      i = k;
    } else if (hint && k + 2 < n && log.t[k + 1] <= t && t < log.t[k + 2]) {
      i = k + 1;
    } else {
      i = static_cast<size_t>(std::upper_bound(log.t.begin(), log.t.end(), t) - log.t.begin()) - 1;
    }
    f = (t - log.t[i]) / (log.t[i + 1] - log.t[i]);
  }
  if (hint) *hint = i;
  if (n == 1) {
    f = 0;
    s.t = log.t[0];
    s.x = log.x[0], s.alt = log.alt[0], s.v = log.v[0], s.gamma = log.gamma[0], s.theta = log.theta[0];
    s.iw = log.iw[0], s.alpha = log.alpha[0], s.alpha_e = log.alpha_e[0], s.thrust = log.thrust[0];
    s.torque = log.torque[0], s.gamma_lo = log.gamma_lo[0], s.gamma_hi = log.gamma_hi[0];
    return s;
  }
  s.t = lerp(log.t, i, f);
  s.x = lerp(log.x, i, f);
  s.alt = lerp(log.alt, i, f);
  s.v = lerp(log.v, i, f);
  s.gamma = lerp(log.gamma, i, f);
  s.theta = lerp(log.theta, i, f);
  s.iw = lerp(log.iw, i, f);
  s.alpha = lerp(log.alpha, i, f);
  s.alpha_e = lerp(log.alpha_e, i, f);
  s.thrust = lerp(log.thrust, i, f);
  s.torque = lerp(log.torque, i, f);
  s.gamma_lo = lerp(log.gamma_lo, i, f);
  s.gamma_hi = lerp(log.gamma_hi, i, f);
  return s;
}

}  // namespace tiltwing
