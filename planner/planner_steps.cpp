#include "planner/planner_steps.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/cancellation.h"
#include "common/format.h"
#include "planner/aerodynamics.h"
#include "planner/bisect.h"
#include "planner/path_mesh.h"
#include "planner/transition_dynamics.h"

namespace tiltwing {

namespace {

constexpr double kDeg = 180.0 / M_PI;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// the normal force of step k needed to fly gamma*: m g cos gamma*_k + m E_k gamma*'_k
double trimTarget(const AircraftParams& p, double gamma, double gamma_rate, double energy) {
  return p.mass * p.gravity * std::cos(gamma) + p.mass * energy * gamma_rate;
}

// the alpha on [lo, hi] where f meets the target, or the end nearest to it (f grows with alpha there);
// only sizes the graded mesh's steps
double coarseTrimAlpha(const AircraftParams& p, double lo, double hi, double energy, double tau, double target) {
  if (normalForce(p, hi, energy, tau) < target) return hi;
  if (normalForce(p, lo, energy, tau) > target) return lo;
  return bisect(lo, hi, 60, [&](double a) { return normalForce(p, a, energy, tau) < target; }).mid();
}

void copyP1(const SpeedProfileResult& p1, PlanResult* res) {
  res->p1_status = p1.status;
  res->p1_objective = p1.objective;
  res->p1_energy = p1.energy_term;
  res->p1_time = p1.time;
}

}  // namespace

long checkPlannerInputs(const PlannerContext& c, const Path& path) {
  const AircraftParams& p = c.p;
  const BoundaryConditions& bc = c.bc;
  const PlannerSettings& s = c.s;
  for (double v : {bc.v0, bc.vf, bc.iw0, bc.omega0, bc.gamma0}) {
    if (!std::isfinite(v)) throw PlannerInputError("boundary: every value must be finite");
  }
  if (!(bc.v0 > 0)) throw PlannerInputError(strprintf("boundary: V0_mps = %g must be positive", bc.v0));
  if (!(bc.vf > 0)) throw PlannerInputError(strprintf("boundary: Vf_mps = %g must be positive", bc.vf));
  if (bc.v0 > p.speed_max || bc.vf > p.speed_max) {
    throw PlannerInputError(strprintf(
        "boundary: V0_mps = %g and Vf_mps = %g must not exceed the aircraft's V_bar = %g m/s", bc.v0, bc.vf,
        p.speed_max));
  }
  if (bc.v0 < s.p1.v_min * (1 - 1e-12) || bc.vf < s.p1.v_min * (1 - 1e-12)) {
    throw PlannerInputError(strprintf("boundary: V0_mps = %g and Vf_mps = %g must not be below p1.V_min_mps = %g",
                                      bc.v0, bc.vf, s.p1.v_min));
  }
  if (bc.iw0 < p.iw_min || bc.iw0 > p.iw_max) {
    throw PlannerInputError(strprintf("boundary: iw0_deg = %g is outside the tiltwing range [%g, %g] deg",
                                      bc.iw0 * kDeg, p.iw_min * kDeg, p.iw_max * kDeg));
  }
  if (bc.gamma0 < p.gamma_min || bc.gamma0 > p.gamma_max) throw PlannerInputError("boundary: gamma0_deg out of range");
  // counted as a double first: a tiny step_m (1e-300 is in the reader's range) overflows a long
  const double n_steps = s.mesh.step_m > 0 ? std::ceil(path.length() / s.mesh.step_m - 1e-9) : double(s.mesh.steps);
  if (n_steps > static_cast<double>(s.mesh.max_points)) {
    throw PlannerInputError(strprintf("mesh: %.15g steps exceed mesh.max_points = %ld", n_steps, s.mesh.max_points));
  }
  const long steps = static_cast<long>(n_steps);
  if (steps < 2) throw PlannerInputError("mesh: needs at least 2 steps");
  return steps;
}

std::unique_ptr<DcDecomposition> buildDcSplit(const PlannerContext& c, PlanResult* res) {
  const PlannerSettings& s = c.s;
  const auto t0 = Clock::now();
  std::unique_ptr<DcDecomposition> dc;
  try {
    dc = std::make_unique<DcDecomposition>(c.p, s.dc);
  } catch (const std::invalid_argument& e) {
    throw PlannerInputError(e.what());
  }
  if (s.dc.mode != DcSettings::Mode::Table) {
    res->time_dc = since(t0);
    res->dc_report = dc->report();
    c.note("DC: per-step splits (dc.mode = per_step)");
    return dc;
  }
  const double v_table_lo = 0.999 * std::min({s.p1.v_min, c.bc.v0, c.bc.vf});
  dc->buildTable(v_table_lo, c.p.speed_max, c.p.thrust_max);
  res->time_dc = since(t0);
  res->dc_report = dc->report();
  const DcDecomposition::TableReport& r = res->dc_report;
  c.note(strprintf("DC table: %d nodes (V %.3g..%.3g m/s, tau 0..%.0f N), degree %d on alpha [%.0f, %.0f] deg, "
                   "fit max %.3g N, curvature inflation <= %.3g, convex: %s, %.3f s",
                   r.nodes, v_table_lo, c.p.speed_max, c.p.thrust_max, s.dc.degree, s.dc.alpha_lo * kDeg,
                   s.dc.alpha_hi * kDeg, r.fit_max, r.inflation_max, r.convex ? "yes" : "NO", res->time_dc));
  if (!r.convex) c.note(strprintf("warning: DC split not convex on the range (min g'' %.3g, min h'' %.3g)", r.min_g2, r.min_h2));
  return dc;
}

double trimTau(const AircraftParams& p, double alpha, double energy, double target) {
  const double hi = p.thrust_max * thrustDenominator(p, alpha);
  if (!(hi > 0) || normalForce(p, alpha, energy, hi) < target || normalForce(p, alpha, energy, 0) > target) return NAN;
  return bisect(0, hi, 200, [&](double tau) { return normalForce(p, alpha, energy, tau) < target; }).mid();
}

// With the exact elimination of T, alpha_e is not monotone in alpha at fixed (E, tau): near hover angles
// T = tau / (cos a + lambda sin a - kappa) grows, the wake dominates and alpha_e falls again, so the
// feasible set can be two intervals; this returns the one around alpha_ref.
bool alphaBounds(const AircraftParams& p, const DcDecomposition& dc, double alpha_e_max, double energy, double tau,
                 double alpha_ref, double* lo, double* hi) {
  const double a_lo = std::max(p.alpha_min, dc.alphaLo()), a_hi = std::min(p.alpha_max, dc.alphaHi());
  auto ok = [&](double a) { return std::fabs(effectiveAlpha(p, a, energy, tau)) <= alpha_e_max; };
  const double step = 0.25 * M_PI / 180;
  double a = std::clamp(alpha_ref, a_lo, a_hi);
  if (!ok(a)) {
    // the nearest feasible angle, searching outwards
    bool found = false;
    for (double d = step; !found && (a - d >= a_lo || a + d <= a_hi); d += step) {
      for (double x : {a - d, a + d}) {
        if (!found && x >= a_lo && x <= a_hi && ok(x)) {
          a = x;
          found = true;
        }
      }
    }
    if (!found) return false;
  }
  auto edge = [&](double inside, double limit) {  // walk from a feasible angle towards limit, then bisect
    const double dir = limit > inside ? 1 : -1;
    for (double x = inside; dir * (limit - x) > 0;) {
      const double nx = dir > 0 ? std::min(x + step, limit) : std::max(x - step, limit);
      if (!ok(nx)) return bisect(x, nx, 60, ok).a;
      x = nx;
    }
    return limit;
  };
  *hi = edge(a, a_hi);
  *lo = edge(a, a_lo);
  return true;
}

SpeedProfileResult solveP1(const PlannerContext& c, const PathSamples& ps, const Reference& ref) {
  const AircraftParams& p = c.p;
  const BoundaryConditions& bc = c.bc;
  const PlannerSettings& s = c.s;
  const double e0 = bc.v0 * bc.v0;
  const double alpha0 = bc.iw0 - bc.gamma0;
  const std::vector<double>& gam = ref.gamma;
  const std::vector<double>& gam_rate = ref.gamma_rate;
  // the trim thrust proxy at the start (NaN if the start cannot be trimmed)
  const double tau0 = trimTau(p, alpha0, e0, trimTarget(p, gam[0], gam_rate[0], e0));
  SpeedProfileProblem prob;
  prob.delta = ps.delta;
  prob.gamma = gam;
  prob.gamma_rate = gam_rate;
  prob.e0 = e0;
  prob.ef = bc.vf * bc.vf;
  if (s.loop.fix_initial_trim) {
    // gamma_1 and gamma_2 do not depend on M: tau_0, tau_1 must trim the initial alpha
    // (see docs/paper-notes.md, 'Initial trim')
    if (!std::isfinite(tau0)) {
      throw PlannerInputError(strprintf("p1.fix_initial_trim: no thrust T <= T_bar trims the initial state (V0 = %g "
                                        "m/s, alpha_0 = i_w0 - gamma0 = %g deg); the wing and rotors cannot carry the "
                                        "weight there. Change iw0_deg, or set p1.fix_initial_trim: false",
                                        bc.v0, alpha0 * kDeg));
    }
    const double e1 = e0 + 2 * ps.delta[0] / p.mass *
                               (tau0 - energyCoefficient(p, gam_rate[0], s.p1.drag_device) * e0 - gravityTerm(p, gam[0]));
    const double alpha1 = bc.iw0 + bc.omega0 / bc.v0 * ps.delta[0] - bc.gamma0;
    const double tau1 = trimTau(p, alpha1, std::max(e1, 1e-9), trimTarget(p, gam[1], gam_rate[1], e1));
    if (!std::isfinite(tau1)) {
      throw PlannerInputError("p1.fix_initial_trim: no thrust T <= T_bar trims step 1; set p1.fix_initial_trim: false");
    }
    prob.fixed_tau_index = {0, 1};
    prob.fixed_tau_value = {tau0, tau1};
  }
  if (s.p1.start_jerk > 0) {
    // tilt-aware start: the envelope a constant-jerk ramp from the trim acceleration a_0 reaches at each s,
    // a(s) = a_0 + j t(s) with s = V0 t + a_0 t^2/2 + j t^3/6 (for braking, a_0 - j t and -j t^3/6).
    // P1 rides it while it binds, which makes the plan's start exactly that ramp
    double a0 = (tau0 - energyCoefficient(p, gam_rate[0], s.p1.drag_device) * e0 - gravityTerm(p, gam[0])) / p.mass;
    if (!std::isfinite(a0)) a0 = 0;
    const double j = s.p1.start_jerk, sign = a0 >= 0 ? 1 : -1, v0 = bc.v0;
    const size_t nn = ps.delta.size();
    prob.accel_hi.assign(nn, p.accel_max);
    prob.accel_lo.assign(nn, p.accel_min);
    auto dist = [&](double t) { return v0 * t + 0.5 * a0 * t * t + sign * j * t * t * t / 6; };
    const double t_end = (sign > 0 ? p.accel_max - a0 : a0 - p.accel_min) / j;  // the ramp reaches the limit
    for (size_t k = 0; k < nn; ++k) {
      if (dist(t_end) <= ps.s[k]) continue;  // past the ramp: the aircraft's limits
      const double t = bisect(0, t_end, 80, [&](double tt) { return dist(tt) < ps.s[k]; }).mid();
      if (sign > 0) prob.accel_hi[k] = std::max(0.0, a0 + j * t);
      else prob.accel_lo[k] = std::min(0.0, a0 - j * t);
    }
  }
  // physically impossible data (e.g. a path too short for the acceleration limit) comes back as an
  // infeasible status with its diagnosis; malformed data is an input error
  SpeedProfileResult r;
  try {
    r = solveSpeedProfile(p, prob, s.p1);
  } catch (const std::invalid_argument& e) {
    throw PlannerInputError(e.what());
  }
  throwIfCancelled("the P1 speed profile");  // CLP and GLPK cannot be stopped midway: right after them
  return r;
}

std::function<double(double)> gradedStepBound(const PlannerContext& c, const DcDecomposition& dc,
                                              const MeshedP1& coarse, double uniform_step) {
  const AircraftParams& p = c.p;
  const PathSamples& ps = coarse.ps;
  const std::vector<double>& e = coarse.p1.energy;
  const std::vector<double>& tau = coarse.p1.tau;
  const double a_hi = std::min(p.alpha_max, dc.alphaHi()), a_lo = std::max(p.alpha_min, dc.alphaLo());
  std::vector<double> alpha(tau.size());
  for (size_t k = 0; k < tau.size(); ++k) {
    alpha[k] = coarseTrimAlpha(p, a_lo, a_hi, e[k], tau[k], trimTarget(p, ps.gamma[k], ps.gamma_rate[k], e[k]));
  }
  const double c_slope = c.s.mesh.grade_factor, c_energy = c.s.mesh.grade_energy_factor;
  const double a_max = std::max(std::fabs(p.accel_max), std::fabs(p.accel_min));
  const std::vector<double> s = coarse.mesh;
  return [p, s, e, tau, alpha, c_slope, c_energy, a_max, uniform_step](double sq) {
    auto it = std::upper_bound(s.begin(), s.end(), sq);
    size_t j = it == s.begin() ? 0 : static_cast<size_t>(it - s.begin()) - 1;
    j = std::min(j, tau.size() - 1);
    const double w = (sq - s[j]) / (s[j + 1] - s[j]);
    const double ej = std::max((1 - w) * e[j] + w * e[j + 1], 1e-12);
    const double slope = std::fabs(normalForceSlope(p, alpha[j], ej, tau[j]));
    double d = uniform_step;
    if (slope > 0) d = std::min(d, c_slope * p.mass * ej / slope);
    return std::min(d, c_energy * ej / a_max);
  };
}

bool solveP1OnGradedMesh(const PlannerContext& c, const Path& path, const DcDecomposition& dc, long steps,
                         MeshedP1* m, PlanResult* res) {
  const auto t0 = Clock::now();
  m->mesh = uniformMesh(path.length(), steps);
  res->uniform_points = m->mesh.size();
  m->ps = discretisePath(path, m->mesh);
  m->p1 = solveP1(c, m->ps, {m->ps.gamma, m->ps.gamma_rate});
  if (c.s.mesh.graded && usable(m->p1.status)) {
    try {
      m->mesh = refineMesh(m->mesh, gradedStepBound(c, dc, *m, path.length() / steps), c.s.mesh.max_points);
    } catch (const std::length_error& e) {
      throw PlannerInputError(std::string("mesh: ") + e.what());
    }
    m->ps = discretisePath(path, m->mesh);
    m->p1 = solveP1(c, m->ps, {m->ps.gamma, m->ps.gamma_rate});
  }
  res->time_p1 = since(t0);
  res->mesh_points = m->mesh.size();
  res->min_step = *std::min_element(m->ps.delta.begin(), m->ps.delta.end());
  c.note(strprintf("mesh: %zu uniform points, %zu after grading (smallest step %.3g m)", res->uniform_points,
                   res->mesh_points, res->min_step));
  const SpeedProfileResult& p1 = m->p1;
  copyP1(p1, res);
  res->p1_solver = p1.solver;
  c.note(strprintf("P1 (%s): %s, objective %.6f (energy %.6f + w_t %.3g x time %.3f s), %.3f s", p1.solver.c_str(),
                   toString(p1.status), p1.objective, p1.energy_term, c.s.p1.time_weight, p1.time, res->time_p1));
  if (usable(p1.status)) return true;
  res->status = p1.status;
  res->diagnosis = "P1 speed profile " + std::string(toString(p1.status)) + ": " + p1.message;
  return false;
}

bool resolveP1(const PlannerContext& c, const Reference& ref, int outer, MeshedP1* m, PlanResult* res) {
  const auto t0 = Clock::now();
  m->p1 = solveP1(c, m->ps, ref);
  res->time_p1 += since(t0);
  const SpeedProfileResult& p1 = m->p1;
  copyP1(p1, res);
  c.note(strprintf("outer %d: P1 (%s) on gamma* <- gamma: %s, objective %.6f, %.3f s", outer, p1.solver.c_str(),
                   toString(p1.status), p1.objective, since(t0)));
  if (usable(p1.status)) return true;
  res->status = p1.status;
  res->diagnosis =
      strprintf("P1 on the updated flight-path angle (outer iteration %d) %s: ", outer, toString(p1.status)) + p1.message;
  return false;
}

double maxDeviation(const std::vector<double>& a, const std::vector<double>& b) {
  double dev = 0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) dev = std::max(dev, std::fabs(a[k] - b[k]));
  return dev;
}

