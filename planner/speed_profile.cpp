// P1-dagger: input checks, preprocessing, the exact reachability diagnosis and the backend dispatch.
// The backends live in speed_profile_lp.cpp (CLP, GLPK), speed_profile_cuts.cpp (Kelley cutting
// planes), speed_profile_nlp.cpp (IPOPT) and speed_profile_ipm.cpp (the structured interior point).
#include "planner/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/speed_profile_internal.h"

namespace tiltwing {

double energyCoefficient(const AircraftParams& p, double gamma_rate, double drag_device) {
  const double lam = p.lambda();
  return lam * p.mass * gamma_rate + 0.5 * p.rho * p.wing_area * (p.a0 - lam * p.b0) + drag_device;
}

double gravityTerm(const AircraftParams& p, double gamma) {
  return p.mass * p.gravity * (std::sin(gamma) + p.lambda() * std::cos(gamma));
}

namespace p1 {
namespace {

// printf into a std::string; messages are short, so a fixed buffer is enough.
__attribute__((format(printf, 1, 2))) std::string format(const char* fmt, ...) {
  char buf[640];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

bool finite(double x) { return std::isfinite(x); }

// index of the first non-finite entry, or -1
int firstNonFinite(const std::vector<double>& v) {
  for (size_t i = 0; i < v.size(); ++i)
    if (!finite(v[i])) return static_cast<int>(i);
  return -1;
}

double sqrtPos(double e) { return std::sqrt(std::max(e, 0.0)); }

}  // namespace

std::string inputError(const AircraftParams& p, const SpeedProfileProblem& prob, const SpeedProfileSettings& s) {
  const size_t n = prob.delta.size();
  if (n == 0) return "the mesh is empty (delta has no steps)";
  if (n > static_cast<size_t>(std::numeric_limits<int>::max() / 8)) return "the mesh is too large";
  if (prob.gamma.size() != n || prob.gamma_rate.size() != n)
    return format("sizes differ: delta has %zu steps, gamma %zu, gamma_rate %zu (all must be N)", n,
                  prob.gamma.size(), prob.gamma_rate.size());
  for (const auto* v : {&prob.accel_lo, &prob.accel_hi}) {
    if (!v->empty() && v->size() != n) return format("per-step acceleration limits have %zu entries, expected N = %zu", v->size(), n);
    for (double a : *v)
      if (!std::isfinite(a)) return "per-step acceleration limits must be finite";
  }
  if (prob.fixed_tau_index.size() != prob.fixed_tau_value.size())
    return format("fixed_tau_index has %zu entries but fixed_tau_value %zu", prob.fixed_tau_index.size(),
                  prob.fixed_tau_value.size());
  int k;
  if ((k = firstNonFinite(prob.delta)) >= 0) return format("delta[%d] is not finite", k);
  if ((k = firstNonFinite(prob.gamma)) >= 0) return format("gamma[%d] is not finite", k);
  if ((k = firstNonFinite(prob.gamma_rate)) >= 0) return format("gamma_rate[%d] is not finite", k);
  if ((k = firstNonFinite(prob.fixed_tau_value)) >= 0) return format("fixed_tau_value[%d] is not finite", k);
  for (size_t i = 0; i < n; ++i)
    if (!(prob.delta[i] > 0)) return format("delta[%zu] = %g: steps must be positive", i, prob.delta[i]);
  for (size_t i = 0; i < prob.fixed_tau_index.size(); ++i) {
    const int j = prob.fixed_tau_index[i];
    if (j < 0 || static_cast<size_t>(j) >= n) return format("fixed_tau_index[%zu] = %d is outside 0..%zu", i, j, n - 1);
    for (size_t q = 0; q < i; ++q)
      if (prob.fixed_tau_index[q] == j) return format("tau_%d is fixed twice in fixed_tau_index", j);
  }
  if (!finite(prob.e0) || !finite(prob.ef)) return format("E_0 = %g or E_N = %g is not finite", prob.e0, prob.ef);
  if (prob.e0 < 0 || prob.ef < 0) return format("E_0 = %g and E_N = %g must be >= 0 (E = V^2)", prob.e0, prob.ef);
  if (!finite(s.v_min) || s.v_min < 0) return format("v_min = %g must be finite and >= 0", s.v_min);
  if (!finite(s.time_weight) || s.time_weight < 0) return format("time_weight = %g must be finite and >= 0", s.time_weight);
  if (!finite(s.drag_device) || s.drag_device < 0) return format("drag_device = %g must be finite and >= 0", s.drag_device);
  if (!(s.tol > 0) || !finite(s.tol)) return format("tol = %g must be positive", s.tol);
  if (s.max_iter <= 0) return format("max_iter = %d must be positive", s.max_iter);
  if (s.time_weight > 0 && s.v_min <= 0)
    return "time_weight > 0 needs v_min > 0: the time term sum delta_k / sqrt(E_k) is unbounded at E = 0";
  if (s.time_weight > 0 && prob.e0 <= 0)
    return "time_weight > 0 needs V0 > 0: the first step's time delta_0 / V_0 is infinite";
  const double params[] = {p.mass, p.gravity, p.rho, p.wing_area, p.a0, p.a1, p.b0, p.b1,
                           p.thrust_max, p.speed_max, p.accel_min, p.accel_max};
  for (double v : params)
    if (!finite(v)) return "an aircraft parameter used by P1 is not finite";
  if (!(p.mass > 0) || !(p.b1 != 0) || !(p.speed_max > 0) || p.thrust_max < 0)
    return "aircraft parameters need mass > 0, b1 != 0, speed_max > 0 and thrust_max >= 0";
  if (p.accel_min > p.accel_max)
    return format("accel_min = %g is above accel_max = %g", p.accel_min, p.accel_max);
  return "";
}

std::string physicalError(const AircraftParams& p, const SpeedProfileProblem& prob, const SpeedProfileSettings& s) {
  const int n = static_cast<int>(prob.delta.size());
  const double vbar = p.speed_max, vbar2 = vbar * vbar, vmin2 = s.v_min * s.v_min;
  const double v0 = std::sqrt(prob.e0), vf = std::sqrt(prob.ef);
  // a relative slack, so that data exactly at a limit passes
  const double eps = 1e-12;
  if (s.v_min > vbar * (1 + eps))
    return format("v_min = %g m/s is above V_bar = %g m/s: no E_k can satisfy V_min^2 <= E_k <= V_bar^2", s.v_min, vbar);
  if (prob.e0 > vbar2 * (1 + eps)) return format("V0 = %g m/s is above V_bar = %g m/s", v0, vbar);
  if (prob.ef > vbar2 * (1 + eps)) return format("Vf = %g m/s is above V_bar = %g m/s", vf, vbar);
  for (size_t i = 0; i < prob.fixed_tau_index.size(); ++i) {
    const double t = prob.fixed_tau_value[i];
    if (t < 0 || t > p.thrust_max * (1 + eps))
      return format("fixed tau_%d = %g N is outside [0, T_bar = %g N]", prob.fixed_tau_index[i], t, p.thrust_max);
  }
  // E_0 and E_N are fixed and bounded by V_bar only; E_1 and E_{N-1} must reach V_min^2 in one step.
  if (n >= 2 && prob.e0 < vmin2) {
    const double need = (vmin2 - prob.e0) / (2 * prob.delta[0]);
    if (need > p.accel_max * (1 + eps) + 1e-15)
      return format("V0 = %g m/s is below v_min = %g m/s and reaching V_min at s_1 = %g m needs %g m/s^2 > a_hi = %g m/s^2",
                    v0, s.v_min, prob.delta[0], need, p.accel_max);
  }
  if (n >= 2 && prob.ef < vmin2) {
    const double need = (prob.ef - vmin2) / (2 * prob.delta[n - 1]);
    if (need < p.accel_min * (1 + eps) - 1e-15)
      return format("Vf = %g m/s is below v_min = %g m/s and braking from V_min over the last step (%g m) needs %g m/s^2 < a_lo = %g m/s^2",
                    vf, s.v_min, prob.delta[n - 1], need, p.accel_min);
  }
  double length = 0;
  for (double d : prob.delta) length += d;
  const double de = prob.ef - prob.e0;
  if (de > 0) {
    if (p.accel_max <= 0) return format("Vf = %g > V0 = %g m/s but a_hi = %g m/s^2 does not allow speeding up", vf, v0, p.accel_max);
    const double need = de / (2 * p.accel_max);
    if (length < need * (1 - eps))
      return format("the path (%g m) is too short to accelerate from V0 = %g to Vf = %g m/s at a_hi = %g m/s^2: needs %g m",
                    length, v0, vf, p.accel_max, need);
  } else if (de < 0) {
    if (p.accel_min >= 0) return format("Vf = %g < V0 = %g m/s but a_lo = %g m/s^2 does not allow braking", vf, v0, p.accel_min);
    const double need = -de / (2 * -p.accel_min);
    if (length < need * (1 - eps))
      return format("the path (%g m) is too short to brake from V0 = %g to Vf = %g m/s at a_lo = %g m/s^2: needs %g m",
                    length, v0, vf, p.accel_min, need);
  }
  return "";
}

Data buildData(const AircraftParams& p, const SpeedProfileProblem& prob, const SpeedProfileSettings& s) {
  Data d;
  const int n = static_cast<int>(prob.delta.size());
  d.n = n;
  d.mass = p.mass;
  // per-step limits (the tilt-aware start, planner.h) may only tighten the aircraft's
  d.accel_lo.assign(n, p.accel_min);
  d.accel_hi.assign(n, p.accel_max);
  for (int k = 0; k < n && k < static_cast<int>(prob.accel_lo.size()); ++k) d.accel_lo[k] = std::max(p.accel_min, prob.accel_lo[k]);
  for (int k = 0; k < n && k < static_cast<int>(prob.accel_hi.size()); ++k) d.accel_hi[k] = std::min(p.accel_max, prob.accel_hi[k]);
  d.power_max = p.power_max();
  d.e_max = p.speed_max * p.speed_max;
  d.time_weight = s.time_weight;
  d.delta = prob.delta;
  d.c.resize(n);
  d.d.resize(n);
  d.h.resize(n);
  d.tau_lo.assign(n, 0.0);
  d.tau_hi.assign(n, p.thrust_max);
  double dmax = 0;
  for (int k = 0; k < n; ++k) {
    d.c[k] = energyCoefficient(p, prob.gamma_rate[k], s.drag_device);
    d.d[k] = gravityTerm(p, prob.gamma[k]);
    d.h[k] = 2 * prob.delta[k] / p.mass;
    dmax = std::max(dmax, prob.delta[k]);
  }
  for (size_t i = 0; i < prob.fixed_tau_index.size(); ++i) {
    const int k = prob.fixed_tau_index[i];
    d.tau_lo[k] = d.tau_hi[k] = prob.fixed_tau_value[i];
  }
  // docs/paper-notes.md: E_k >= V_min^2 on the interior points only; E_0 and E_N are fixed.
  d.e_lo.assign(n + 1, s.v_min * s.v_min);
  d.e_hi.assign(n + 1, p.speed_max * p.speed_max);
  d.e_lo[0] = d.e_hi[0] = prob.e0;
  d.e_lo[n] = d.e_hi[n] = prob.ef;
  // tau coefficients delta_k / P_bar are ~1e-6; GLPK's reduced-cost tolerance would then treat every
  // vertex as optimal (docs/paper-notes.md), so backends minimise (P_bar / delta_max) * objective.
  d.obj_scale = d.power_max / dmax;
  return d;
}

namespace {

// One side of the reachable-set propagation: which limit bounded the extreme trajectory, per step.
struct BindCount {
  int thrust = 0;  // the tau limit was binding
  int accel = 0;   // the acceleration limit was binding
};

}  // namespace

std::string reachabilityDiagnosis(const Data& dt) {
  const int n = dt.n;
  const double m = dt.mass;
  // slack in E [m^2/s^2] and in force [N]; errs towards "feasible" so that it never blocks a
  // problem that a solver with its 1e-7 tolerances would accept
  const double e_tol = 1e-9 * std::max(1.0, dt.e_max);
  double lo = dt.e_lo[0], hi = dt.e_hi[0];
  double s = 0;  // arc length s_k
  BindCount up, down;
  for (int k = 0; k < n; ++k) {
    const double c = dt.c[k], g = dt.d[k], del = dt.delta[k];
    const double tlo = dt.tau_lo[k], thi = dt.tau_hi[k];
    const bool fixed = tlo == thi;
    const double f_tol = 1e-9 * std::max({1.0, std::fabs(thi), std::fabs(g), std::fabs(c) * hi, m * std::fabs(dt.accel_lo[k])});
    // E_k values for which some tau exists: c E >= tlo - m a_hi - g (A) and c E <= thi - m a_lo - g (B)
    double jlo = lo, jhi = hi;
    const double a_rhs = tlo - m * dt.accel_hi[k] - g, b_rhs = thi - m * dt.accel_lo[k] - g;
    bool a_fail = false, b_fail = false;
    if (c > 0) {
      jlo = std::max(jlo, (a_rhs - f_tol) / c);
      jhi = std::min(jhi, (b_rhs + f_tol) / c);
      a_fail = (a_rhs - f_tol) / c > hi;
      b_fail = (b_rhs + f_tol) / c < lo;
    } else if (c < 0) {
      jhi = std::min(jhi, (a_rhs - f_tol) / c);
      jlo = std::max(jlo, (b_rhs + f_tol) / c);
      a_fail = (a_rhs - f_tol) / c < lo;
      b_fail = (b_rhs + f_tol) / c > hi;
    } else {
      a_fail = a_rhs > f_tol;
      b_fail = b_rhs < -f_tol;
    }
    if (a_fail || b_fail || jlo > jhi) {
      const double vlo = sqrtPos(lo), vhi = sqrtPos(hi);
      const std::string tau_txt =
          fixed ? format("the fixed tau_%d = %g N", k, tlo) : format("the least thrust tau_%d = %g N", k, tlo);
      if (a_fail)
        return format("step k = %d (s = %.6g m): at every reachable speed V in [%.4g, %.4g] m/s, even %s accelerates "
                      "faster than a_hi = %g m/s^2 (gravity term d_k = %.6g N: descent too steep?)",
                      k, s, vlo, vhi, tau_txt.c_str(), dt.accel_hi[k], g);
      return format("step k = %d (s = %.6g m): at every reachable speed V in [%.4g, %.4g] m/s, drag and gravity "
                    "c_k E + d_k (c_k = %.6g, d_k = %.6g N) decelerate faster than a_lo = %g m/s^2 even at %s%s",
                    k, s, vlo, vhi, c, g, dt.accel_lo[k],
                    fixed ? format("the fixed tau_%d = %g N", k, thi).c_str() : format("tau = T_bar = %g N", thi).c_str(),
                    fixed ? "" : " (the drag device d may be too large)");
    }
    // E_{k+1} range: max is concave piecewise linear in E_k, min convex; check ends and kinks
    auto next_max = [&](double e) { return e + 2 * del * std::min((thi - c * e - g) / m, dt.accel_hi[k]); };
    auto next_min = [&](double e) { return e + 2 * del * std::max((tlo - c * e - g) / m, dt.accel_lo[k]); };
    double e_at_max = next_max(jlo) >= next_max(jhi) ? jlo : jhi;
    double nhi = next_max(e_at_max);
    double e_at_min = next_min(jlo) <= next_min(jhi) ? jlo : jhi;
    double nlo = next_min(e_at_min);
    if (c != 0) {
      const double kmax = (thi - g - m * dt.accel_hi[k]) / c, kmin = (tlo - g - m * dt.accel_lo[k]) / c;
      if (kmax > jlo && kmax < jhi && next_max(kmax) > nhi) nhi = next_max(e_at_max = kmax);
      if (kmin > jlo && kmin < jhi && next_min(kmin) < nlo) nlo = next_min(e_at_min = kmin);
    }
    if ((thi - c * e_at_max - g) / m < dt.accel_hi[k]) ++up.thrust; else ++up.accel;
    if ((tlo - c * e_at_min - g) / m > dt.accel_lo[k]) ++down.thrust; else ++down.accel;
    s += del;
    const double blo = dt.e_lo[k + 1], bhi = dt.e_hi[k + 1];
    const int kk = k + 1;
    if (nlo > bhi + e_tol) {
      if (kk == n)
        return format("Vf = %.4g m/s cannot be reached: the lowest reachable end speed is V_N = %.4g m/s at s = %.6g m. "
                      "Braking is limited by tau >= 0 on %d of %d steps (drag and gravity alone brake too little: add "
                      "drag_device d, lengthen the path or climb) and by a_lo on %d",
                      sqrtPos(bhi), sqrtPos(nlo), s, down.thrust, n, down.accel);
      return format("step k = %d (s = %.6g m): the lowest reachable speed V = %.4g m/s is above V_bar = %.4g m/s "
                    "(braking limited by tau >= 0 on %d of %d steps, by a_lo on %d)",
                    kk, s, sqrtPos(nlo), sqrtPos(bhi), down.thrust, kk, down.accel);
    }
    if (nhi < blo - e_tol) {
      if (kk == n)
        return format("Vf = %.4g m/s cannot be reached: the highest reachable end speed is V_N = %.4g m/s at s = %.6g m "
                      "(limited by tau <= T_bar on %d of %d steps and by a_hi on %d)",
                      sqrtPos(blo), sqrtPos(nhi), s, up.thrust, n, up.accel);
      return format("step k = %d (s = %.6g m): the highest reachable speed V = %.4g m/s is below v_min = %.4g m/s "
                    "(limited by tau <= T_bar on %d of %d steps, by a_hi on %d)",
                    kk, s, sqrtPos(nhi), sqrtPos(blo), up.thrust, kk, up.accel);
    }
    lo = std::max(nlo, blo);
    hi = std::min(nhi, bhi);
    if (lo > hi) lo = hi = 0.5 * (lo + hi);  // within the slack: continue from the touching point
  }
  return "";
}

void startingPoint(const Data& dt, std::vector<double>* x0) {
  const int n = dt.n;
  x0->assign(dt.numVars(), 0.0);
  double length = 0;
  for (double del : dt.delta) length += del;
  const double e0 = dt.e_lo[0], ef = dt.e_lo[n];
  double s = 0;
  for (int k = 0; k <= n; ++k) {
    (*x0)[dt.energyIndex(k)] = std::clamp(e0 + (ef - e0) * s / length, dt.e_lo[k], dt.e_hi[k]);
    if (k < n) s += dt.delta[k];
  }
  for (int k = 0; k < n; ++k) {
    const double ek = (*x0)[dt.energyIndex(k)], ek1 = (*x0)[dt.energyIndex(k + 1)];
    const double tau = (ek1 - ek) / dt.h[k] + dt.c[k] * ek + dt.d[k];
    (*x0)[dt.tauIndex(k)] = std::clamp(tau, dt.tau_lo[k], dt.tau_hi[k]);
  }
}

std::string worstViolation(const Data& dt, const SpeedProfileResult& r) {
  const int n = dt.n;
  if (static_cast<int>(r.energy.size()) != n + 1 || static_cast<int>(r.tau.size()) != n) return "";
  double worst = 0, s = 0, s_worst = 0;
  int k_worst = -1;
  const char* what = "";
  auto consider = [&](double v, int k, const char* name) {
    if (v > worst) {
      worst = v;
      k_worst = k;
      s_worst = s;
      what = name;
    }
  };
  for (int k = 0; k < n; ++k) {
    const double e = r.energy[k], e1 = r.energy[k + 1], diff = e1 - e;
    consider(std::fabs(diff + dt.h[k] * (dt.c[k] * e - r.tau[k] + dt.d[k])), k, "dynamics (17) [m^2/s^2]");
    consider(std::max(2 * dt.delta[k] * dt.accel_lo[k] - diff, diff - 2 * dt.delta[k] * dt.accel_hi[k]), k,
             "acceleration limit [m^2/s^2]");
    consider(dt.h[k] * std::max(dt.tau_lo[k] - r.tau[k], r.tau[k] - dt.tau_hi[k]), k, "thrust bound, times h_k [m^2/s^2]");
    consider(std::max(dt.e_lo[k] - e, e - dt.e_hi[k]), k, "speed bound on E_k [m^2/s^2]");
    s += dt.delta[k];
  }
  if (k_worst < 0) return "the returned iterate satisfies every constraint";
  return format("largest violation at the returned iterate: %s, %.3g at step k = %d (s = %.6g m)", what, worst, k_worst,
                s_worst);
}

void fillResult(const Data& dt, const std::vector<double>& x, SpeedProfileResult* r) {
  const int n = dt.n;
  r->tau.assign(x.begin(), x.begin() + n);
  r->energy.assign(x.begin() + n, x.begin() + 2 * n + 1);
  double energy = 0, time = 0;
  for (int k = 0; k < n; ++k) {
    energy += r->tau[k] * dt.delta[k];
    const double e = r->energy[k];
    time += e > 0 ? dt.delta[k] / std::sqrt(e) : std::numeric_limits<double>::infinity();
  }
  r->energy_term = energy / dt.power_max;
  r->time = time;
  r->objective = r->energy_term + (dt.time_weight > 0 ? dt.time_weight * time : 0.0);
}

}  // namespace p1

std::string speedProfilePrecheck(const AircraftParams& p, const SpeedProfileProblem& prob,
                                 const SpeedProfileSettings& settings) {
  std::string msg = p1::inputError(p, prob, settings);
  if (msg.empty()) msg = p1::physicalError(p, prob, settings);
  if (msg.empty()) msg = p1::reachabilityDiagnosis(p1::buildData(p, prob, settings));
  return msg;
}

namespace {

const char* solverName(SpeedProfileSettings::Solver s) {
  switch (s) {
    case SpeedProfileSettings::Solver::Clp: return "clp";
    case SpeedProfileSettings::Solver::Glpk: return "glpk";
    case SpeedProfileSettings::Solver::Ipopt: return "ipopt";
    case SpeedProfileSettings::Solver::CuttingPlane: return "cutting_plane";
    case SpeedProfileSettings::Solver::Structured: return "structured";
    case SpeedProfileSettings::Solver::Auto: break;
  }
  return "auto";
}

}  // namespace

SpeedProfileResult solveSpeedProfile(const AircraftParams& p, const SpeedProfileProblem& prob,
                                     const SpeedProfileSettings& settings) {
  using Solver = SpeedProfileSettings::Solver;
  const std::string bad = p1::inputError(p, prob, settings);
  if (!bad.empty()) throw std::invalid_argument("speed profile (P1): " + bad);

  SpeedProfileResult r;
  Solver which = settings.solver;
  if (which == Solver::Auto) which = settings.time_weight > 0 ? Solver::Ipopt : Solver::Clp;
  r.solver = solverName(which);
  if ((which == Solver::Clp || which == Solver::Glpk) && settings.time_weight > 0) {
    r.status = SolveStatus::NumericalError;
    r.message = r.solver + " solves only the LP (time_weight = 0); time_weight = " + std::to_string(settings.time_weight) +
                " needs solver ipopt, structured, cutting_plane or auto";
    return r;
  }
  const std::string phys = p1::physicalError(p, prob, settings);
  if (!phys.empty()) {
    r.status = SolveStatus::Infeasible;
    r.message = phys;
    return r;
  }
  const p1::Data data = p1::buildData(p, prob, settings);
  if (which == Solver::Ipopt || which == Solver::Structured) {
    // an interior-point method cannot prove infeasibility: on the backward level case (N = 1000) IPOPT's
    // restoration phase wandered for all 3000 iterations (49 s). The O(N) reachability test is exact, and
    // running it for both interior points gives them the same diagnosis.
    const std::string why = p1::reachabilityDiagnosis(data);
    if (!why.empty()) {
      r.status = SolveStatus::Infeasible;
      r.message = "infeasible: " + why + " [found before calling IPOPT]";
      return r;
    }
  }
  switch (which) {
    case Solver::Clp: p1::solveClp(data, settings, &r); break;
    case Solver::Glpk: p1::solveGlpk(data, settings, &r); break;
    case Solver::Ipopt: p1::solveIpopt(data, settings, &r); break;
    case Solver::CuttingPlane: p1::solveCuttingPlane(data, settings, &r); break;
    case Solver::Structured: p1::solveStructured(data, settings, &r); break;
    case Solver::Auto: break;  // resolved above
  }
  if (!usable(r.status)) {
    // the exact reachability test turns a solver failure into an actionable diagnosis
    const std::string why = p1::reachabilityDiagnosis(data);
    if (!why.empty()) {
      const std::string solver_said = r.message.empty() ? std::string(toString(r.status)) : r.message;
      r.status = SolveStatus::Infeasible;
      r.message = "infeasible: " + why + " [" + r.solver + ": " + solver_said + "]";
    } else {
      if (r.status == SolveStatus::Infeasible)
        r.message += " (the exact reachability check finds the data feasible, so this is probably numerical; "
                     "try another solver)";
      const std::string viol = p1::worstViolation(data, r);
      if (!viol.empty()) r.message += "; " + viol;
    }
  }
  return r;
}

}  // namespace tiltwing
