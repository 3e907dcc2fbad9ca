#include "paper_reference.h"

#include <algorithm>

namespace tiltwing {
namespace ref {

bool levelTrim(double v, double vdot, double* thrust, double* alpha) {
  // residuals of (1) and (2) with gamma = 0: T cos a - D - m vdot = 0, T sin a + L - m g = 0
  double t = *thrust, a = *alpha;
  auto res = [&](double tt, double aa, double r[2]) {
    const Wake w = wake(v, aa, tt);
    r[0] = tt * std::cos(aa) - w.drag - kMass * vdot;
    r[1] = tt * std::sin(aa) + w.lift - kMass * kG;
  };
  for (int it = 0; it < 100; ++it) {
    double r[2], rt[2], ra[2];
    res(t, a, r);
    if (std::abs(r[0]) + std::abs(r[1]) < 1e-9) {
      *thrust = t;
      *alpha = a;
      return true;
    }
    const double ht = 1e-3, ha = 1e-7;
    res(t + ht, a, rt);
    res(t, a + ha, ra);
    const double j00 = (rt[0] - r[0]) / ht, j01 = (ra[0] - r[0]) / ha;
    const double j10 = (rt[1] - r[1]) / ht, j11 = (ra[1] - r[1]) / ha;
    const double det = j00 * j11 - j01 * j10;
    double dt = (r[0] * j11 - r[1] * j01) / det;
    double da = (j00 * r[1] - j10 * r[0]) / det;
    // damped steps keep the iterate in a sane range
    dt = std::clamp(dt, -2000.0, 2000.0);
    da = std::clamp(da, -0.2, 0.2);
    t -= dt;
    a -= da;
  }
  return false;
}

namespace {

struct State {
  double x, z, v, gamma, iw, rate;
};

State deriv(const State& s, double thrust, double torque) {
  const Rates r = eom(s.v, s.gamma, s.iw - s.gamma, thrust, torque);
  return {s.v * std::cos(s.gamma), s.v * std::sin(s.gamma), r.vdot, r.gammadot, s.rate, r.iwddot};
}

State axpy(const State& s, double h, const State& k) {
  return {s.x + h * k.x, s.z + h * k.z, s.v + h * k.v, s.gamma + h * k.gamma, s.iw + h * k.iw, s.rate + h * k.rate};
}

void pushRow(Plan& p, double t, const State& s, double thrust, double torque) {
  const double alpha = s.iw - s.gamma;
  const double s_prev = p.s.empty() ? 0.0 : p.s.back();
  const double ds = p.s.empty() ? 0.0 : std::hypot(s.x - p.x.back(), s.z - p.alt.back());
  p.s.push_back(s_prev + ds);
  p.t.push_back(t);
  p.x.push_back(s.x);
  p.alt.push_back(s.z);
  p.v.push_back(s.v);
  p.gamma.push_back(s.gamma);
  p.gamma_ref.push_back(0);
  p.gamma_lo.push_back(s.gamma - 0.5 * M_PI / 180);
  p.gamma_hi.push_back(s.gamma + 0.5 * M_PI / 180);
  p.iw.push_back(s.iw);
  p.alpha.push_back(alpha);
  p.alpha_e.push_back(wake(s.v, alpha, thrust).alpha_e);
  p.thrust.push_back(thrust);
  p.torque.push_back(torque);
  const double lam = kA1 / kB1, kappa = kS / (kA * kN) * (kA0 - lam * kB0);
  p.tau.push_back(thrust * (std::cos(alpha) + lam * std::sin(alpha) - kappa));
}

}  // namespace

Plan integratedPlan(double v0, double vf, double ramp_s, double hold_s, double row_dt) {
  // speed schedule: cosine ramp, so the acceleration starts and ends at zero
  auto vs = [&](double t) {
    const double u = std::clamp(t / ramp_s, 0.0, 1.0);
    return v0 + (vf - v0) * 0.5 * (1 - std::cos(M_PI * u));
  };
  auto as = [&](double t) {
    const double u = t / ramp_s;
    return (u < 0 || u > 1) ? 0.0 : (vf - v0) * 0.5 * M_PI / ramp_s * std::sin(M_PI * u);
  };
  const double t_end = ramp_s + hold_s;
  const int rows = static_cast<int>(std::lround(t_end / row_dt));
  // trim schedule on the row grid, and its i_w acceleration by differences
  std::vector<double> t_tr(rows + 1), a_tr(rows + 1);
  double t_guess = 7000, a_guess = 1.5;
  for (int k = 0; k <= rows; ++k) {
    const double t = k * row_dt;
    levelTrim(vs(t), as(t), &t_guess, &a_guess);
    t_tr[k] = t_guess;
    a_tr[k] = a_guess;
  }
  auto iw_sched = [&](int k) { return a_tr[std::clamp(k, 0, rows)]; };

  State s{0, 0, v0, 0, a_tr[0], 0};
  Plan p;
  const int sub = std::max(1, static_cast<int>(std::lround(row_dt / 1e-3)));
  const double h = row_dt / sub;
  double thrust = t_tr[0];
  for (int k = 0; k < rows; ++k) {
    const double t = k * row_dt;
    // tilt: feedforward J_w i_w'' of the schedule plus a PD, within the torque limit
    const double acc = (iw_sched(k + 1) - 2 * iw_sched(k) + iw_sched(k - 1)) / (row_dt * row_dt);
    const double rate_ref = (iw_sched(k + 1) - iw_sched(k - 1)) / (2 * row_dt);
    double torque = kJw * (acc + 4.0 * (iw_sched(k) - s.iw) + 4.0 * (rate_ref - s.rate));
    torque = std::clamp(torque, -kMmax, kMmax);
    // thrust: the trim plus feedback on gamma and altitude (keeps the plan near level)
    const double t_next = std::clamp(t_tr[k + 1] - 3000 * s.gamma - 300 * s.z, 0.0, kTmax);
    if (k == 0) thrust = std::clamp(t_tr[0], 0.0, kTmax);
    pushRow(p, t, s, thrust, torque);
    for (int j = 0; j < sub; ++j) {
      // thrust linear from this row's to the next row's value; torque held
      auto tr = [&](double tau) { return thrust + (t_next - thrust) * tau; };
      const double f0 = double(j) / sub, f1 = (j + 0.5) / sub, f2 = (j + 1.0) / sub;
      const State k1 = deriv(s, tr(f0), torque);
      const State k2 = deriv(axpy(s, h / 2, k1), tr(f1), torque);
      const State k3 = deriv(axpy(s, h / 2, k2), tr(f1), torque);
      const State k4 = deriv(axpy(s, h, k3), tr(f2), torque);
      s = {s.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x), s.z + h / 6 * (k1.z + 2 * k2.z + 2 * k3.z + k4.z),
           s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v),
           s.gamma + h / 6 * (k1.gamma + 2 * k2.gamma + 2 * k3.gamma + k4.gamma),
           s.iw + h / 6 * (k1.iw + 2 * k2.iw + 2 * k3.iw + k4.iw),
           s.rate + h / 6 * (k1.rate + 2 * k2.rate + 2 * k3.rate + k4.rate)};
    }
    (void)t;
    thrust = t_next;
  }
  pushRow(p, rows * row_dt, s, thrust, p.torque.back());
  return p;
}

Plan trimPlan(double v, double duration, double row_dt) {
  double thrust = 7000, alpha = 1.5;
  levelTrim(v, 0, &thrust, &alpha);
  Plan p;
  const int rows = static_cast<int>(std::lround(duration / row_dt));
  for (int k = 0; k <= rows; ++k) {
    const double t = k * row_dt;
    pushRow(p, t, State{v * t, 0, v, 0, alpha, 0}, thrust, 0);
  }
  return p;
}

}  // namespace ref
}  // namespace tiltwing