void rolloutGuess(const PlannerContext& c, const PathSamples& ps, const std::vector<double>& tau,
                  const std::function<double(size_t, double, double)>& torque, bool update_energy, Guess* g) {
  const AircraftParams& p = c.p;
  const bool exact = c.s.tube.exact_tilt_step;
  const size_t n = ps.delta.size();
  g->iw.resize(n + 1);
  g->zeta.resize(n + 1);
  g->gamma.resize(n + 1);
  g->torque.resize(n);
  g->iw[0] = c.bc.iw0;
  g->zeta[0] = c.bc.omega0 / c.bc.v0;
  g->gamma[0] = c.bc.gamma0;
  std::vector<double> energy_new = g->energy;  // (39) writes here: the steps below use the guess's E
  for (size_t k = 0; k < n; ++k) {
    const double m = torque(k, g->iw[k], g->zeta[k]);
    g->torque[k] = m;
    g->zeta[k + 1] = tiltRateDecay(g->energy[k], g->energy[k + 1], exact) * g->zeta[k] +
                     tiltTorqueGain(p, g->energy[k], g->energy[k + 1], ps.delta[k], exact) * m;
    g->iw[k + 1] = g->iw[k] + ps.delta[k] * g->zeta[k];
    const double a = g->iw[k] - g->gamma[k];
    g->gamma[k + 1] = std::clamp(gammaStep(p, g->gamma[k], ps.delta[k], g->energy[k], normalForce(p, a, g->energy[k], tau[k])),
                                 p.gamma_min, p.gamma_max);
    if (update_energy) {
      energy_new[k + 1] =
          std::max(energyStep(p, energy_new[k], ps.delta[k], thrustFromTau(p, tau[k], a), a, g->gamma[k]), 1e-6);
    }
  }
  if (update_energy) g->energy = energy_new;
}

