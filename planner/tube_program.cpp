#include "planner/tube_program.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "planner/aerodynamics.h"
#include "planner/ipopt_linear_solver.h"
#include "common/cancellation.h"
#include "planner/ipopt_status.h"
#include "planner/structured_ipm.h"
#include "planner/tnlp_stage_program.h"
#include "planner/transition_dynamics.h"
#include "planner/tube_nlp.h"

namespace tiltwing {

namespace {

constexpr double kInf = 1e20;  // IPOPT treats |bound| >= 1e19 as no bound
constexpr double kDeg = 180.0 / M_PI;

// The tube maps (36)-(37) at a vertex v with alpha = i - v, as a value and its slopes with respect to
// (v, i) at fixed alpha; each takes the trigonometric values it needs from the caller, which computes
// each once (these sines and cosines were most of the evaluation's time)
struct TermSlopes {
  double di, dv;
};

// upper-bound map of (36): v + c [G(a) - H_lin(a) - m g cos v]; cos_v = cos v
double upperValue(const Quadratic& g, const Quadratic& h, double c, double mg, double v, double i, double cos_v) {
  const double d = (i - v) - g.a0;
  return v + c * ((g.c0 - h.c0) + (g.c1 - h.c1) * d + g.c2 * d * d - mg * cos_v);
}
// its slopes; sin_v = sin v
TermSlopes upperSlopes(const Quadratic& g, const Quadratic& h, double c, double mg, double v, double i, double sin_v) {
  const double d = (i - v) - g.a0;
  const double s1 = g.c1 - h.c1;
  return {c * (s1 + 2 * g.c2 * d), 1 + c * (-s1 - 2 * g.c2 * d + mg * sin_v)};
}

// lower-bound map of (37): v + c [G_lin(a) - H(a) - m g cos g0 + m g sin g0 (v - g0)]; cos_g0, sin_g0 of the
// reference g0
double lowerValue(const Quadratic& g, const Quadratic& h, double c, double mg, double g0, double v, double i,
                  double cos_g0, double sin_g0) {
  const double d = (i - v) - g.a0;
  return v + c * ((g.c0 - h.c0) + (g.c1 - h.c1) * d - h.c2 * d * d - mg * cos_g0 + mg * sin_g0 * (v - g0));
}
TermSlopes lowerSlopes(const Quadratic& g, const Quadratic& h, double c, double mg, double v, double i, double sin_g0) {
  const double d = (i - v) - g.a0;
  const double s1 = g.c1 - h.c1;
  return {c * (s1 - 2 * h.c2 * d), 1 + c * (-s1 + 2 * h.c2 * d + mg * sin_g0)};
}

}  // namespace

TubeNlp::TubeNlp(const AircraftParams& p, const TubeProblem& prob, const TubeSettings& s, const TubeWarmStart* start)
    : p_(p), prob_(prob), s_(s), start_(start) {
  n_ = static_cast<int>(prob.delta.size());
  nv_ = kVarsPerStep * n_ + 4;
  nr_ = kRowsPerStep * n_;
  nnz_j_ = 28 * n_;
  nnz_h_ = 6 * n_;
  m_scale_ = std::max(std::fabs(p.torque_min), std::fabs(p.torque_max));
  c_.resize(n_);
  w_.resize(n_);
  cos_g0_.resize(n_);
  trig_.assign(n_, VertexTrig{});
  sin_g0_.resize(n_);
  box_lo_.resize(n_);
  box_hi_.resize(n_);
  double wsum = 0;
  const double lam = p.lambda(), r = std::sqrt(1 + lam * lam), phi = std::atan(lam);
  for (int k = 0; k < n_; ++k) {
    c_[k] = prob.delta[k] / (p.mass * prob.energy[k]);
    cos_g0_[k] = std::cos(prob.gamma_guess[k]);
    sin_g0_[k] = std::sin(prob.gamma_guess[k]);
    w_[k] = prob.delta[k] / std::sqrt(prob.energy[k]);
    wsum += w_[k];
    box_lo_[k] = prob.alpha_lo[k];
    box_hi_[k] = prob.alpha_hi[k];
    if (s.thrust_limit) {
      // T(tau, a) <= T_bar  <=>  r cos(a - phi) - kappa >= tau / T_bar: an interval around phi
      const double q = (prob.tau[k] / p.thrust_max + p.kappa()) / r;
      if (q >= 1) {
        box_lo_[k] = 1;
        box_hi_[k] = -1;  // empty: reported by alphaBox
      } else {
        const double half = std::acos(std::max(q, -1.0));
        box_lo_[k] = std::max(box_lo_[k], phi - half);
        box_hi_[k] = std::min(box_hi_[k], phi + half);
      }
    }
  }
  // a 1-degree deviation along the whole path costs 1: keeps IPOPT's tolerances meaningful
  obj_scale_ = 1.0 / (wsum * (1 / kDeg) * (1 / kDeg));
}

const TubeNlp::VertexTrig& TubeNlp::vertexTrig(int k, double i, double al, double ah) {
  VertexTrig& t = trig_[k];
  if (t.i == i && t.al == al && t.ah == ah) return t;
  t = {i, al, ah, std::cos(i - al), std::sin(i - al), std::cos(i - ah), std::sin(i - ah)};
  return t;
}

bool TubeNlp::alphaBox(int k, double* lo, double* hi) const {
  *lo = box_lo_[k];
  *hi = box_hi_[k];
  return box_lo_[k] <= box_hi_[k];
}

bool TubeNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                           IndexStyleEnum& index_style) {
  n = nv_;
  m = nr_;
  nnz_jac_g = nnz_j_;
  nnz_h_lag = nnz_h_;
  index_style = C_STYLE;
  return true;
}

