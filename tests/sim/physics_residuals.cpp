#include "physics_residuals.h"

#include <cmath>
#include <cstdio>

#include "paper_reference.h"

namespace tiltwing {
namespace ref {

namespace {

// world-frame acceleration from the logged air-relative state and thrust: (1)-(2) as a force balance
void forceAccel(const SimLog& l, size_t k, double thrust, double a[2]) {
  const double v = l.v[k], g = l.gamma[k];
  const double alpha = l.iw[k] + l.theta[k] - l.gamma[k];  // (5), from the logged angles
  const Wake w = wake(v, alpha, thrust);
  const double axis = alpha + g;
  a[0] = (thrust * std::cos(axis) - w.lift * std::sin(g) - w.drag * std::cos(g)) / kMass;
  a[1] = (thrust * std::sin(axis) + w.lift * std::cos(g) - w.drag * std::sin(g)) / kMass - kG;
}

}  // namespace

Residuals physicsResiduals(const SimLog& l, bool calm) {
  Residuals r;
  double s_v = 0, s_n = 0, s_a = 0, s_i = 0;
  const size_t n = l.size();
  for (size_t k = 1; k + 1 < n; ++k) {
    const double h = l.t[k + 1] - l.t[k];
    // inputs are held over each log interval: T_{k-1} before row k, T_k after it
    if (calm) {
      const double tk = l.thrust[k], mk = l.torque[k];
      const Rates r0 = eom(l.v[k], l.gamma[k], l.iw[k] + l.theta[k] - l.gamma[k], tk, mk);
      const Rates r1 = eom(l.v[k + 1], l.gamma[k + 1], l.iw[k + 1] + l.theta[k + 1] - l.gamma[k + 1], tk, mk);
      const double vdot = (l.v[k + 1] - l.v[k]) / h;
      const double ndot = 0.5 * (l.v[k] + l.v[k + 1]) * (l.gamma[k + 1] - l.gamma[k]) / h;
      s_v += std::pow(vdot - 0.5 * (r0.vdot + r1.vdot), 2);
      s_n += std::pow(ndot - 0.5 * (l.v[k] * r0.gammadot + l.v[k + 1] * r1.gammadot), 2);
    }
    double a0[2], a1[2];
    forceAccel(l, k, l.thrust[k - 1], a0);
    forceAccel(l, k, l.thrust[k], a1);
    const double ax = (l.x[k + 1] - 2 * l.x[k] + l.x[k - 1]) / (h * h);
    const double az = (l.alt[k + 1] - 2 * l.alt[k] + l.alt[k - 1]) / (h * h);
    s_a += std::pow(ax - 0.5 * (a0[0] + a1[0]), 2) + std::pow(az - 0.5 * (a0[1] + a1[1]), 2);
    ++r.rows;
    bool at_stop = false;
    for (size_t j = k - 1; j <= k + 1; ++j) {
      at_stop = at_stop || l.iw[j] < 0.5 * M_PI / 180 || l.iw[j] > 99.5 * M_PI / 180;
    }
    if (at_stop) {
      ++r.rows_at_stop;
      continue;
    }
    const double iwdd = (l.iw[k + 1] - 2 * l.iw[k] + l.iw[k - 1]) / (h * h);
    s_i += std::pow(iwdd - 0.5 * (l.torque[k - 1] + l.torque[k]) / kJw, 2);
  }
  r.vdot_rms_g = std::sqrt(s_v / r.rows) / kG;
  r.normal_rms_g = std::sqrt(s_n / r.rows) / kG;
  r.accel_rms_g = std::sqrt(s_a / r.rows) / kG;
  r.iw_rms = r.rows > r.rows_at_stop ? std::sqrt(s_i / (r.rows - r.rows_at_stop)) / (kMmax / kJw) : 0;
  return r;
}

void printResiduals(const char* name, const Residuals& r) {
  std::printf("%-30s %zu rows: dV/dt %.2e g, V dgamma/dt %.2e g, world accel %.2e g, i_w'' %.2e of M_bar/J_w"
              " (%zu rows on a tilt stop)\n",
              name, r.rows, r.vdot_rms_g, r.normal_rms_g, r.accel_rms_g, r.iw_rms, r.rows_at_stop);
}

}  // namespace ref
}  // namespace tiltwing