bool initialGuess(const PlannerContext& c, const DcDecomposition& dc, const PathSamples& ps,
                  const std::vector<double>& tau, const Reference& ref, Guess* guess, InitialGuess* out,
                  PlanResult* res) {
  const AircraftParams& p = c.p;
  const auto t0 = Clock::now();
  const size_t n = ps.delta.size();
  const std::vector<double>& e = guess->energy;
  std::vector<double> target(n);
  for (size_t k = 0; k < n; ++k) target[k] = trimTarget(p, ref.gamma[k], ref.gamma_rate[k], e[k]);
  const auto fk = [&](int k, double a) { return normalForce(p, a, e[k], tau[k]); };
  // each step's alpha interval is the one around the previous step's trim: a transition moves through them
  const auto bounds = [&](int k, double a_ref, double* lo, double* hi) {
    return alphaBounds(p, dc, c.s.tube.alpha_e_max, e[k], tau[k], a_ref, lo, hi);
  };
  out->trim = trimAngles(fk, target, bounds, c.bc.iw0 - c.bc.gamma0);
  out->energy = e;
  out->tau = tau;
  const TrimResult& trim = out->trim;
  if (trim.empty_step >= 0) {
    const size_t k = static_cast<size_t>(trim.empty_step);
    res->status = SolveStatus::Infeasible;
    res->diagnosis = strprintf("no angle of attack in the fit range keeps |alpha_e| <= %.3g deg at step k = %zu "
                               "(s = %.2f m, V = %.2f m/s, tau = %.0f N)",
                               c.s.tube.alpha_e_max * kDeg, k, ps.s[k], std::sqrt(e[k]), tau[k]);
    return false;
  }
  out->trim_note.clear();
  if (trim.untrimmed > 0) {
    out->trim_note = trim.message + strprintf(" (s = %.1f..%.1f m, V = %.2f..%.2f m/s)", ps.s[trim.first_untrimmed],
                                              ps.s[trim.last_untrimmed], std::sqrt(e[trim.first_untrimmed]),
                                              std::sqrt(e[trim.last_untrimmed]));
    c.note("warning: " + out->trim_note);
  }
  std::vector<double> iw_ref(n + 1);
  for (size_t k = 0; k < n; ++k) iw_ref[k] = std::clamp(trim.alpha[k] + ref.gamma[k], p.iw_min, p.iw_max);
  iw_ref[n] = iw_ref[n - 1];
  iw_ref[0] = c.bc.iw0;
  const TiltTracker tr = designTiltTracker(p, ps.delta, e, iw_ref, c.s.loop.lqr_q_iw, c.s.loop.lqr_q_rate,
                                           c.s.tube.exact_tilt_step);
  const auto track = [&](size_t k, double iw, double zeta) {
    const double m = tr.m_ff[k] - tr.k_iw[k] * (iw - tr.iw_ref[k]) - tr.k_zeta[k] * (zeta - tr.zeta_ref[k]);
    return std::clamp(m, p.torque_min, p.torque_max);
  };
  rolloutGuess(c, ps, tau, track, false, guess);
  // the most negative per-step gain of the explicit gamma step: below -1 the step is unstable
  // (see docs/paper-notes.md, 'Low-speed stiffness')
  double worst = 1;
  for (size_t k = 0; k < n; ++k) {
    worst = std::min(worst, gammaStepGain(p, ps.delta[k], e[k], normalForceSlope(p, trim.alpha[k], e[k], tau[k])));
  }
  res->worst_step_gain = worst;
  c.note(strprintf("guess: trim alpha %.1f..%.1f deg, lowest explicit step gain 1 - delta f'/(m E) = %.3g, "
                   "max |gamma - gamma*| %.3g deg, %.3f s",
                   *std::min_element(trim.alpha.begin(), trim.alpha.end()) * kDeg,
                   *std::max_element(trim.alpha.begin(), trim.alpha.end()) * kDeg, worst,
                   maxDeviation(guess->gamma, ref.gamma) * kDeg, since(t0)));
  return true;
}