bool TubeNlp::get_bounds_info(Ipopt::Index, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index, Ipopt::Number* gl,
                              Ipopt::Number* gu) {
  for (int k = 0; k <= n_; ++k) {
    xl[iw(k)] = p_.iw_min;
    xu[iw(k)] = p_.iw_max;
    // vertex angles of attack: the alpha box of the step (last point: Table I only)
    const double lo = k < n_ ? box_lo_[k] : p_.alpha_min, hi = k < n_ ? box_hi_[k] : p_.alpha_max;
    xl[aLo(k)] = xl[aHi(k)] = lo;
    xu[aLo(k)] = xu[aHi(k)] = hi;
    xl[zeta(k)] = -kInf;
    xu[zeta(k)] = kInf;
    if (k < n_) {
      xl[u(k)] = p_.torque_min / m_scale_;
      xu[u(k)] = p_.torque_max / m_scale_;
      xl[theta(k)] = 0;
      xu[theta(k)] = kInf;
    }
  }
  xl[iw(0)] = xu[iw(0)] = prob_.iw0;
  xl[aLo(0)] = xu[aLo(0)] = prob_.iw0 - prob_.gamma0;
  xl[aHi(0)] = xu[aHi(0)] = prob_.iw0 - prob_.gamma0;
  xl[zeta(0)] = xu[zeta(0)] = prob_.zeta0;
  if (s_.has_iw_final) xl[iw(n_)] = xu[iw(n_)] = s_.iw_final;
  for (int k = 0; k < n_; ++k) {
    const int r = kRowsPerStep * k;
    gl[r + 0] = gu[r + 0] = 0;  // (30)
    gl[r + 1] = gu[r + 1] = 0;  // (31)
    for (int j = 2; j <= 5; ++j) {  // (36), (37) at both vertices
      gl[r + j] = 0;
      gu[r + j] = kInf;
    }
    gl[r + 6] = -prob_.gamma_ref[k];  // theta - gamma_hi >= -gamma*
    gu[r + 6] = kInf;
    gl[r + 7] = prob_.gamma_ref[k];   // theta + gamma_lo >= gamma*
    gu[r + 7] = kInf;
  }
  return true;
}

