// The refinement stage: set-up of the collocation program from Algorithm 1's plan, continuation on the
// path band, IPOPT, and the refined plan with its residuals.
#include "planner/refinement.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "planner/aerodynamics.h"
#include "planner/ipopt_linear_solver.h"
#include "common/cancellation.h"
#include "common/format.h"
#include "planner/ipopt_status.h"
#include "planner/longitudinal_dynamics.h"
#include "planner/refinement_nlp.h"
#include "planner/structured_ipm.h"
#include "planner/tnlp_stage_program.h"

namespace tiltwing {

namespace {

constexpr double kDeg = 180.0 / M_PI;
using Clock = std::chrono::steady_clock;

struct StageOutcome {
  SolveStatus status = SolveStatus::NumericalError;
  std::string message;
  int iterations = 0;
};

StageOutcome solveStage(CollocationNlp* nlp, const RefineSettings& s) {
  StageOutcome out;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("print_level", s.print_level);
  useRepeatableMumps(o);
  o.SetIntegerValue("mumps_permuting_scaling", 0);
  o.SetStringValue("nlp_scaling_method", "user-scaling");
  o.SetStringValue("mu_strategy", "adaptive");
  o.SetNumericValue("tol", s.tol);
  o.SetNumericValue("constr_viol_tol", 1e-8);
  o.SetIntegerValue("max_iter", s.max_iter);
  o.SetNumericValue("max_cpu_time", s.max_cpu_s);
  // the collocation rows are exact to the last digit at the solution; keep the bounds exact too
  o.SetNumericValue("bound_relax_factor", 0.0);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.message = "IPOPT: initialisation failed (options)";
    return out;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
  if (st == Ipopt::User_Requested_Stop) throwIfCancelled("the refinement stage (IPOPT)");
  out.status = ipoptStatus(st, "refine", &out.message);
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  if (Ipopt::IsValid(stats)) out.iterations = stats->IterationCount();
  return out;
}

// The same program by the block-tridiagonal interior point: stage k holds node k's variables and the rows
// of step k and node k; t_f, in every step's defects, is the one global variable. The solution goes back
// into `nlp` as IPOPT's finalize_solution would put it.
StageOutcome solveStageStructured(CollocationNlp* nlp, const RefineSettings& s) {
  StageOutcome out;
  const int n = nlp->numVars(), m = nlp->numRows(), nodes = nlp->nodes(), steps = nodes - 1;
  constexpr int kV = CollocationNlp::kVarsPerNode;
  std::vector<int> vs(n), vl(n), rs(m);
  for (int i = 0; i < n; ++i) {
    vs[i] = i == nlp->tfIndex() ? -1 : i / kV;
    vl[i] = i == nlp->tfIndex() ? 0 : i % kV;
  }
  const int defect_rows = CollocationNlp::kDefects * steps;  // the node rows follow them
  for (int r = 0; r < m; ++r)
    rs[r] = r < defect_rows ? r / CollocationNlp::kDefects : (r - defect_rows) / CollocationNlp::kNodeRows;
  // the time limit as IPOPT's, on the wall clock: a failing solve ends, never hangs
  struct TimedProgram : ScaledTnlpStageProgram {
    using ScaledTnlpStageProgram::ScaledTnlpStageProgram;
    Clock::time_point deadline;
    bool stopRequested() override { return cancelRequested() || Clock::now() > deadline; }
  } prog(*nlp, nodes, std::move(vs), std::move(vl), std::move(rs));
  prog.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.max_cpu_s));
  StructuredIpmSettings is;
  is.nonconvex = true;
  is.max_iter = s.max_iter;
  is.tol = s.tol;
  // on the scaled rows: the smallest row scale is 1/100 (the x defect), so 1e-10 here is IPOPT's
  // constr_viol_tol of 1e-8 on the unscaled rows
  is.feas_tol = 1e-10;
  is.print_level = s.print_level;
  StructuredIpm<kV, CollocationNlp::kDefects> ipm(is);
  std::string error;
  if (!ipm.setup(prog, &error)) {
    out.message = "structured interior point: " + error;
    return out;
  }
  IpmPoint point;
  const StructuredIpmResult r = ipm.solve(prog, &point, false);
  if (r.cancelled) throwIfCancelled("the refinement stage (structured interior point)");
  out.status = r.status;
  out.iterations = r.iterations;
  const std::string why = r.cancelled ? "the time limit max_cpu_s = " + std::to_string(s.max_cpu_s) + " s" : r.message;
  out.message = "structured interior point: " + std::string(toString(r.status)) + " after " +
                std::to_string(r.iterations) + " iterations" + (why.empty() ? "" : " (" + why + ")");
  if (!point.valid()) return out;
  std::vector<double> x, lambda, g(m);
  prog.unscalePoint(point, &x, &lambda);
  nlp->eval_g(n, x.data(), true, m, g.data());
  nlp->finalize_solution(r.status == SolveStatus::Solved ? Ipopt::SUCCESS : Ipopt::STOP_AT_ACCEPTABLE_POINT, n,
                         x.data(), nullptr, nullptr, m, g.data(), lambda.data(), r.objective, nullptr, nullptr);
  return out;
}