TubeProblem tubeProblem(const PlannerContext& c, const PathSamples& ps, const std::vector<double>& tau,
                        const Reference& ref, const TrimResult& trim) {
  TubeProblem tp;
  const size_t n = ps.delta.size();
  tp.alpha_lo = trim.alpha_lo;
  tp.alpha_hi = trim.alpha_hi;
  tp.delta = ps.delta;
  tp.tau = tau;
  tp.gamma_ref = ref.gamma;
  tp.iw0 = c.bc.iw0;
  tp.zeta0 = c.bc.omega0 / c.bc.v0;
  tp.gamma0 = c.bc.gamma0;
  tp.g.resize(n);
  tp.h.resize(n);
  return tp;
}

TubeSetUpCache tubeSetUpCache(const InitialGuess& ig, size_t n) {
  TubeSetUpCache cache;
  // E holds the N + 1 points, the steps use the first N
  if (ig.trim.alpha_lo.size() != n || ig.energy.size() < n || ig.tau.size() < n) return cache;
  cache.pairs.assign(n, DcPair{});
  cache.energy.assign(n, -1);
  cache.alpha_lo = ig.trim.alpha_lo;
  cache.alpha_hi = ig.trim.alpha_hi;
  cache.alpha_energy.assign(ig.energy.begin(), ig.energy.begin() + n);
  cache.alpha_tau.assign(ig.tau.begin(), ig.tau.begin() + n);
  return cache;
}