bool TubeNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* zl,
                                 Ipopt::Number* zu, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) {
  const bool warm = start_ && start_->valid() && static_cast<int>(start_->x.size()) == n &&
                    static_cast<int>(start_->lambda.size()) == m;
  if ((init_z || init_lambda) && !warm) return false;
  if (warm) {
    if (init_x) std::copy(start_->x.begin(), start_->x.end(), x);
    if (init_z) {
      std::copy(start_->z_lower.begin(), start_->z_lower.end(), zl);
      std::copy(start_->z_upper.begin(), start_->z_upper.end(), zu);
    }
    if (init_lambda) std::copy(start_->lambda.begin(), start_->lambda.end(), lambda);
    // the fixed initial state may have changed (e.g. refreshed boundary data): keep it exact
    if (init_x) {
      x[iw(0)] = prob_.iw0;
      x[aLo(0)] = x[aHi(0)] = prob_.iw0 - prob_.gamma0;
      x[zeta(0)] = prob_.zeta0;
    }
    return true;
  }
  // cold start: the guess, with a zero-width tube
  for (int k = 0; k <= n_; ++k) {
    const double gk = k == 0 ? prob_.gamma0 : prob_.gamma_guess[k];
    const double ik = k == 0 ? prob_.iw0 : std::clamp(prob_.iw_guess[k], p_.iw_min, p_.iw_max);
    double lo = p_.alpha_min, hi = p_.alpha_max;
    if (k < n_ && box_lo_[k] <= box_hi_[k]) {
      lo = box_lo_[k];
      hi = box_hi_[k];
    }
    const double a = k == 0 ? prob_.iw0 - prob_.gamma0 : std::clamp(ik - gk, lo, hi);
    x[iw(k)] = ik;
    x[aLo(k)] = a;
    x[aHi(k)] = a;
    x[zeta(k)] = k == 0 ? prob_.zeta0 : prob_.zeta_guess[k];
    if (k < n_) {
      x[u(k)] = std::clamp(prob_.torque_guess[k], p_.torque_min, p_.torque_max) / m_scale_;
      x[theta(k)] = std::fabs(ik - a - prob_.gamma_ref[k]);
    }
  }
  return true;
}

bool TubeNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj) {
  double f = 0;
  for (int k = 0; k < n_; ++k) f += w_[k] * x[theta(k)] * x[theta(k)];
  obj = f * obj_scale_;
  return true;
}

bool TubeNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) {
  std::fill(grad, grad + n, 0.0);
  for (int k = 0; k < n_; ++k) grad[theta(k)] = 2 * w_[k] * x[theta(k)] * obj_scale_;
  return true;
}

bool TubeNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  const double mg = p_.mass * p_.gravity;
  for (int k = 0; k < n_; ++k) {
    const int r = kRowsPerStep * k;
    const double dec = tiltRateDecay(prob_.energy[k], prob_.energy[k + 1], s_.exact_tilt_step);
    const double b = tiltTorqueGain(p_, prob_.energy[k], prob_.energy[k + 1], prob_.delta[k], s_.exact_tilt_step) * m_scale_;
    const double i = x[iw(k)], al = x[aLo(k)], ah = x[aHi(k)];
    const double i1 = x[iw(k + 1)];
    const Quadratic& qg = prob_.g[k];
    const Quadratic& qh = prob_.h[k];
    const double g0 = prob_.gamma_guess[k], cg0 = cos_g0_[k], sg0 = sin_g0_[k];
    const double vh = i - ah, vl = i - al;
    g[r + 0] = i1 - i - prob_.delta[k] * x[zeta(k)];
    g[r + 1] = x[zeta(k + 1)] - dec * x[zeta(k)] - b * x[u(k)];
    const VertexTrig& t = vertexTrig(k, i, al, ah);
    g[r + 2] = i1 - x[aLo(k + 1)] - upperValue(qg, qh, c_[k], mg, vh, i, t.cos_h);
    g[r + 3] = i1 - x[aLo(k + 1)] - upperValue(qg, qh, c_[k], mg, vl, i, t.cos_l);
    g[r + 4] = lowerValue(qg, qh, c_[k], mg, g0, vh, i, cg0, sg0) - i1 + x[aHi(k + 1)];
    g[r + 5] = lowerValue(qg, qh, c_[k], mg, g0, vl, i, cg0, sg0) - i1 + x[aHi(k + 1)];
    g[r + 6] = x[theta(k)] - i + al;
    g[r + 7] = x[theta(k)] + i - ah;
  }
  return true;
}