// the row whose bound is violated most at the solver's last point, in its scaled units
std::string worstRow(const CollocationNlp& nlp, const CollocationProblem& prob, const double* lo,
                     const double* hi) {
  const std::vector<double>& g = nlp.constraintValues();
  const std::vector<double>& x = nlp.solution();
  if (g.empty()) return "";
  double worst = 0;
  int wr = -1;
  for (int r = 0; r < nlp.numRows(); ++r) {
    const double v = std::max(lo[r] - g[r], g[r] - hi[r]);
    if (v > worst) worst = v, wr = r;
  }
  if (wr < 0) return "";
  int k = 0;
  const char* name = nlp.rowName(wr, &k);
  const double t = x[nlp.tfIndex()] * prob.sigma[std::min<size_t>(k, prob.sigma.size() - 1)];
  return std::string("most violated: ") + name + " at node k = " + std::to_string(k) +
         strprintf(" (t = %.2f s, x = %.1f m, V = %.2f m/s), by %.3g", t, x[nlp.var(k, CollocationNlp::X)],
                x[nlp.var(k, CollocationNlp::V)], worst);
}

}  // namespace

DynamicsResiduals dynamicsResiduals(const AircraftParams& p, const Plan& plan) {
  DynamicsResiduals r;
  const size_t n = plan.size();
  if (n < 3) return r;
  double w = 0, sa = 0, sn = 0, sm = 0, wm = 0;
  const double g = p.gravity, mbar = std::max(std::fabs(p.torque_min), std::fabs(p.torque_max));
  auto rates = [&](size_t k) {
    return longitudinalRates<double>(p, std::max(plan.v[k], 1e-6), plan.gamma[k], plan.iw[k], plan.thrust[k]);
  };
  auto ra = rates(0);
  for (size_t k = 0; k + 1 < n; ++k) {
    const double h = plan.t[k + 1] - plan.t[k];
    if (!(h > 0)) continue;
    const auto rb = rates(k + 1);
    const double ea = ((plan.v[k + 1] - plan.v[k]) / h - 0.5 * (ra.accel + rb.accel)) / g;
    const double vm = 0.5 * (plan.v[k] + plan.v[k + 1]);
    const double en = vm * ((plan.gamma[k + 1] - plan.gamma[k]) / h - 0.5 * (ra.gamma_rate + rb.gamma_rate)) / g;
    sa += h * ea * ea;
    sn += h * en * en;
    w += h;
    r.accel_max_g = std::max(r.accel_max_g, std::fabs(ea));
    r.normal_max_g = std::max(r.normal_max_g, std::fabs(en));
    ra = rb;
    if (k + 2 < n) {
      // (3) with the torque held over each step: the change of the i_w slope across node k+1
      const double h1 = plan.t[k + 2] - plan.t[k + 1];
      if (h1 > 0) {
        const double s0 = (plan.iw[k + 1] - plan.iw[k]) / h, s1 = (plan.iw[k + 2] - plan.iw[k + 1]) / h1;
        const double lhs = p.wing_inertia * (s1 - s0) / (0.5 * (h + h1));
        const double rhs = (plan.torque[k] * h + plan.torque[k + 1] * h1) / (h + h1);
        const double em = (lhs - rhs) / mbar;
        sm += 0.5 * (h + h1) * em * em;
        wm += 0.5 * (h + h1);
        r.torque_max = std::max(r.torque_max, std::fabs(em));
      }
    }
  }
  if (w > 0) r.accel_rms_g = std::sqrt(sa / w), r.normal_rms_g = std::sqrt(sn / w);
  if (wm > 0) r.torque_rms = std::sqrt(sm / wm);
  return r;
}