void setUpTube(const PlannerContext& c, const DcDecomposition& dc, const Guess& guess, TubeSetUpCache* cache,
               TubeProblem* tp, PlanResult* res) {
  const size_t n = tp->delta.size();
  if (cache->pairs.size() != n) {
    cache->pairs.assign(n, DcPair{});
    cache->energy.assign(n, -1);
    cache->alpha_lo.assign(n, 0);
    cache->alpha_hi.assign(n, 0);
    cache->alpha_energy.assign(n, -1);
    cache->alpha_tau.assign(n, 0);
  }
  tp->energy = guess.energy;
  tp->gamma_guess = guess.gamma;
  tp->iw_guess = guess.iw;
  tp->zeta_guess = guess.zeta;
  tp->torque_guess = guess.torque;
  for (size_t k = 0; k < n; ++k) {
    // per-step DC splits cost ~40 us each: poll for a stop on long meshes
    if (k % 1024 == 0) throwIfCancelled("the P2 tube program's set-up");
    // the alpha interval where the guess flies (it may have left the trim's)
    const double a_guess = guess.iw[k] - guess.gamma[k];
    double lo = 0, hi = 0;
    if (cache->alpha_energy[k] == tp->energy[k] && cache->alpha_tau[k] == tp->tau[k] && a_guess >= cache->alpha_lo[k] &&
        a_guess <= cache->alpha_hi[k]) {
      tp->alpha_lo[k] = cache->alpha_lo[k];
      tp->alpha_hi[k] = cache->alpha_hi[k];
    } else if (alphaBounds(c.p, dc, c.s.tube.alpha_e_max, tp->energy[k], tp->tau[k], a_guess, &lo, &hi)) {
      tp->alpha_lo[k] = cache->alpha_lo[k] = lo;
      tp->alpha_hi[k] = cache->alpha_hi[k] = hi;
      cache->alpha_energy[k] = tp->energy[k];
      cache->alpha_tau[k] = tp->tau[k];
    }
    if (cache->energy[k] != tp->energy[k]) {
      if (c.s.dc.mode == DcSettings::Mode::PerStep) {
        // the split's own diagnostics stand in for the table's
        DcSplitResult split = dc.split(tp->energy[k], tp->tau[k]);
        res->dc_report.add(split);
        cache->pairs[k] = std::move(split.pair);
      } else {
        cache->pairs[k] = dc.at(tp->energy[k], tp->tau[k]);
      }
      cache->energy[k] = tp->energy[k];
    }
    quadraticRefit(dc, cache->pairs[k], a_guess, c.s.tube.refit_half_width, &tp->g[k], &tp->h[k]);
  }
}

