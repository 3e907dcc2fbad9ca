#include "sim/tube_excursion.h"

#include <algorithm>
#include <cmath>

namespace tiltwing {

namespace {

constexpr double kDeg = 180.0 / M_PI;

double outside(double g, double lo, double hi) { return g < lo ? lo - g : g > hi ? g - hi : 0.0; }

}  // namespace

std::vector<double> groundFlightPathAngle(const SimLog& log) {
  const size_t n = log.size();
  std::vector<double> g;
  if (n < 2) return g;
  g.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    g[i] = std::atan2(log.alt[b] - log.alt[a], log.x[b] - log.x[a]);
  }
  return g;
}

TubeExcursion tubeExcursion(const SimLog& log, double min_ref_speed) {
  TubeExcursion e;
  const size_t n = std::min({log.size(), log.gamma_lo.size(), log.gamma_hi.size(), log.v_ref.size()});
  const std::vector<double> ground = groundFlightPathAngle(log);
  for (size_t i = 0; i < n; ++i) {
    if (log.v_ref[i] < min_ref_speed) continue;
    e.max_air_deg = std::max(e.max_air_deg, outside(log.gamma[i], log.gamma_lo[i], log.gamma_hi[i]) * kDeg);
    if (!ground.empty()) {
      e.max_ground_deg = std::max(e.max_ground_deg, outside(ground[i], log.gamma_lo[i], log.gamma_hi[i]) * kDeg);
    }
  }
  return e;
}

}  // namespace tiltwing
