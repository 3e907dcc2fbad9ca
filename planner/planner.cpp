#include "planner/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>

#include "planner/aerodynamics.h"
#include "common/cancellation.h"
#include "planner/initial_guess.h"
#include "planner/path_mesh.h"
#include "planner/polynomial.h"
#include "planner/transition_dynamics.h"

namespace tiltwing {

namespace {

constexpr double kDeg = 180.0 / M_PI;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof(buf), f, ap);
  va_end(ap);
  return buf;
}

// tau that trims f(alpha, E, tau) = target with T <= T_bar (f grows with tau); NaN if none does
double trimTau(const AircraftParams& p, double alpha, double energy, double target) {
  double lo = 0, hi = p.thrust_max * thrustDenominator(p, alpha);
  if (!(hi > 0) || normalForce(p, alpha, energy, hi) < target || normalForce(p, alpha, energy, lo) > target) return NAN;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (normalForce(p, alpha, energy, mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Per-step alpha bounds from |alpha_e| <= alpha_e,max, the fit range and Table I: the interval of feasible
// alpha that contains (or is nearest to) alpha_ref. With the exact elimination of T, alpha_e is not monotone
// in alpha at fixed (E, tau): near hover angles T = tau / (cos a + lambda sin a - kappa) grows, the wake
// dominates and alpha_e falls again, so the feasible set can be two intervals. Returns false if empty.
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
      for (double c : {a - d, a + d}) {
        if (!found && c >= a_lo && c <= a_hi && ok(c)) {
          a = c;
          found = true;
        }
      }
    }
    if (!found) return false;
  }
  auto edge = [&](double inside, double limit) {  // walk from a feasible angle towards limit, then bisect
    const double dir = limit > inside ? 1 : -1;
    double x = inside;
    while (dir * (limit - x) > 0) {
      const double nx = dir > 0 ? std::min(x + step, limit) : std::max(x - step, limit);
      if (!ok(nx)) {
        double in = x, out = nx;
        for (int it = 0; it < 60; ++it) {
          const double m = 0.5 * (in + out);
          (ok(m) ? in : out) = m;
        }
        return in;
      }
      x = nx;
    }
    return limit;
  };
  *hi = edge(a, a_hi);
  *lo = edge(a, a_lo);
  return true;
}

struct Guess {
  std::vector<double> iw, zeta, gamma, energy;  // (N+1)
  std::vector<double> torque;                   // (N)
};

}  // namespace