bool innerLoop(const PlannerContext& c, const DcDecomposition& dc, const PathSamples& ps, const Reference& ref,
               const InitialGuess& ig, int outer, TubeProblem* tp, Guess* guess, Tube* tube, PlanResult* res) {
  TubeWarmStart warm;  // primal-dual point of the previous inner iteration
  TubeSetUpCache cache = tubeSetUpCache(ig, tp->delta.size());
  for (int inner = 1; inner <= c.s.loop.inner_max_iter; ++inner) {
    const auto t0 = Clock::now();
    setUpTube(c, dc, *guess, &cache, tp, res);
    const TubeSolution sol = solveTubeProgram(c.p, *tp, c.s.tube, &warm);
    const char* solverName = c.s.tube.solver == TubeSolver::Structured ? "structured IPM" : "IPOPT";
    const double t_solve = since(t0);
    res->time_p2 += t_solve;
    IterationRecord rec;
    rec.outer = outer;
    rec.inner = inner;
    rec.status = sol.status;
    rec.solver_iterations = sol.iterations;
    rec.objective = sol.objective;
    rec.time_s = t_solve;
    if (!usable(sol.status)) {
      res->iterations.push_back(rec);
      c.note(strprintf("P2 outer %d inner %d: %s after %d %s iterations, %.3f s", outer, inner,
                       toString(sol.status), sol.iterations, solverName, t_solve));
      res->status = sol.status;
      res->diagnosis = sol.message;
      // an iteration limit is its own cause: the hint would send the user after the wrong setting
      if (!ig.trim_note.empty() && sol.status != SolveStatus::IterationLimit) {
        res->diagnosis += ". Likely cause: " + ig.trim_note +
                          ". The wing cannot carry the weight within the alpha_e bound there: a backward transition "
                          "needs a climbing path (docs/paper-notes.md), or relax tube.alpha_e_max_deg";
      }
      return false;
    }
    tightTube(c.p, *tp, sol.iw, &tube->lo, &tube->hi);
    double width = 0;
    for (size_t k = 0; k < tube->lo.size(); ++k) width = std::max(width, tube->hi[k] - tube->lo[k]);
    // update the guess through the nonlinear dynamics (30)-(31), (39)-(40)
    rolloutGuess(c, ps, tp->tau, [&](size_t k, double, double) { return sol.torque[k]; }, c.s.loop.update_energy,
                 guess);
    const double gdev = maxDeviation(guess->gamma, ref.gamma);
    rec.tube_width_max_deg = width * kDeg;
    rec.gamma_dev_max_deg = gdev * kDeg;
    res->iterations.push_back(rec);
    c.note(strprintf("P2 outer %d inner %d: %s in %d %s iterations, objective %.4g, tube width %.3g deg, "
                     "max |gamma - gamma*| %.3g deg, %.3f s",
                     outer, inner, toString(sol.status), sol.iterations, solverName, sol.objective, width * kDeg, gdev * kDeg,
                     t_solve));
    res->final_tube_width = width;
    if (width <= c.s.loop.eps_tube) break;
  }
  return true;
}