RefineResult refineTrajectory(const AircraftParams& p, const Path& path, const BoundaryConditions& bc,
                              const RefineLimits& lim, const RefineSettings& s, const Plan& guess) {
  const auto t_start = Clock::now();
  RefineResult res;
  const size_t nodes = guess.size();
  if (nodes < 3 || !(guess.t.back() > guess.t.front())) {
    res.status = SolveStatus::NumericalError;
    res.diagnosis = "refine: the initial plan has fewer than 3 points or no duration";
    return res;
  }
  // node times of the guess, normalised; steps of zero length are dropped
  std::vector<size_t> keep;
  const double t0 = guess.t.front(), tf = guess.t.back() - t0;
  for (size_t k = 0; k < nodes; ++k) {
    if (!keep.empty() && !(guess.t[k] - guess.t[keep.back()] > 1e-9 * tf)) continue;
    keep.push_back(k);
  }
  keep.back() = nodes - 1;

  CollocationProblem prob;
  prob.path = &path;
  for (size_t k : keep) prob.sigma.push_back((guess.t[k] - t0) / tf);
  prob.sigma.front() = 0;
  prob.sigma.back() = 1;
  prob.x0 = 0;
  prob.alt0 = path.altitude(0);
  prob.v0 = bc.v0;
  prob.gamma0 = bc.gamma0;
  prob.iw0 = bc.iw0;
  prob.omega0 = bc.omega0;
  prob.xf = path.xEnd();
  prob.altf = path.altitude(path.xEnd());
  prob.vf = bc.vf;
  prob.final_trim = s.final_trim;
  prob.gammaf = path.slopeAngle(path.xEnd());
  prob.v_min = lim.v_min;
  prob.v_max = p.speed_max;
  prob.gamma_max = std::min(s.gamma_max, p.gamma_max);
  prob.iw_min = p.iw_min;
  prob.iw_max = p.iw_max;
  prob.alpha_min = p.alpha_min;
  prob.alpha_max = p.alpha_max;
  const double keep_share = 1 - s.input_margin;
  prob.thrust_max = keep_share * p.thrust_max;
  prob.torque_lo = keep_share * p.torque_min;
  prob.torque_hi = keep_share * p.torque_max;
  const double ae_max = lim.alpha_e_max - s.alpha_e_margin;
  if (!(ae_max > 0)) {
    res.status = SolveStatus::Infeasible;
    res.diagnosis = "refine: refine.alpha_e_margin_deg leaves no effective angle of attack";
    return res;
  }
  prob.sin_alpha_e_max = std::sin(ae_max);
  prob.accel_lo = p.accel_min;
  prob.accel_hi = p.accel_max;
  prob.band = s.path_band_m;
  prob.tf_lo = 0.1 * tf;
  prob.tf_hi = 10 * tf;
  prob.time_weight = lim.time_weight;
  prob.path_weight = s.path_weight;
  prob.torque_rate_weight = s.torque_rate_weight;
  prob.thrust_rate_weight = s.thrust_rate_weight;
  if (std::fabs(bc.gamma0) > prob.gamma_max || (s.final_trim && std::fabs(prob.gammaf) > prob.gamma_max)) {
    res.status = SolveStatus::Infeasible;
    res.diagnosis = strprintf("refine: the path's flight-path angle at an end (start %.3g deg, end %.3g deg) "
                              "exceeds refine.gamma_max_deg = %.3g deg",
                              bc.gamma0 * kDeg, prob.gammaf * kDeg, prob.gamma_max * kDeg);
    return res;
  }

  // the start: Algorithm 1's states and inputs, clipped into the bounds; its altitude is pulled onto the path
  // band, since its climb is what the refinement removes
  const int n = static_cast<int>(keep.size()) - 1;
  std::vector<double> x0(CollocationNlp::kVarsPerNode * (n + 1));
  for (int j = 0; j <= n; ++j) {
    const size_t k = keep[j];
    double* z = x0.data() + CollocationNlp::kVarsPerNode * j;
    const double xp = std::clamp(guess.x[k] - guess.x.front(), 0.0, prob.xf);
    const double ap = path.altitude(xp);
    z[CollocationNlp::X] = xp;
    z[CollocationNlp::Alt] = std::clamp(guess.alt[k], ap - 0.5 * prob.band, ap + 0.5 * prob.band);
    z[CollocationNlp::V] = std::clamp(guess.v[k], prob.v_min, prob.v_max);
    z[CollocationNlp::Gamma] = std::clamp(guess.gamma[k], -prob.gamma_max, prob.gamma_max);
    z[CollocationNlp::Iw] = std::clamp(guess.iw[k], prob.iw_min, prob.iw_max);
    const size_t ka = j > 0 ? keep[j - 1] : keep[0], kb = j < n ? keep[j + 1] : keep[n];
    z[CollocationNlp::Omega] = (guess.iw[kb] - guess.iw[ka]) / (guess.t[kb] - guess.t[ka]);
    z[CollocationNlp::T] = std::clamp(guess.thrust[k], 0.0, prob.thrust_max);
    if (j < n) z[CollocationNlp::M] = std::clamp(guess.torque[k], prob.torque_lo, prob.torque_hi);
  }
  x0.back() = tf;

  CollocationNlp* nlp_raw = new CollocationNlp(p, prob, x0);
  Ipopt::SmartPtr<CollocationNlp> nlp = nlp_raw;
  StageOutcome out;
  try {
    out = s.structured ? solveStageStructured(nlp_raw, s) : solveStage(nlp_raw, s);
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    out.status = SolveStatus::NumericalError;
    out.message = std::string(s.structured ? "structured interior point" : "IPOPT") + ": exception: " + e.what();
  }
  res.iterations += out.iterations;
  res.stages = 1;
  res.status = out.status;
  if (!usable(out.status)) {
    std::vector<double> lo(nlp->numRows()), hi(nlp->numRows()), xl(nlp->numVars()), xu(nlp->numVars());
    nlp->get_bounds_info(nlp->numVars(), xl.data(), xu.data(), nlp->numRows(), lo.data(), hi.data());
    res.diagnosis = "refinement stage (full-dynamics collocation) " + std::string(toString(out.status)) + ": " +
                    out.message;
    const std::string w = worstRow(*nlp, prob, lo.data(), hi.data());
    if (!w.empty()) res.diagnosis += "; " + w;
    res.time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    return res;
  }

  // the refined plan
  const std::vector<double>& z = nlp->solution();
  const double tf_opt = z[nlp->tfIndex()];
  Plan& pl = res.plan;
  pl.resize(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double* zk = z.data() + CollocationNlp::kVarsPerNode * k;
    pl.t[k] = tf_opt * prob.sigma[k];
    pl.x[k] = zk[CollocationNlp::X];
    // s is the path coordinate, as in Algorithm 1's plans: the path's arc length at the point's x
    pl.s[k] = path.sAt(std::clamp(pl.x[k], 0.0, prob.xf));
    pl.alt[k] = zk[CollocationNlp::Alt];
    pl.v[k] = zk[CollocationNlp::V];
    pl.gamma[k] = zk[CollocationNlp::Gamma];
    pl.gamma_ref[k] = path.slopeAngle(pl.x[k]);
    // a refined plan has no tube of its own: the columns hold gamma (zero width)
    pl.gamma_lo[k] = pl.gamma_hi[k] = pl.gamma[k];
    pl.iw[k] = zk[CollocationNlp::Iw];
    pl.alpha[k] = pl.iw[k] - pl.gamma[k];
    pl.thrust[k] = zk[CollocationNlp::T];
    pl.torque[k] = z[nlp->var(std::min(k, n - 1), CollocationNlp::M)];
    pl.tau[k] = tauFromThrust(p, pl.thrust[k], pl.alpha[k]);
    pl.alpha_e[k] = wingForces(p, pl.v[k], pl.alpha[k], pl.thrust[k]).alpha_e;
  }
  nlp->costTerms(z.data(), &res.energy_term, &res.path_term, &res.regularisation);
  res.duration = tf_opt;
  res.objective = res.energy_term + lim.time_weight * tf_opt;
  res.cost = res.objective + res.path_term + res.regularisation;
  double sat_time = 0;
  for (int k = 0; k <= n; ++k) {
    res.max_path_dev = std::max(res.max_path_dev, std::fabs(pl.alt[k] - path.altitude(pl.x[k])));
    res.max_alpha_e = std::max(res.max_alpha_e, std::fabs(pl.alpha_e[k]));
    res.max_thrust = std::max(res.max_thrust, pl.thrust[k]);
    res.max_torque = std::max(res.max_torque, std::fabs(pl.torque[k]));
    if (k < n && std::fabs(pl.torque[k]) >= 0.995 * std::max(-prob.torque_lo, prob.torque_hi)) {
      sat_time += pl.t[k + 1] - pl.t[k];
    }
  }
  res.torque_saturation = sat_time / tf_opt;
  res.residuals = dynamicsResiduals(p, pl);
  res.time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return res;
}

}  // namespace tiltwing