bool TubeNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* ir,
                         Ipopt::Index* jc, Ipopt::Number* v) {
  const double mg = p_.mass * p_.gravity;
  int e = 0;
  for (int k = 0; k < n_; ++k) {
    const int r = kRowsPerStep * k;
    if (!v) {
      auto put = [&](int row, int col) {
        ir[e] = row;
        jc[e] = col;
        ++e;
      };
      put(r + 0, iw(k + 1)); put(r + 0, iw(k)); put(r + 0, zeta(k));
      put(r + 1, zeta(k + 1)); put(r + 1, zeta(k)); put(r + 1, u(k));
      put(r + 2, iw(k + 1)); put(r + 2, aLo(k + 1)); put(r + 2, iw(k)); put(r + 2, aHi(k));
      put(r + 3, iw(k + 1)); put(r + 3, aLo(k + 1)); put(r + 3, iw(k)); put(r + 3, aLo(k));
      put(r + 4, iw(k + 1)); put(r + 4, aHi(k + 1)); put(r + 4, iw(k)); put(r + 4, aHi(k));
      put(r + 5, iw(k + 1)); put(r + 5, aHi(k + 1)); put(r + 5, iw(k)); put(r + 5, aLo(k));
      put(r + 6, theta(k)); put(r + 6, iw(k)); put(r + 6, aLo(k));
      put(r + 7, theta(k)); put(r + 7, iw(k)); put(r + 7, aHi(k));
      continue;
    }
    const double dec = tiltRateDecay(prob_.energy[k], prob_.energy[k + 1], s_.exact_tilt_step);
    const double b = tiltTorqueGain(p_, prob_.energy[k], prob_.energy[k + 1], prob_.delta[k], s_.exact_tilt_step) * m_scale_;
    const double i = x[iw(k)], al = x[aLo(k)], ah = x[aHi(k)];
    const Quadratic& qg = prob_.g[k];
    const Quadratic& qh = prob_.h[k];
    const double sg0 = sin_g0_[k], vh = i - ah, vl = i - al;
    // the slopes are with respect to (v, i) at fixed alpha = i - v; convert to (i, alpha)
    const VertexTrig& t = vertexTrig(k, i, al, ah);
    const TermSlopes uh = upperSlopes(qg, qh, c_[k], mg, vh, i, t.sin_h);
    const TermSlopes ul = upperSlopes(qg, qh, c_[k], mg, vl, i, t.sin_l);
    const TermSlopes lh = lowerSlopes(qg, qh, c_[k], mg, vh, i, sg0);
    const TermSlopes ll = lowerSlopes(qg, qh, c_[k], mg, vl, i, sg0);
    // with v = i - a: d/di = dv + di_partial, d/da = -dv
    const double vals[28] = {1, -1, -prob_.delta[k],
                             1, -dec, -b,
                             1, -1, -(uh.dv + uh.di), uh.dv,
                             1, -1, -(ul.dv + ul.di), ul.dv,
                             -1, 1, lh.dv + lh.di, -lh.dv,
                             -1, 1, ll.dv + ll.di, -ll.dv,
                             1, -1, 1,
                             1, 1, -1};
    std::copy(vals, vals + 28, v + e);
    e += 28;
  }
  return true;
}