PlanResult planTransition(const AircraftParams& p, const Path& path, const BoundaryConditions& bc,
                          const PlannerSettings& s, const PlanLog& log_fn) {
  const auto t_start = Clock::now();
  auto log = [&](const std::string& line) {
    if (log_fn) log_fn(line);
  };
  PlanResult res;

  // ---- input checks: inconsistent data is an input error, not a solver outcome ----
  for (double v : {bc.v0, bc.vf, bc.iw0, bc.omega0, bc.gamma0}) {
    if (!std::isfinite(v)) throw PlannerInputError("boundary: every value must be finite");
  }
  if (!(bc.v0 > 0)) throw PlannerInputError(fmt("boundary: V0_mps = %g must be positive", bc.v0));
  if (!(bc.vf > 0)) throw PlannerInputError(fmt("boundary: Vf_mps = %g must be positive", bc.vf));
  if (bc.v0 > p.speed_max || bc.vf > p.speed_max) {
    throw PlannerInputError(fmt("boundary: V0_mps = %g and Vf_mps = %g must not exceed the aircraft's V_bar = %g m/s",
                                bc.v0, bc.vf, p.speed_max));
  }
  if (bc.v0 < s.p1.v_min * (1 - 1e-12) || bc.vf < s.p1.v_min * (1 - 1e-12)) {
    throw PlannerInputError(fmt("boundary: V0_mps = %g and Vf_mps = %g must not be below p1.V_min_mps = %g", bc.v0,
                                bc.vf, s.p1.v_min));
  }
  if (bc.iw0 < p.iw_min || bc.iw0 > p.iw_max) {
    throw PlannerInputError(fmt("boundary: iw0_deg = %g is outside the tiltwing range [%g, %g] deg", bc.iw0 * kDeg,
                                p.iw_min * kDeg, p.iw_max * kDeg));
  }
  if (bc.gamma0 < p.gamma_min || bc.gamma0 > p.gamma_max) throw PlannerInputError("boundary: gamma0_deg out of range");
  const double length = path.length();
  // counted as a double first: a tiny step_m (1e-300 is in the reader's range) overflows a long
  const double n_steps = s.mesh.step_m > 0 ? std::ceil(length / s.mesh.step_m - 1e-9) : double(s.mesh.steps);
  if (n_steps > static_cast<double>(s.mesh.max_points)) {
    throw PlannerInputError(fmt("mesh: %.15g steps exceed mesh.max_points = %ld", n_steps, s.mesh.max_points));
  }
  const long steps = static_cast<long>(n_steps);
  if (steps < 2) throw PlannerInputError("mesh: needs at least 2 steps");

  // ---- DC table (Algorithm 1, first line) ----
  auto t0 = Clock::now();
  std::unique_ptr<DcDecomposition> dc;
  try {
    dc = std::make_unique<DcDecomposition>(p, s.dc);
  } catch (const std::invalid_argument& e) {
    throw PlannerInputError(e.what());
  }
  const double v_table_lo = 0.999 * std::min({s.p1.v_min, bc.v0, bc.vf});
  if (s.dc.mode == DcSettings::Mode::Table) dc->buildTable(v_table_lo, p.speed_max, p.thrust_max);
  res.time_dc = since(t0);
  res.dc_report = dc->report();
  if (s.dc.mode == DcSettings::Mode::Table) {
    log(fmt("DC table: %d nodes (V %.3g..%.3g m/s, tau 0..%.0f N), degree %d on alpha [%.0f, %.0f] deg, fit max %.3g N, "
            "curvature inflation <= %.3g, convex: %s, %.3f s",
            res.dc_report.nodes, v_table_lo, p.speed_max, p.thrust_max, s.dc.degree, s.dc.alpha_lo * kDeg,
            s.dc.alpha_hi * kDeg, res.dc_report.fit_max, res.dc_report.inflation_max,
            res.dc_report.convex ? "yes" : "NO", res.time_dc));
    if (!res.dc_report.convex) {
      log(fmt("warning: DC split not convex on the range (min g'' %.3g, min h'' %.3g)", res.dc_report.min_g2,
              res.dc_report.min_h2));
    }
  } else {
    log("DC: per-step splits (dc.mode = per_step)");
  }

  // ---- P1 on a mesh, with the initial trim imposed ----
  const double e0 = bc.v0 * bc.v0, ef = bc.vf * bc.vf;
  const double zeta0 = bc.omega0 / bc.v0;
  const double alpha0 = bc.iw0 - bc.gamma0;
  // trim acceleration at the start: a_0 of the tilt-aware start (NaN if the start cannot be trimmed)
  auto trimAccel0 = [&](const PathSamples& ps, const std::vector<double>& gam, const std::vector<double>& gam_rate) {
    const double tgt0 = p.mass * p.gravity * std::cos(gam[0]) + p.mass * e0 * gam_rate[0];
    const double tau0 = trimTau(p, alpha0, e0, tgt0);
    (void)ps;
    return (tau0 - energyCoefficient(p, gam_rate[0], s.p1.drag_device) * e0 - gravityTerm(p, gam[0])) / p.mass;
  };
  // `ramp`: add the tilt-aware start's acceleration envelope
  auto solveP1 = [&](const PathSamples& ps, const std::vector<double>& gam, const std::vector<double>& gam_rate,
                     bool ramp) {
    SpeedProfileProblem prob;
    prob.delta = ps.delta;
    prob.gamma = gam;
    prob.gamma_rate = gam_rate;
    prob.e0 = e0;
    prob.ef = ef;
    if (s.loop.fix_initial_trim) {
      // gamma_1 and gamma_2 do not depend on M: tau_0, tau_1 must trim the initial alpha (NOTES.md)
      const double tgt0 = p.mass * p.gravity * std::cos(gam[0]) + p.mass * e0 * gam_rate[0];
      const double tau0 = trimTau(p, alpha0, e0, tgt0);
      if (!std::isfinite(tau0)) {
        throw PlannerInputError(fmt("p1.fix_initial_trim: no thrust T <= T_bar trims the initial state (V0 = %g m/s, "
                                    "alpha_0 = i_w0 - gamma0 = %g deg); the wing and rotors cannot carry the weight "
                                    "there. Change iw0_deg, or set p1.fix_initial_trim: false",
                                    bc.v0, alpha0 * kDeg));
      }
      const double e1 =
          e0 + 2 * ps.delta[0] / p.mass * (tau0 - energyCoefficient(p, gam_rate[0], s.p1.drag_device) * e0 -
                                           gravityTerm(p, gam[0]));
      const double alpha1 = bc.iw0 + zeta0 * ps.delta[0] - bc.gamma0;
      const double tgt1 = p.mass * p.gravity * std::cos(gam[1]) + p.mass * e1 * gam_rate[1];
      const double tau1 = trimTau(p, alpha1, std::max(e1, 1e-9), tgt1);
      if (!std::isfinite(tau1)) {
        throw PlannerInputError("p1.fix_initial_trim: no thrust T <= T_bar trims step 1; set p1.fix_initial_trim: false");
      }
      prob.fixed_tau_index = {0, 1};
      prob.fixed_tau_value = {tau0, tau1};
    }
    if (ramp) {
      // tilt-aware start: the envelope a constant-jerk ramp from the trim acceleration a_0 reaches at each s,
      // a(s) = a_0 + j t(s) with s = V0 t + a_0 t^2/2 + j t^3/6 (for braking, a_0 - j t and -j t^3/6).
      // P1 rides it while it binds, which makes the plan's start exactly that ramp
      double a0 = trimAccel0(ps, gam, gam_rate);
      if (!std::isfinite(a0)) a0 = 0;
      const double j = s.p1.start_jerk, sign = a0 >= 0 ? 1 : -1, v0 = bc.v0;
      const size_t nn = ps.delta.size();
      prob.accel_hi.assign(nn, p.accel_max);
      prob.accel_lo.assign(nn, p.accel_min);
      auto dist = [&](double t) { return v0 * t + 0.5 * a0 * t * t + sign * j * t * t * t / 6; };
      const double t_end = (sign > 0 ? p.accel_max - a0 : a0 - p.accel_min) / j;  // the ramp reaches the limit
      for (size_t k = 0; k < nn; ++k) {
        double lo = 0, hi = t_end;
        if (dist(hi) <= ps.s[k]) continue;  // past the ramp: the aircraft's limits
        for (int it = 0; it < 80; ++it) {
          const double m = 0.5 * (lo + hi);
          (dist(m) < ps.s[k] ? lo : hi) = m;
        }
        const double t = 0.5 * (lo + hi);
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
  };
  auto solveP1Full = [&](const PathSamples& ps, const std::vector<double>& gam, const std::vector<double>& gam_rate) {
    return solveP1(ps, gam, gam_rate, s.p1.start_jerk > 0);
  };

  std::vector<double> mesh = uniformMesh(length, steps);
  res.uniform_points = mesh.size();
  PathSamples ps = discretisePath(path, mesh);
  t0 = Clock::now();
  SpeedProfileResult p1 = solveP1Full(ps, ps.gamma, ps.gamma_rate);
  if (s.mesh.graded && usable(p1.status)) {
    // delta_k <= c min(m E / |f'|, E / a_max) at the trim, from the uniform-mesh P1 profile
    const std::vector<double> coarse_s = mesh, coarse_e = p1.energy, coarse_tau = p1.tau;
    std::vector<double> coarse_alpha(coarse_tau.size(), alpha0);
    {
      double prev = alpha0;
      for (size_t k = 0; k < coarse_tau.size(); ++k) {
        const double tgt = p.mass * p.gravity * std::cos(ps.gamma[k]) + p.mass * coarse_e[k] * ps.gamma_rate[k];
        const double a_hi = std::min(p.alpha_max, dc->alphaHi()), a_lo = std::max(p.alpha_min, dc->alphaLo());
        // coarse trim by bisection (f grows with alpha on the fit range); only sizes the steps
        double lo = a_lo, hi = a_hi;
        if (normalForce(p, hi, coarse_e[k], coarse_tau[k]) < tgt) {
          coarse_alpha[k] = hi;
        } else if (normalForce(p, lo, coarse_e[k], coarse_tau[k]) > tgt) {
          coarse_alpha[k] = lo;
        } else {
          for (int it = 0; it < 60; ++it) {
            const double m = 0.5 * (lo + hi);
            (normalForce(p, m, coarse_e[k], coarse_tau[k]) < tgt ? lo : hi) = m;
          }
          coarse_alpha[k] = 0.5 * (lo + hi);
        }
        prev = coarse_alpha[k];
      }
      (void)prev;
    }
    const double c = s.mesh.grade_factor, d_uni = length / steps;
    auto max_step = [&](double sq) {
      auto it = std::upper_bound(coarse_s.begin(), coarse_s.end(), sq);
      size_t j = it == coarse_s.begin() ? 0 : static_cast<size_t>(it - coarse_s.begin()) - 1;
      j = std::min(j, coarse_tau.size() - 1);
      const double w = (sq - coarse_s[j]) / (coarse_s[j + 1] - coarse_s[j]);
      const double e = std::max((1 - w) * coarse_e[j] + w * coarse_e[j + 1], 1e-12);
      const double slope = std::fabs(normalForceSlope(p, coarse_alpha[j], e, coarse_tau[j]));
      double d = d_uni;
      if (slope > 0) d = std::min(d, c * p.mass * e / slope);
      d = std::min(d, s.mesh.grade_energy_factor * e / std::max(std::fabs(p.accel_max), std::fabs(p.accel_min)));
      return d;
    };
    try {
      mesh = refineMesh(mesh, max_step, s.mesh.max_points);
    } catch (const std::length_error& e) {
      throw PlannerInputError(std::string("mesh: ") + e.what());
    }
    ps = discretisePath(path, mesh);
    p1 = solveP1Full(ps, ps.gamma, ps.gamma_rate);
  }
  res.time_p1 = since(t0);
  res.mesh_points = mesh.size();
  const size_t n = mesh.size() - 1;
  res.min_step = *std::min_element(ps.delta.begin(), ps.delta.end());
  log(fmt("mesh: %zu uniform points, %zu after grading (smallest step %.3g m)", res.uniform_points, res.mesh_points,
          res.min_step));

  res.p1_status = p1.status;
  res.p1_objective = p1.objective;
  res.p1_energy = p1.energy_term;
  res.p1_time = p1.time;
  res.p1_solver = p1.solver;
  log(fmt("P1 (%s): %s, objective %.6f (energy %.6f + w_t %.3g x time %.3f s), %.3f s", p1.solver.c_str(),
          toString(p1.status), p1.objective, p1.energy_term, s.p1.time_weight, p1.time, res.time_p1));
  if (!usable(p1.status)) {
    res.status = p1.status;
    res.diagnosis = "P1 speed profile " + std::string(toString(p1.status)) + ": " + p1.message;
    res.time_total = since(t_start);
    return res;
  }

  // ---- outer loop: gamma* <- gamma ----
  std::vector<double> gstar = ps.gamma, gstar_rate = ps.gamma_rate;  // (N)
  Guess guess;
  TubeProblem tp;
  TubeSolution sol;
  std::vector<double> tube_lo, tube_hi;
  const double mg = p.mass * p.gravity;
  const bool exact_tilt = s.tube.exact_tilt_step;
  bool converged_outer = false;
  for (int outer = 1; outer <= s.loop.outer_max_iter; ++outer) {
    res.outer_iterations = outer;
    if (outer > 1) {
      t0 = Clock::now();
      p1 = solveP1Full(ps, gstar, gstar_rate);
      res.time_p1 += since(t0);
      res.p1_status = p1.status;
      res.p1_objective = p1.objective;
      res.p1_energy = p1.energy_term;
      res.p1_time = p1.time;
      log(fmt("outer %d: P1 (%s) on gamma* <- gamma: %s, objective %.6f, %.3f s", outer, p1.solver.c_str(),
              toString(p1.status), p1.objective, since(t0)));
      if (!usable(p1.status)) {
        res.status = p1.status;
        res.diagnosis = fmt("P1 on the updated flight-path angle (outer iteration %d) %s: ", outer,
                            toString(p1.status)) + p1.message;
        res.time_total = since(t_start);
        return res;
      }
    }
    const std::vector<double>& tau = p1.tau;
    guess.energy = p1.energy;

    // ---- initial feasible guess: trim, tracking torque, simulation of (29)-(31) ----
    t0 = Clock::now();
    std::vector<double> target(n);
    for (size_t k = 0; k < n; ++k) target[k] = mg * std::cos(gstar[k]) + p.mass * guess.energy[k] * gstar_rate[k];
    const auto fk = [&](int k, double a) { return normalForce(p, a, guess.energy[k], tau[k]); };
    // each step's alpha interval is the one around the previous step's trim: a transition moves through them
    const auto bounds = [&](int k, double ref, double* lo, double* hi) {
      return alphaBounds(p, *dc, s.tube.alpha_e_max, guess.energy[k], tau[k], ref, lo, hi);
    };
    const TrimResult trim = trimAngles(fk, target, bounds, alpha0);
    if (trim.empty_step >= 0) {
      const size_t k = static_cast<size_t>(trim.empty_step);
      res.status = SolveStatus::Infeasible;
      res.diagnosis = fmt("no angle of attack in the fit range keeps |alpha_e| <= %.3g deg at step k = %zu "
                          "(s = %.2f m, V = %.2f m/s, tau = %.0f N)", s.tube.alpha_e_max * kDeg, k, ps.s[k],
                          std::sqrt(guess.energy[k]), tau[k]);
      res.time_total = since(t_start);
      return res;
    }
    tp.alpha_lo = trim.alpha_lo;
    tp.alpha_hi = trim.alpha_hi;
    std::string trim_note;
    if (trim.untrimmed > 0) {
      trim_note = trim.message + fmt(" (s = %.1f..%.1f m, V = %.2f..%.2f m/s)", ps.s[trim.first_untrimmed],
                                     ps.s[trim.last_untrimmed], std::sqrt(guess.energy[trim.first_untrimmed]),
                                     std::sqrt(guess.energy[trim.last_untrimmed]));
      log("warning: " + trim_note);
    }
    std::vector<double> iw_ref(n + 1);
    for (size_t k = 0; k < n; ++k) iw_ref[k] = std::clamp(trim.alpha[k] + gstar[k], p.iw_min, p.iw_max);
    iw_ref[n] = iw_ref[n - 1];
    iw_ref[0] = bc.iw0;
    const TiltTracker tracker =
        designTiltTracker(p, ps.delta, guess.energy, iw_ref, s.loop.lqr_q_iw, s.loop.lqr_q_rate, exact_tilt);
    guess.iw.assign(n + 1, bc.iw0);
    guess.zeta.assign(n + 1, zeta0);
    guess.gamma.assign(n + 1, bc.gamma0);
    guess.torque.assign(n, 0.0);
    for (size_t k = 0; k < n; ++k) {
      const double e_i = guess.iw[k] - tracker.iw_ref[k], e_z = guess.zeta[k] - tracker.zeta_ref[k];
      const double m = std::clamp(tracker.m_ff[k] - tracker.k_iw[k] * e_i - tracker.k_zeta[k] * e_z, p.torque_min,
                                  p.torque_max);
      guess.torque[k] = m;
      guess.zeta[k + 1] = tiltRateDecay(guess.energy[k], guess.energy[k + 1], exact_tilt) * guess.zeta[k] +
                          tiltTorqueGain(p, guess.energy[k], guess.energy[k + 1], ps.delta[k], exact_tilt) * m;
      guess.iw[k + 1] = guess.iw[k] + ps.delta[k] * guess.zeta[k];
      const double a = guess.iw[k] - guess.gamma[k];
      guess.gamma[k + 1] = std::clamp(gammaStep(p, guess.gamma[k], ps.delta[k], guess.energy[k], fk(static_cast<int>(k), a)),
                                      p.gamma_min, p.gamma_max);
    }
    {
      // the most negative per-step gain of the explicit gamma step: below -1 the step is unstable (NOTES.md)
      double worst = 1;
      for (size_t k = 0; k < n; ++k) {
        const double sl = normalForceSlope(p, trim.alpha[k], guess.energy[k], tau[k]);
        worst = std::min(worst, gammaStepGain(p, ps.delta[k], guess.energy[k], sl));
      }
      res.worst_step_gain = worst;
      double gdev = 0;
      for (size_t k = 0; k < n; ++k) gdev = std::max(gdev, std::fabs(guess.gamma[k] - gstar[k]));
      log(fmt("guess: trim alpha %.1f..%.1f deg, lowest explicit step gain 1 - delta f'/(m E) = %.3g, "
              "max |gamma - gamma*| %.3g deg, %.3f s",
              *std::min_element(trim.alpha.begin(), trim.alpha.end()) * kDeg,
              *std::max_element(trim.alpha.begin(), trim.alpha.end()) * kDeg, worst, gdev * kDeg, since(t0)));
    }

    // ---- inner loop: sequential tube programs ----
    tp.delta = ps.delta;
    tp.tau = tau;
    tp.gamma_ref = gstar;
    tp.iw0 = bc.iw0;
    tp.zeta0 = zeta0;
    tp.gamma0 = bc.gamma0;
    tp.g.resize(n);
    tp.h.resize(n);
    TubeWarmStart warm;  // primal-dual point of the previous inner iteration
    std::vector<DcPair> pairs(n);             // (N) DC pairs at (E_k, tau_k); tau is fixed in this outer
    std::vector<double> pairs_energy(n, -1);  // (N) the E_k each pair was made for
    for (int inner = 1; inner <= s.loop.inner_max_iter; ++inner) {
      t0 = Clock::now();
      tp.energy = guess.energy;
      tp.gamma_guess = guess.gamma;
      tp.iw_guess = guess.iw;
      tp.zeta_guess = guess.zeta;
      tp.torque_guess = guess.torque;
      for (size_t k = 0; k < n; ++k) {
        // per-step DC splits cost ~40 us each: poll for a stop on long meshes
        if (k % 1024 == 0) throwIfCancelled("the P2 tube program's set-up");
        // the alpha interval where the guess flies (it may have left the trim's)
        const double a_guess = guess.iw[k] - guess.gamma[k];
        double lo = 0, hi = 0;
        if (alphaBounds(p, *dc, s.tube.alpha_e_max, tp.energy[k], tau[k], a_guess, &lo, &hi)) {
          tp.alpha_lo[k] = lo;
          tp.alpha_hi[k] = hi;
        }
        if (pairs_energy[k] != tp.energy[k]) {
          if (s.dc.mode == DcSettings::Mode::PerStep) {
            // the split's own diagnostics stand in for the table's
            DcSplitResult split = dc->split(tp.energy[k], tau[k]);
            res.dc_report.add(split);
            pairs[k] = std::move(split.pair);
          } else {
            pairs[k] = dc->at(tp.energy[k], tau[k]);
          }
          pairs_energy[k] = tp.energy[k];
        }
        quadraticRefit(*dc, pairs[k], guess.iw[k] - guess.gamma[k], s.tube.refit_half_width, &tp.g[k], &tp.h[k]);
      }
      sol = solveTubeProgram(p, tp, s.tube, &warm);
      const double t_solve = since(t0);
      res.time_p2 += t_solve;
      IterationRecord rec;
      rec.outer = outer;
      rec.inner = inner;
      rec.status = sol.status;
      rec.solver_iterations = sol.iterations;
      rec.objective = sol.objective;
      rec.time_s = t_solve;
      if (!usable(sol.status)) {
        res.iterations.push_back(rec);
        log(fmt("P2 outer %d inner %d: %s after %d IPOPT iterations, %.3f s", outer, inner, toString(sol.status),
                sol.iterations, t_solve));
        res.status = sol.status;
        res.diagnosis = sol.message;
        // an iteration limit is its own cause: the hint would send the user after the wrong setting
        if (!trim_note.empty() && sol.status != SolveStatus::IterationLimit) {
          res.diagnosis += ". Likely cause: " + trim_note +
                           ". The wing cannot carry the weight within the alpha_e bound there: a backward transition "
                           "needs a climbing path (NOTES.md), or relax tube.alpha_e_max_deg";
        }
        res.time_total = since(t_start);
        return res;
      }
      tightTube(p, tp, sol.iw, &tube_lo, &tube_hi);
      double width = 0;
      for (size_t k = 0; k <= n; ++k) width = std::max(width, tube_hi[k] - tube_lo[k]);
      // update the guess through the nonlinear dynamics (30)-(31), (39)-(40)
      guess.torque = sol.torque;
      guess.iw[0] = bc.iw0;
      guess.zeta[0] = zeta0;
      guess.gamma[0] = bc.gamma0;
      std::vector<double> energy_new = guess.energy;
      for (size_t k = 0; k < n; ++k) {
        guess.zeta[k + 1] = tiltRateDecay(guess.energy[k], guess.energy[k + 1], exact_tilt) * guess.zeta[k] +
                            tiltTorqueGain(p, guess.energy[k], guess.energy[k + 1], ps.delta[k], exact_tilt) *
                                guess.torque[k];
        guess.iw[k + 1] = guess.iw[k] + ps.delta[k] * guess.zeta[k];
        const double a = guess.iw[k] - guess.gamma[k];
        guess.gamma[k + 1] = std::clamp(gammaStep(p, guess.gamma[k], ps.delta[k], guess.energy[k], fk(static_cast<int>(k), a)),
                                        p.gamma_min, p.gamma_max);
        if (s.loop.update_energy) {
          energy_new[k + 1] = std::max(energyStep(p, energy_new[k], ps.delta[k], thrustFromTau(p, tau[k], a), a,
                                                  guess.gamma[k]), 1e-6);
        }
      }
      if (s.loop.update_energy) guess.energy = energy_new;
      double gdev = 0;
      for (size_t k = 0; k < n; ++k) gdev = std::max(gdev, std::fabs(guess.gamma[k] - gstar[k]));
      rec.tube_width_max_deg = width * kDeg;
      rec.gamma_dev_max_deg = gdev * kDeg;
      res.iterations.push_back(rec);
      log(fmt("P2 outer %d inner %d: %s in %d IPOPT iterations, objective %.4g, tube width %.3g deg, "
              "max |gamma - gamma*| %.3g deg, %.3f s",
              outer, inner, toString(sol.status), sol.iterations, sol.objective, width * kDeg, gdev * kDeg, t_solve));
      res.final_tube_width = width;
      if (width <= s.loop.eps_tube) break;
    }
    double dev = 0;
    for (size_t k = 0; k < n; ++k) dev = std::max(dev, std::fabs(gstar[k] - guess.gamma[k]));
    res.max_gamma_dev = dev;
    if (dev <= s.loop.eps_outer) {
      converged_outer = true;
      break;
    }
    if (outer < s.loop.outer_max_iter) {
      // gamma* <- gamma, gamma*' <- gamma' (Algorithm 1)
      for (size_t k = 0; k < n; ++k) gstar[k] = guess.gamma[k];
      for (size_t k = 0; k + 1 < n; ++k) gstar_rate[k] = (gstar[k + 1] - gstar[k]) / ps.delta[k];
      gstar_rate[n - 1] = gstar_rate[n - 2];
    }
  }
  log(fmt("outer loop: max |gamma* - gamma| = %.3g deg after %d iteration(s) (epsilon %.3g deg)%s",
          res.max_gamma_dev * kDeg, res.outer_iterations, s.loop.eps_outer * kDeg,
          converged_outer ? "" : ", limit reached"));

  // ---- reconstruction (26)-(27) ----
  Plan& pl = res.plan;
  pl.resize(n + 1);
  const std::vector<double>& tau = p1.tau;
  double t = 0, x = ps.x[0], alt = ps.alt[0];
  for (size_t k = 0; k <= n; ++k) {
    const size_t ki = std::min(k, n - 1);  // inputs on the last point repeat the previous one
    pl.s[k] = ps.s[k];
    pl.t[k] = t;
    pl.x[k] = x;
    pl.alt[k] = alt;
    pl.v[k] = std::sqrt(guess.energy[k]);
    pl.gamma[k] = guess.gamma[k];
    pl.gamma_ref[k] = gstar[ki];
    pl.gamma_lo[k] = tube_lo[k];
    pl.gamma_hi[k] = tube_hi[k];
    pl.iw[k] = guess.iw[k];
    const double a_in = guess.iw[ki] - guess.gamma[ki];
    pl.alpha[k] = guess.iw[k] - guess.gamma[k];
    pl.tau[k] = tau[ki];
    pl.thrust[k] = thrustFromTau(p, tau[ki], a_in);
    pl.torque[k] = guess.torque[ki];
    pl.alpha_e[k] = wingForces(p, pl.v[k], pl.alpha[k], pl.thrust[k]).alpha_e;
    if (k < n) {
      t += ps.delta[k] / pl.v[k];
      x += ps.delta[k] * std::cos(guess.gamma[k]);
      alt += ps.delta[k] * std::sin(guess.gamma[k]);
    }
  }
  // diagnostics
  double excursion = 0;
  for (size_t k = 0; k <= n; ++k) {
    excursion = std::max({excursion, pl.gamma[k] - pl.gamma_hi[k], pl.gamma_lo[k] - pl.gamma[k]});
    res.alt_drop = std::max(res.alt_drop, pl.alt[0] - pl.alt[k]);
    res.alt_gain = std::max(res.alt_gain, pl.alt[k] - pl.alt[0]);
    res.max_alpha_e = std::max(res.max_alpha_e, std::fabs(pl.alpha_e[k]));
    res.max_thrust = std::max(res.max_thrust, pl.thrust[k]);
  }
  res.tube_excursion = excursion;
  res.duration = pl.t[n];
  res.status = SolveStatus::Solved;
  for (const auto& it : res.iterations) {
    if (it.status == SolveStatus::Inaccurate) res.status = SolveStatus::Inaccurate;
  }
  if (res.final_tube_width > s.loop.eps_tube && res.status == SolveStatus::Solved) {
    // the inner loop ran out of iterations before the tube closed: usable, but say so
    res.status = SolveStatus::Inaccurate;
    res.diagnosis = fmt("the tube width %.3g deg is still above planner.tube_eps_deg = %.3g deg after %d P2 iterations",
                        res.final_tube_width * kDeg, s.loop.eps_tube * kDeg, s.loop.inner_max_iter);
  }
  res.time_total = since(t_start);
  log(fmt("done: %s, t_f %.2f s, altitude %+.2f / -%.2f m, max alpha_e %.2f deg, max T %.0f N, final V %.3f m/s, "
          "gamma outside tube by <= %.3g deg, %.3f s total",
          toString(res.status), res.duration, res.alt_gain, res.alt_drop, res.max_alpha_e * kDeg, res.max_thrust,
          pl.v[n], res.tube_excursion * kDeg, res.time_total));
  return res;
}

}  // namespace tiltwing
