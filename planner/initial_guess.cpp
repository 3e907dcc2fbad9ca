#include "planner/initial_guess.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Dense>
#include <nlopt.hpp>

#include "planner/transition_dynamics.h"

namespace tiltwing {

namespace {

struct TrimData {
  const std::function<double(int, double)>* f;
  int k;
  double target, start;
};

double trimObjective(unsigned, const double* x, double* grad, void* data) {
  const auto* d = static_cast<const TrimData*>(data);
  if (grad) grad[0] = 2 * (x[0] - d->start);
  return (x[0] - d->start) * (x[0] - d->start);
}

double trimConstraint(unsigned, const double* x, double* grad, void* data) {
  const auto* d = static_cast<const TrimData*>(data);
  const double fx = (*d->f)(d->k, x[0]);
  if (grad) {
    const double h = 1e-7;
    grad[0] = ((*d->f)(d->k, x[0] + h) - (*d->f)(d->k, x[0] - h)) / (2 * h);
  }
  return (fx - d->target) / 1000.0;  // kN: keeps SLSQP's tolerances meaningful
}

// fallback root search: the sign change nearest to `start`, refined by bisection
bool bracketRoot(const std::function<double(double)>& r, double lo, double hi, double start, double* root) {
  const int n = 400;
  double best = 1e300;
  bool found = false;
  double prev_a = lo, prev_v = r(lo);
  for (int i = 1; i <= n; ++i) {
    const double a = lo + (hi - lo) * i / n, v = r(a);
    if ((prev_v <= 0 && v >= 0) || (prev_v >= 0 && v <= 0)) {
      double x0 = prev_a, x1 = a, v0 = prev_v;
      for (int it = 0; it < 100; ++it) {
        const double xm = 0.5 * (x0 + x1), vm = r(xm);
        if ((v0 <= 0) == (vm <= 0)) {
          x0 = xm;
          v0 = vm;
        } else {
          x1 = xm;
        }
      }
      const double x = 0.5 * (x0 + x1);
      if (std::fabs(x - start) < best) {
        best = std::fabs(x - start);
        *root = x;
        found = true;
      }
    }
    prev_a = a;
    prev_v = v;
  }
  return found;
}

// Newton's method on r from `start`, inside [lo, hi], to |r| < tol: the trim moves little from one step to
// the next, so a few evaluations reach it. False if it stalls at a bound, or if the root lies over a degree
// from the start, where a nearer root may have been jumped over (SLSQP decides those)
bool newtonRoot(const std::function<double(double)>& r, double lo, double hi, double start, double tol, double* root) {
  const double h = 1e-7, reach = M_PI / 180;
  double a = std::clamp(start, lo, hi), ra = r(a);
  for (int it = 0; it < 12; ++it) {
    if (std::fabs(ra) < tol) break;
    const double d = (r(a + h) - r(a - h)) / (2 * h);
    if (!std::isfinite(d) || d == 0) return false;
    const double next = std::clamp(a - ra / d, lo, hi);
    if (next == a) return false;
    a = next;
    ra = r(a);
  }
  if (!(std::fabs(ra) < tol) || std::fabs(a - start) > reach) return false;
  *root = a;
  return true;
}

}  // namespace

TrimResult trimAngles(const std::function<double(int, double)>& f, const std::vector<double>& target,
                      const std::function<bool(int, double, double*, double*)>& bounds, double alpha_start,
                      bool newton_first) {
  const int n = static_cast<int>(target.size());
  TrimResult res;
  res.alpha.assign(n, alpha_start);
  res.alpha_lo.assign(n, 0.0);
  res.alpha_hi.assign(n, 0.0);
  nlopt::opt opt(nlopt::LD_SLSQP, 1);
  opt.set_xtol_abs(1e-12);
  opt.set_ftol_abs(1e-16);
  opt.set_maxeval(200);
  TrimData data{&f, 0, 0, alpha_start};
  opt.add_equality_constraint(trimConstraint, &data, 1e-9);
  opt.set_min_objective(trimObjective, &data);
  double prev = alpha_start;
  for (int k = 0; k < n; ++k) {
    double lo = 0, hi = 0;
    if (!bounds(k, prev, &lo, &hi)) {
      res.empty_step = k;
      return res;
    }
    res.alpha_lo[k] = lo;
    res.alpha_hi[k] = hi;
    data.k = k;
    data.target = target[k];
    data.start = std::clamp(prev, lo, hi);
    opt.set_lower_bounds(std::vector<double>{lo});
    opt.set_upper_bounds(std::vector<double>{hi});
    std::vector<double> x{data.start};
    double val = 0;
    bool ok = false;
    const double accept = 1e-5 * std::max(1.0, std::fabs(target[k]));  // [N]
    const std::function<double(double)> r = [&](double a) { return f(k, a) - target[k]; };  // trim residual [N]
    if (newton_first) ok = newtonRoot(r, lo, hi, data.start, 1e-3 * accept, &x[0]);
    if (!ok) {
      try {
        x[0] = data.start;
        opt.optimize(x, val);
        ok = std::fabs(r(x[0])) < accept;
      } catch (const std::exception&) {
        ok = false;  // SLSQP gives up on some steps: the bracketing search below decides
      }
    }
    if (!ok) {
      double root = 0;
      if (bracketRoot(r, lo, hi, data.start, &root)) {
        x[0] = root;
        ok = true;
      }
    }
    if (!ok) {
      // no root: the bound nearest to trim; P2 decides whether the path can still be flown
      const double flo = r(lo), fhi = r(hi);
      x[0] = std::fabs(flo) < std::fabs(fhi) ? lo : hi;
      const double deficit = std::min(std::fabs(flo), std::fabs(fhi));
      if (res.untrimmed == 0) res.first_untrimmed = k;
      res.last_untrimmed = k;
      ++res.untrimmed;
      res.worst_deficit = std::max(res.worst_deficit, deficit);
    }
    res.alpha[k] = x[0];
    prev = x[0];
  }
  if (res.untrimmed > 0) {
    std::ostringstream m;
    m << res.untrimmed << " step(s) between k = " << res.first_untrimmed << " and " << res.last_untrimmed
      << " have no trim angle of attack within their alpha bounds (alpha_e limit, fit range); the normal force "
         "falls short of m g cos(gamma*) + m E gamma*' by up to "
      << res.worst_deficit << " N";
    res.message = m.str();
  }
  return res;
}

TiltTracker designTiltTracker(const AircraftParams& p, const std::vector<double>& delta, const std::vector<double>& energy,
                              const std::vector<double>& iw_ref, double q_iw, double q_rate, bool exact_step) {
  const size_t n = delta.size();
  TiltTracker t;
  t.iw_ref = iw_ref;
  t.zeta_ref.assign(n + 1, 0.0);
  for (size_t k = 0; k < n; ++k) t.zeta_ref[k] = (iw_ref[k + 1] - iw_ref[k]) / delta[k];
  t.zeta_ref[n] = t.zeta_ref[n - 1];
  t.m_ff.assign(n, 0.0);
  t.k_iw.assign(n, 0.0);
  t.k_zeta.assign(n, 0.0);
  for (size_t k = 0; k < n; ++k) {
    const double a = tiltRateDecay(energy[k], energy[k + 1], exact_step);
    const double b = tiltTorqueGain(p, energy[k], energy[k + 1], delta[k], exact_step);
    t.m_ff[k] = (t.zeta_ref[k + 1] - a * t.zeta_ref[k]) / b;
  }
  // stage cost dt_k [q_iw (e_i/1deg)^2 + q_rate (V e_zeta / 1deg/s)^2 + (M/M_bar)^2]: time-weighted so the
  // graded mesh does not change the design
  const double deg = M_PI / 180, mbar = std::max(std::fabs(p.torque_min), std::fabs(p.torque_max));
  Eigen::Matrix2d pm = Eigen::Matrix2d::Zero();
  {
    const double v = std::sqrt(energy[n]);
    pm(0, 0) = q_iw / (deg * deg);
    pm(1, 1) = q_rate * v * v / (deg * deg);
  }
  for (size_t kk = n; kk-- > 0;) {
    const double v = std::sqrt(energy[kk]), dt = delta[kk] / v;
    Eigen::Matrix2d a;
    a << 1, delta[kk], 0, tiltRateDecay(energy[kk], energy[kk + 1], exact_step);
    const Eigen::Vector2d b(0, tiltTorqueGain(p, energy[kk], energy[kk + 1], delta[kk], exact_step));
    const Eigen::Matrix2d q = dt * Eigen::Vector2d(q_iw / (deg * deg), q_rate * v * v / (deg * deg)).asDiagonal().toDenseMatrix();
    const double r = dt / (mbar * mbar);
    const double s = r + b.dot(pm * b);
    const Eigen::RowVector2d gain = (b.transpose() * pm * a) / s;
    t.k_iw[kk] = gain[0];
    t.k_zeta[kk] = gain[1];
    const Eigen::Matrix2d acl = a - b * gain;
    pm = q + acl.transpose() * pm * acl + r * gain.transpose() * gain;
    pm = 0.5 * (pm + pm.transpose());
  }
  return t;
}

}  // namespace tiltwing