bool TubeNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
                     const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* ir, Ipopt::Index* jc,
                     Ipopt::Number* v) {
  const double mg = p_.mass * p_.gravity;
  for (int k = 0; k < n_; ++k) {
    const int e = 6 * k;
    if (!v) {
      ir[e + 0] = iw(k); jc[e + 0] = iw(k);
      ir[e + 1] = aLo(k); jc[e + 1] = iw(k);
      ir[e + 2] = aLo(k); jc[e + 2] = aLo(k);
      ir[e + 3] = aHi(k); jc[e + 3] = iw(k);
      ir[e + 4] = aHi(k); jc[e + 4] = aHi(k);
      ir[e + 5] = theta(k); jc[e + 5] = theta(k);
      continue;
    }
    const int r = kRowsPerStep * k;
    const double i = x[iw(k)], al = x[aLo(k)], ah = x[aHi(k)];
    const double c = c_[k];
    // phi(i, a) = U(i - a, i): phi_ii = c mg cos v, phi_ia = -c mg cos v, phi_aa = c mg cos v + 2 c g2;
    // psi(i, a) = L(i - a, i): only psi_aa = -2 c h2
    const VertexTrig& t = vertexTrig(k, i, al, ah);
    const double cu_h = c * mg * t.cos_h, cu_l = c * mg * t.cos_l;
    const double g2 = prob_.g[k].c2, h2 = prob_.h[k].c2;
    const double l2 = lambda[r + 2], l3 = lambda[r + 3], l4 = lambda[r + 4], l5 = lambda[r + 5];
    v[e + 0] = -l2 * cu_h - l3 * cu_l;
    v[e + 1] = l3 * cu_l;
    v[e + 2] = -l3 * (cu_l + 2 * c * g2) - l5 * 2 * c * h2;
    v[e + 3] = l2 * cu_h;
    v[e + 4] = -l2 * (cu_h + 2 * c * g2) - l4 * 2 * c * h2;
    v[e + 5] = obj_factor * 2 * w_[k] * obj_scale_;
  }
  return true;
}

void TubeNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                                const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                                const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number,
                                const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  result_.x.assign(x, x + n);
  result_.z_lower.assign(z_L, z_L + n);
  result_.z_upper.assign(z_U, z_U + n);
  result_.lambda.assign(lambda, lambda + m);
  g_.assign(g, g + m);
}

bool TubeNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                    Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                    Ipopt::Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  return !cancelRequested();
}

const char* TubeNlp::rowName(int r, int* step) const {
  static const char* names[kRowsPerStep] = {
      "tilt dynamics (30)", "tilt-rate dynamics (31)", "upper tube bound (36) at the lower vertex",
      "upper tube bound (36) at the upper vertex", "lower tube bound (37) at the lower vertex",
      "lower tube bound (37) at the upper vertex", "objective slack (upper)", "objective slack (lower)"};
  *step = r / kRowsPerStep;
  return names[r % kRowsPerStep];
}

namespace {

// IPOPT on the TNLP; false if it returned no usable point (sol says why)
bool solveIpopt(const Ipopt::SmartPtr<TubeNlp>& nlp, const TubeSettings& s, bool use_warm, TubeWarmStart* warm,
                TubeSolution* solp, std::string* ipopt_msg_out) {
  TubeSolution& sol = *solp;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto* opt = app->Options().operator->();
  opt->SetStringValue("sb", "yes");
  opt->SetIntegerValue("print_level", s.print_level);
  // with IPOPT's output on, also say where the time goes (function evaluations against the linear solver)
  if (s.print_level > 0) opt->SetStringValue("print_timing_statistics", "yes");
  useRepeatableMumps(*opt);
  // MUMPS allocates workspace per factorisation; IPOPT's default of 1000% extra spent 10% of the time in
  // page faults (perf)
  opt->SetIntegerValue("mumps_mem_percent", 5);
  // monotone barrier: 54 iterations against 134 for the adaptive strategy on paper_forward
  opt->SetStringValue("mu_strategy", "monotone");
  opt->SetNumericValue("tol", s.tol);
  opt->SetNumericValue("acceptable_tol", 1e-6);
  // the tube bounds are reported to 1e-6 deg: keep IPOPT's absolute feasibility well below that
  opt->SetNumericValue("constr_viol_tol", 1e-10);
  // IPOPT relaxes bounds by 1e-8 by default; along the tube that error accumulates step after step
  opt->SetNumericValue("bound_relax_factor", 1e-12);
  opt->SetIntegerValue("max_iter", s.max_iter);
  if (use_warm) {
    opt->SetStringValue("warm_start_init_point", "yes");
    opt->SetNumericValue("warm_start_bound_push", 1e-9);
    opt->SetNumericValue("warm_start_slack_bound_push", 1e-9);
    opt->SetNumericValue("warm_start_mult_bound_push", 1e-9);
    opt->SetNumericValue("mu_init", 1e-6);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    sol.status = SolveStatus::NumericalError;
    sol.message = "IPOPT failed to initialise";
    return false;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  // a requested stop is not a solver outcome
  if (st == Ipopt::User_Requested_Stop) throwIfCancelled("the P2 tube program (IPOPT)");
  std::string ipopt_msg;
  sol.status = ipoptStatus(st, "tube", &ipopt_msg);
  if (Ipopt::IsValid(app->Statistics())) sol.iterations = app->Statistics()->IterationCount();
  const auto& x = nlp->result().x;
  if (x.empty()) {
    sol.status = SolveStatus::NumericalError;
    sol.message = "IPOPT returned no point (status " + std::to_string(static_cast<int>(st)) + ")";
    return false;
  }
  if (warm) *warm = usable(sol.status) ? nlp->result() : TubeWarmStart{};
  *ipopt_msg_out = ipopt_msg;
  return true;
}

}  // namespace

// The structured solver and the structure it was set up for: the Jacobian's and Hessian's sparsity, which
// fix the KKT targets that setup() resolves (about 2 ms at N = 1000, as long as an iteration)
struct StructuredTubeSetUp {
  StructuredIpm<TubeNlp::kVarsPerStep, 2> ipm;
  std::vector<int> layout;  // what setup() read: sizes, the stage map, the sparsity (empty: not set up)