bool outerConverged(const PlannerContext& c, const Reference& ref, const Guess& guess, PlanResult* res) {
  res->max_gamma_dev = maxDeviation(ref.gamma, guess.gamma);
  return res->max_gamma_dev <= c.s.loop.eps_outer;
}

void updateReference(const PathSamples& ps, const Guess& guess, Reference* ref) {
  const size_t n = ps.delta.size();
  for (size_t k = 0; k < n; ++k) ref->gamma[k] = guess.gamma[k];
  for (size_t k = 0; k + 1 < n; ++k) ref->gamma_rate[k] = (ref->gamma[k + 1] - ref->gamma[k]) / ps.delta[k];
  ref->gamma_rate[n - 1] = ref->gamma_rate[n - 2];
}

void reconstructPlan(const PlannerContext& c, const PathSamples& ps, const std::vector<double>& tau,
                     const Reference& ref, const Guess& guess, const Tube& tube, PlanResult* res) {
  const size_t n = ps.delta.size();
  Plan& pl = res->plan;
  pl.resize(n + 1);
  double t = 0, x = ps.x[0], alt = ps.alt[0];
  for (size_t k = 0; k <= n; ++k) {
    const size_t ki = std::min(k, n - 1);  // inputs on the last point repeat the previous one
    pl.s[k] = ps.s[k];
    pl.t[k] = t;
    pl.x[k] = x;
    pl.alt[k] = alt;
    pl.v[k] = std::sqrt(guess.energy[k]);
    pl.gamma[k] = guess.gamma[k];
    pl.gamma_ref[k] = ref.gamma[ki];
    pl.gamma_lo[k] = tube.lo[k];
    pl.gamma_hi[k] = tube.hi[k];
    pl.iw[k] = guess.iw[k];
    pl.alpha[k] = guess.iw[k] - guess.gamma[k];
    pl.tau[k] = tau[ki];
    pl.thrust[k] = thrustFromTau(c.p, tau[ki], guess.iw[ki] - guess.gamma[ki]);
    pl.torque[k] = guess.torque[ki];
    pl.alpha_e[k] = wingForces(c.p, pl.v[k], pl.alpha[k], pl.thrust[k]).alpha_e;
    if (k < n) {
      t += ps.delta[k] / pl.v[k];
      x += ps.delta[k] * std::cos(guess.gamma[k]);
      alt += ps.delta[k] * std::sin(guess.gamma[k]);
    }
  }
  double excursion = 0;
  for (size_t k = 0; k <= n; ++k) {
    excursion = std::max({excursion, pl.gamma[k] - pl.gamma_hi[k], pl.gamma_lo[k] - pl.gamma[k]});
  }
  res->tube_excursion = excursion;
  planExtremes(res);
}