  // the program's sizes, stages and slots of its variables, stages of its rows and its sparsity, in one
  // array; empty if a structure callback fails
  static std::vector<int> layoutOf(StageProgram& prog) {
    const int n = prog.numVars(), m = prog.numRows(), nj = prog.jacobianNonzeros(), nh = prog.hessianNonzeros();
    std::vector<int> l{prog.numStages(), n, m, nj, nh};
    for (int i = 0; i < n; ++i) l.insert(l.end(), {prog.varStage(i), prog.varSlot(i)});
    for (int r = 0; r < m; ++r) l.push_back(prog.rowStage(r));
    const size_t at = l.size();
    l.resize(at + 2 * static_cast<size_t>(nj) + 2 * static_cast<size_t>(nh));
    int* p = l.data() + at;
    if (!prog.jacobianStructure(p, p + nj) || !prog.hessianStructure(p + 2 * nj, p + 2 * nj + nh)) return {};
    return l;
  }
  // sets the solver up for `prog`, or reuses the last set-up if the structure is the same; false with `err`
  bool prepare(StageProgram& prog, const StructuredIpmSettings& is, std::string* err) {
    ipm.settings() = is;
    std::vector<int> l = layoutOf(prog);
    if (!l.empty() && l == layout && ipm.refreshBounds(prog, nullptr)) return true;
    layout.clear();
    if (!ipm.setup(prog, err)) return false;
    layout.swap(l);
    return true;
  }
};

namespace {

// the structured interior-point method on the same TNLP: stage k holds the six variables of step k and
// its eight rows (two equalities, the tilt dynamics), which reach only steps k and k + 1
bool solveStructured(TubeNlp& nlp, const TubeSettings& s, bool use_warm, TubeWarmStart* warm, TubeSolution* sol,
                     std::vector<double>* x, std::vector<double>* rows, std::string* msg) {
  const int nv = nlp.numVars(), nr = nlp.numRows();
  TnlpStageProgram prog = tubeStageProgram(nlp);
  StructuredIpmSettings is;
  is.max_iter = s.max_iter;
  is.tol = s.structured_tol;
  is.print_level = s.print_level;  // > 0: one line per iteration on stderr
  std::shared_ptr<StructuredTubeSetUp> su = warm && warm->structured ? warm->structured
                                                                     : std::make_shared<StructuredTubeSetUp>();
  std::string err;
  if (!su->prepare(prog, is, &err)) {
    sol->status = SolveStatus::NumericalError;
    sol->message = "structured IPM: " + err;
    return false;
  }
  StructuredIpm<TubeNlp::kVarsPerStep, 2>& ipm = su->ipm;
  IpmPoint pt;
  if (use_warm) {
    pt.x = warm->x;
    pt.z_lower = warm->z_lower;
    pt.z_upper = warm->z_upper;
    pt.lambda = warm->lambda;
  }
  const StructuredIpmResult r = ipm.solve(prog, &pt, use_warm);
  if (r.cancelled) throwIfCancelled("the P2 tube program (structured IPM)");
  sol->status = r.status;
  sol->iterations = r.iterations;
  switch (r.status) {
    case SolveStatus::Inaccurate: *msg = "solved to the acceptable tolerance only"; break;
    case SolveStatus::Infeasible: *msg = r.message; break;
    case SolveStatus::IterationLimit: *msg = "iteration limit reached (raise tube.max_iter)"; break;
    case SolveStatus::NumericalError: *msg = r.message; break;
    case SolveStatus::Solved: break;
  }
  *x = pt.x;
  rows->assign(nr, 0.0);
  nlp.eval_g(nv, x->data(), true, nr, rows->data());
  if (warm) {
    *warm = usable(r.status) ? TubeWarmStart{pt.x, pt.z_lower, pt.z_upper, pt.lambda, nullptr} : TubeWarmStart{};
    warm->structured = su;  // the set-up outlives a failed solve: the next program may have the same structure
  }
  return true;
}

}  // namespace

TubeSolution solveTubeProgram(const AircraftParams& p, const TubeProblem& prob, const TubeSettings& s,
                              TubeWarmStart* warm) {
  TubeSolution sol;
  const int n = static_cast<int>(prob.delta.size());
  const double a0 = prob.iw0 - prob.gamma0;
  const bool use_warm = warm && s.warm_start && warm->valid();
  Ipopt::SmartPtr<TubeNlp> nlp = new TubeNlp(p, prob, s, use_warm ? warm : nullptr);
  // the initial state is fixed: if it breaks a bound, say so instead of letting IPOPT wander
  for (int k = 0; k < n; ++k) {
    double lo = 0, hi = 0;
    const bool nonempty = nlp->alphaBox(k, &lo, &hi);
    if (!nonempty || (k == 0 && (a0 < lo - 1e-12 || a0 > hi + 1e-12))) {
      std::ostringstream m;
      double s_k = 0;
      for (int j = 0; j < k; ++j) s_k += prob.delta[j];
      if (!nonempty) {
        m << "no angle of attack satisfies both |alpha_e| <= alpha_e,max and T(tau, alpha) <= T_bar at step k = " << k
          << " (s = " << s_k << " m, V = " << std::sqrt(prob.energy[k]) << " m/s, tau = " << prob.tau[k]
          << " N): alpha_e allows [" << prob.alpha_lo[k] * kDeg << ", " << prob.alpha_hi[k] * kDeg << "] deg";
      } else {
        m << "the initial angle of attack i_w0 - gamma0 = " << a0 * kDeg << " deg lies outside [" << lo * kDeg << ", "
          << hi * kDeg << "] deg at step 0 (alpha_e limit, fit range or thrust limit T(tau_0, alpha_0) = "
          << thrustFromTau(p, prob.tau[0], a0) << " N vs T_bar = " << p.thrust_max << " N)";
      }
      sol.status = SolveStatus::Infeasible;
      sol.message = m.str();
      return sol;
    }
  }

  std::string solver_msg;
  const char* solver_name = "IPOPT";
  std::vector<double> x, rows;
  if (s.solver == TubeSolver::Structured) {
    solver_name = "structured IPM";
    if (!solveStructured(*nlp, s, use_warm, warm, &sol, &x, &rows, &solver_msg)) return sol;
  } else {
    if (!solveIpopt(nlp, s, use_warm, warm, &sol, &solver_msg)) return sol;
    x = nlp->result().x;
    rows = nlp->rows();
  }
  sol.gamma_lo.resize(n + 1);
  sol.gamma_hi.resize(n + 1);
  sol.iw.resize(n + 1);
  sol.zeta.resize(n + 1);
  sol.torque.resize(n);
  for (int k = 0; k <= n; ++k) {
    sol.iw[k] = x[nlp->iw(k)];
    sol.gamma_hi[k] = sol.iw[k] - x[nlp->aLo(k)];
    sol.gamma_lo[k] = sol.iw[k] - x[nlp->aHi(k)];
    sol.zeta[k] = x[nlp->zeta(k)];
    if (k < n) sol.torque[k] = x[nlp->u(k)] * nlp->torqueScale();
  }
  double obj = 0;
  for (int k = 0; k < n; ++k) {
    const double th = std::max(std::fabs(sol.gamma_hi[k] - prob.gamma_ref[k]), std::fabs(sol.gamma_lo[k] - prob.gamma_ref[k]));
    obj += th * th * prob.delta[k] / std::sqrt(prob.energy[k]);
  }
  sol.objective = obj;
  if (usable(sol.status)) {
    // convexity of -m g cos(gamma) needs |gamma| <= 90 deg (paper, remark iii) where (36)-(37) use it
    for (int k = 0; k < n; ++k) {
      if (sol.gamma_hi[k] > p.gamma_max + 1e-9 || sol.gamma_lo[k] < p.gamma_min - 1e-9) {
        sol.status = SolveStatus::Infeasible;
        sol.message = "the tube leaves the flight-path angle range at step k = " + std::to_string(k);
        return sol;
      }
    }
  }
  if (!usable(sol.status)) {
    // name the most violated constraint at IPOPT's last point
    std::vector<double> gl(nlp->numRows()), gu(nlp->numRows()), xl(nlp->numVars()), xu(nlp->numVars());
    nlp->get_bounds_info(nlp->numVars(), xl.data(), xu.data(), nlp->numRows(), gl.data(), gu.data());
    const auto& g = rows;
    int worst = -1;
    double wv = 0;
    for (int r = 0; r < nlp->numRows() && !g.empty(); ++r) {
      const double viol = std::max(gl[r] - g[r], g[r] - gu[r]);
      if (viol > wv) {
        wv = viol;
        worst = r;
      }
    }
    std::ostringstream m;
    m << "P2 tube program " << toString(sol.status) << " after " << sol.iterations << " " << solver_name
      << " iterations (" << solver_msg << ")";
    if (worst >= 0) {
      int k = 0;
      const char* name = nlp->rowName(worst, &k);
      double s_k = 0;
      for (int j = 0; j < k; ++j) s_k += prob.delta[j];
      m << "; most violated: " << name << " at step k = " << k << " (s = " << s_k << " m, V = " << std::sqrt(prob.energy[k])
        << " m/s), by " << wv << " rad";
    }
    sol.message = m.str();
  }
  return sol;
}

void tightTube(const AircraftParams& p, const TubeProblem& prob, const std::vector<double>& iw,
               std::vector<double>* gamma_lo, std::vector<double>* gamma_hi) {
  const size_t n = prob.delta.size();
  const double mg = p.mass * p.gravity;
  gamma_lo->assign(n + 1, prob.gamma0);
  gamma_hi->assign(n + 1, prob.gamma0);
  for (size_t k = 0; k < n; ++k) {
    const double c = prob.delta[k] / (p.mass * prob.energy[k]);
    const double vl = (*gamma_lo)[k], vu = (*gamma_hi)[k];
    const double g0 = prob.gamma_guess[k], cg0 = std::cos(g0), sg0 = std::sin(g0);
    (*gamma_hi)[k + 1] = std::max(upperValue(prob.g[k], prob.h[k], c, mg, vl, iw[k], std::cos(vl)),
                                  upperValue(prob.g[k], prob.h[k], c, mg, vu, iw[k], std::cos(vu)));
    (*gamma_lo)[k + 1] = std::min(lowerValue(prob.g[k], prob.h[k], c, mg, g0, vl, iw[k], cg0, sg0),
                                  lowerValue(prob.g[k], prob.h[k], c, mg, g0, vu, iw[k], cg0, sg0));
  }
}

TnlpStageProgram tubeStageProgram(TubeNlp& nlp) {
  const int nv = nlp.numVars(), nr = nlp.numRows();
  std::vector<int> vs(nv), vl(nv), rs(nr);
  for (int i = 0; i < nv; ++i) {
    vs[i] = i / TubeNlp::kVarsPerStep;
    vl[i] = i % TubeNlp::kVarsPerStep;
  }
  for (int r = 0; r < nr; ++r) rs[r] = r / TubeNlp::kRowsPerStep;
  return TnlpStageProgram(nlp, nr / TubeNlp::kRowsPerStep + 1, std::move(vs), std::move(vl), std::move(rs));
}

}  // namespace tiltwing