void planExtremes(PlanResult* res) {
  const Plan& pl = res->plan;
  res->alt_gain = res->alt_drop = res->max_alpha_e = res->max_thrust = 0;
  for (size_t k = 0; k < pl.size(); ++k) {
    res->alt_drop = std::max(res->alt_drop, pl.alt[0] - pl.alt[k]);
    res->alt_gain = std::max(res->alt_gain, pl.alt[k] - pl.alt[0]);
    res->max_alpha_e = std::max(res->max_alpha_e, std::fabs(pl.alpha_e[k]));
    res->max_thrust = std::max(res->max_thrust, pl.thrust[k]);
  }
  res->duration = pl.size() > 0 ? pl.t.back() : 0;
}

void finalStatus(const PlannerContext& c, PlanResult* res) {
  res->status = SolveStatus::Solved;
  for (const auto& it : res->iterations) {
    if (it.status == SolveStatus::Inaccurate) res->status = SolveStatus::Inaccurate;
  }
  if (res->final_tube_width > c.s.loop.eps_tube && res->status == SolveStatus::Solved) {
    // the inner loop ran out of iterations before the tube closed: usable, but say so
    res->status = SolveStatus::Inaccurate;
    res->diagnosis = strprintf(
        "the tube width %.3g deg is still above planner.tube_eps_deg = %.3g deg after %d P2 iterations",
        res->final_tube_width * kDeg, c.s.loop.eps_tube * kDeg, c.s.loop.inner_max_iter);
  }
  if (res->max_gamma_dev > c.s.loop.eps_outer && res->status == SolveStatus::Solved) {
    // the outer loop stopped at its limit: the plan's gamma is not the gamma* its speed profile assumed
    res->status = SolveStatus::Inaccurate;
    res->diagnosis = strprintf(
        "the outer loop stopped at planner.outer_max_iter = %d with max |gamma* - gamma| = %.3g deg above "
        "planner.eps_deg = %.3g deg: the speed profile assumes a flight-path angle the plan does not fly",
        c.s.loop.outer_max_iter, res->max_gamma_dev * kDeg, c.s.loop.eps_outer * kDeg);
  }
}

}  // namespace tiltwing
