// The refinement stage's collocation program: exact sparse first and second derivatives by jets.
#include "planner/refinement_nlp.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/cancellation.h"

namespace tiltwing {

using Ipopt::Index;
using Ipopt::Number;

namespace {

constexpr double kInf = 1e20;  // IPOPT treats |bound| >= 1e19 as no bound
// the jet's variables (V, gamma, i_w, T) as node offsets, in increasing order (lower-triangle Hessian)
constexpr CollocationNlp::Var kAd[4] = {CollocationNlp::V, CollocationNlp::Gamma, CollocationNlp::Iw,
                                        CollocationNlp::T};
constexpr int kHessPerNode = 10 + 3 + 8;  // jet block, (x, alt) block, the t_f row

// IPOPT's sparse triplets, written in one fixed order: the structure when values is null, else the values
struct Triplets {
  Index* rows;
  Index* cols;
  Number* values;
  int count = 0;
  void operator()(int row, int col, double v) {
    if (values == nullptr) {
      rows[count] = row;
      cols[count] = col;
    } else {
      values[count] = v;
    }
    ++count;
  }
};

}  // namespace

CollocationNlp::CollocationNlp(const AircraftParams& p, const CollocationProblem& prob, std::vector<double> start)
    : p_(p), prob_(prob), x_(std::move(start)) {
  n_ = static_cast<int>(prob.sigma.size()) - 1;
  nv_ = kVarsPerNode * n_ + kVarsPerNode;  // the last node has no torque; its slot holds t_f
  nr_ = kDefects * n_ + kNodeRows * (n_ + 1);
  nnz_j_ = n_ * (11 + 11 + 9 + 9 + 5 + 4) + (n_ + 1) * (4 + 4 + 2 + 2);
  // per node: jet block, (x, alt) block, t_f row (7 entries, 8 with a torque); torque and thrust
  // differences; (t_f, t_f)
  nnz_h_ = (n_ + 1) * (kHessPerNode - 1) + n_ /* (t_f, M_k) */ + n_ /* (M_k, M_k) */ +
           std::max(0, n_ - 1) /* (M_k, M_k-1) */ + n_ /* (T_k, T_k-1) */ + 1;
  dsig_.resize(n_);
  wsig_.assign(n_ + 1, 0.0);
  for (int k = 0; k < n_; ++k) {
    dsig_[k] = prob.sigma[k + 1] - prob.sigma[k];
    wsig_[k] += 0.5 * dsig_[k];
    wsig_[k + 1] += 0.5 * dsig_[k];
  }
  r_.resize(n_ + 1);
}

double CollocationNlp::pathAlt(double x, double* d1, double* d2) const {
  const Path& path = *prob_.path;
  const double slope = std::tan(path.slopeAngle(x));
  if (d1) *d1 = slope;
  if (d2) {
    // the path tables are smooth: curvature by a central difference of the slope
    const double e = 1e-3;
    *d2 = (std::tan(path.slopeAngle(x + e)) - std::tan(path.slopeAngle(x - e))) / (2 * e);
  }
  return path.altitude(x);
}

void CollocationNlp::evalNodes(const double* x) {
  for (int k = 0; k <= n_; ++k) {
    const double* z = x + kVarsPerNode * k;
    r_[k] = longitudinalRates<J4>(p_, J4::variable(z[V], 0), J4::variable(z[Gamma], 1), J4::variable(z[Iw], 2),
                                  J4::variable(z[T], 3));
  }
}

bool CollocationNlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                                  IndexStyleEnum& index_style) {
  n = nv_;
  m = nr_;
  nnz_jac_g = nnz_j_;
  nnz_h_lag = nnz_h_;
  index_style = C_STYLE;
  return true;
}

bool CollocationNlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  if (n != nv_ || m != nr_) return false;
  const CollocationProblem& q = prob_;
  for (int k = 0; k <= n_; ++k) {
    const int b = kVarsPerNode * k;
    x_l[b + X] = -kInf, x_u[b + X] = kInf;
    x_l[b + Alt] = -kInf, x_u[b + Alt] = kInf;
    x_l[b + V] = q.v_min, x_u[b + V] = q.v_max;
    x_l[b + Gamma] = -q.gamma_max, x_u[b + Gamma] = q.gamma_max;
    x_l[b + Iw] = q.iw_min, x_u[b + Iw] = q.iw_max;
    x_l[b + Omega] = -kInf, x_u[b + Omega] = kInf;
    x_l[b + T] = 0, x_u[b + T] = q.thrust_max;
    if (k < n_) x_l[b + M] = q.torque_lo, x_u[b + M] = q.torque_hi;
  }
  auto fix = [&](int i, double v) { x_l[i] = x_u[i] = v; };
  fix(var(0, X), q.x0);
  fix(var(0, Alt), q.alt0);
  fix(var(0, V), q.v0);
  fix(var(0, Gamma), q.gamma0);
  fix(var(0, Iw), q.iw0);
  fix(var(0, Omega), q.omega0);
  fix(var(n_, X), q.xf);
  fix(var(n_, Alt), q.altf);
  fix(var(n_, V), q.vf);
  if (q.final_trim) {
    fix(var(n_, Gamma), q.gammaf);
    fix(var(n_, Omega), 0);
  }
  x_l[tfIndex()] = q.tf_lo, x_u[tfIndex()] = q.tf_hi;
  for (int r = 0; r < kDefects * n_; ++r) g_l[r] = g_u[r] = 0;
  for (int k = 0; k <= n_; ++k) {
    const int r = kDefects * n_ + kNodeRows * k;
    g_l[r] = -q.sin_alpha_e_max, g_u[r] = q.sin_alpha_e_max;
    g_l[r + 1] = q.accel_lo, g_u[r + 1] = q.accel_hi;
    g_l[r + 2] = q.alpha_min, g_u[r + 2] = q.alpha_max;
    g_l[r + 3] = -q.band, g_u[r + 3] = q.band;
  }
  return true;
}

bool CollocationNlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                                        bool init_lambda, Number*) {
  if (init_z || init_lambda || n != nv_ || static_cast<int>(x_.size()) != nv_) return false;
  if (init_x) std::copy(x_.begin(), x_.end(), x);
  return true;
}

bool CollocationNlp::get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                                            bool& use_g_scaling, Index m, Number* g_scaling) {
  if (n != nv_ || m != nr_) return false;
  // typical magnitudes of each variable's variation, so that the scaled problem is O(1)
  const double scale[kVarsPerNode] = {100, 10, 10, 0.1, 0.1, 0.05, 1000, 10};
  obj_scaling = 1;
  use_x_scaling = true;
  use_g_scaling = true;
  for (int k = 0; k <= n_; ++k)
    for (int v = 0; v < kVarsPerNode; ++v) x_scaling[kVarsPerNode * k + v] = 1.0 / scale[v];
  x_scaling[tfIndex()] = 0.1;
  for (int k = 0; k < n_; ++k)
    for (int d = 0; d < kDefects; ++d) g_scaling[kDefects * k + d] = 1.0 / scale[d];
  for (int k = 0; k <= n_; ++k) {
    const int r = kDefects * n_ + kNodeRows * k;
    g_scaling[r] = 10;                    // sin alpha_e ~ 0.1 near the bound
    g_scaling[r + 1] = 1.0 / p_.gravity;  // dV/dt in g
    g_scaling[r + 2] = 1;
    g_scaling[r + 3] = 1;
  }
  return true;
}

void CollocationNlp::costTerms(const double* x, double* energy, double* path_term, double* regularisation) const {
  double e = 0, pt = 0, reg = 0;
  const double tf = x[tfIndex()];
  const double mbar = p_.torque_max, tbar = p_.thrust_max;
  for (int k = 0; k <= n_; ++k) {
    const double* z = x + kVarsPerNode * k;
    const auto r = longitudinalRates<double>(p_, z[V], z[Gamma], z[Iw], z[T]);
    e += wsig_[k] * tf * r.drive_power / p_.power_max();
    const double d = z[Alt] - pathAlt(z[X], nullptr, nullptr);
    pt += prob_.path_weight * wsig_[k] * tf * d * d;
    if (k < n_) {
      const double dt = (x[var(k + 1, T)] - z[T]) / tbar;
      reg += prob_.thrust_rate_weight * dt * dt;
    }
    if (k + 1 < n_) {
      const double dm = (x[var(k + 1, M)] - z[M]) / mbar;
      reg += prob_.torque_rate_weight * dm * dm;
    }
  }
  *energy = e;
  *path_term = pt;
  *regularisation = reg;
}

bool CollocationNlp::eval_f(Index n, const Number* x, bool, Number& obj_value) {
  if (n != nv_) return false;
  double e, pt, reg;
  costTerms(x, &e, &pt, &reg);
  obj_value = e + prob_.time_weight * x[tfIndex()] + pt + reg;
  return std::isfinite(obj_value);
}

bool CollocationNlp::eval_grad_f(Index n, const Number* x, bool, Number* grad_f) {
  if (n != nv_) return false;
  evalNodes(x);
  std::fill(grad_f, grad_f + n, 0.0);
  const double tf = x[tfIndex()];
  const double mbar = p_.torque_max, tbar = p_.thrust_max;
  double gtf = prob_.time_weight;
  for (int k = 0; k <= n_; ++k) {
    const double* z = x + kVarsPerNode * k;
    const J4& pw = r_[k].drive_power;
    const double c = wsig_[k] / p_.power_max();
    for (int i = 0; i < 4; ++i) grad_f[var(k, kAd[i])] += c * tf * pw.g(i);
    gtf += c * pw.v;
    double d1 = 0;
    const double d = z[Alt] - pathAlt(z[X], &d1, nullptr);
    const double cp = prob_.path_weight * wsig_[k];
    grad_f[var(k, Alt)] += 2 * cp * tf * d;
    grad_f[var(k, X)] -= 2 * cp * tf * d * d1;
    gtf += cp * d * d;
    if (k < n_) {
      const double dt = 2 * prob_.thrust_rate_weight * (x[var(k + 1, T)] - z[T]) / (tbar * tbar);
      grad_f[var(k + 1, T)] += dt;
      grad_f[var(k, T)] -= dt;
    }
    if (k + 1 < n_) {
      const double dm = 2 * prob_.torque_rate_weight * (x[var(k + 1, M)] - z[M]) / (mbar * mbar);
      grad_f[var(k + 1, M)] += dm;
      grad_f[var(k, M)] -= dm;
    }
  }
  grad_f[tfIndex()] = gtf;
  return true;
}

bool CollocationNlp::eval_g(Index n, const Number* x, bool, Index m, Number* g) {
  if (n != nv_ || m != nr_) return false;
  evalNodes(x);
  const double tf = x[tfIndex()];
  for (int k = 0; k < n_; ++k) {
    const double* z = x + kVarsPerNode * k;
    const double* z1 = z + kVarsPerNode;
    const double h2 = 0.5 * tf * dsig_[k];
    const auto& a = r_[k];
    const auto& b = r_[k + 1];
    double* r = g + kDefects * k;
    r[0] = z1[X] - z[X] - h2 * (a.x_rate.v + b.x_rate.v);
    r[1] = z1[Alt] - z[Alt] - h2 * (a.alt_rate.v + b.alt_rate.v);
    r[2] = z1[V] - z[V] - h2 * (a.accel.v + b.accel.v);
    r[3] = z1[Gamma] - z[Gamma] - h2 * (a.gamma_rate.v + b.gamma_rate.v);
    r[4] = z1[Iw] - z[Iw] - h2 * (z[Omega] + z1[Omega]);
    r[5] = z1[Omega] - z[Omega] - 2 * h2 * z[M] / p_.wing_inertia;
  }
  for (int k = 0; k <= n_; ++k) {
    const double* z = x + kVarsPerNode * k;
    double* r = g + kDefects * n_ + kNodeRows * k;
    r[0] = r_[k].sin_alpha_e.v;
    r[1] = r_[k].accel.v;
    r[2] = z[Iw] - z[Gamma];
    r[3] = z[Alt] - pathAlt(z[X], nullptr, nullptr);
  }
  for (int i = 0; i < m; ++i)
    if (!std::isfinite(g[i])) return false;
  return true;
}

bool CollocationNlp::eval_jac_g(Index n, const Number* x, bool, Index m, Index nele_jac, Index* iRow, Index* jCol,
                                Number* values) {
  if (n != nv_ || m != nr_ || nele_jac != nnz_j_) return false;
  const bool structure = values == nullptr;
  if (!structure) evalNodes(x);
  const double tf = structure ? 0 : x[tfIndex()];
  Triplets put{iRow, jCol, values};
  const int tfi = tfIndex();
  for (int k = 0; k < n_; ++k) {
    const double h2 = 0.5 * tf * dsig_[k];
    const int r0 = kDefects * k;
    // the four rows with node functions: own state not among the jet's variables for x and alt
    const J4* fa[4] = {nullptr, nullptr, nullptr, nullptr};
    const J4* fb[4] = {nullptr, nullptr, nullptr, nullptr};
    if (!structure) {
      fa[0] = &r_[k].x_rate, fb[0] = &r_[k + 1].x_rate;
      fa[1] = &r_[k].alt_rate, fb[1] = &r_[k + 1].alt_rate;
      fa[2] = &r_[k].accel, fb[2] = &r_[k + 1].accel;
      fa[3] = &r_[k].gamma_rate, fb[3] = &r_[k + 1].gamma_rate;
    }
    for (int d = 0; d < 4; ++d) {
      const int row = r0 + d;
      const Var state = static_cast<Var>(d);  // X, Alt, V, Gamma
      const int own_jet = d == 2 ? 0 : d == 3 ? 1 : -1;
      if (own_jet < 0) {
        put(row, var(k, state), -1);
        put(row, var(k + 1, state), 1);
      }
      for (int i = 0; i < 4; ++i) {
        double va = 0, vb = 0;
        if (!structure) {
          va = -h2 * fa[d]->g(i) - (i == own_jet ? 1 : 0);
          vb = -h2 * fb[d]->g(i) + (i == own_jet ? 1 : 0);
        }
        put(row, var(k, kAd[i]), va);
        put(row, var(k + 1, kAd[i]), vb);
      }
      put(row, tfi, structure ? 0 : -0.5 * dsig_[k] * (fa[d]->v + fb[d]->v));
    }
    const double* z = structure ? nullptr : x + kVarsPerNode * k;
    put(r0 + 4, var(k, Iw), -1);
    put(r0 + 4, var(k + 1, Iw), 1);
    put(r0 + 4, var(k, Omega), -h2);
    put(r0 + 4, var(k + 1, Omega), -h2);
    put(r0 + 4, tfi, structure ? 0 : -0.5 * dsig_[k] * (z[Omega] + z[kVarsPerNode + Omega]));
    put(r0 + 5, var(k, Omega), -1);
    put(r0 + 5, var(k + 1, Omega), 1);
    put(r0 + 5, var(k, M), -2 * h2 / p_.wing_inertia);
    put(r0 + 5, tfi, structure ? 0 : -dsig_[k] * z[M] / p_.wing_inertia);
  }
  for (int k = 0; k <= n_; ++k) {
    const int r = kDefects * n_ + kNodeRows * k;
    for (int i = 0; i < 4; ++i) put(r, var(k, kAd[i]), structure ? 0 : r_[k].sin_alpha_e.g(i));
    for (int i = 0; i < 4; ++i) put(r + 1, var(k, kAd[i]), structure ? 0 : r_[k].accel.g(i));
    put(r + 2, var(k, Iw), 1);
    put(r + 2, var(k, Gamma), -1);
    put(r + 3, var(k, Alt), 1);
    double d1 = 0;
    if (!structure) pathAlt(x[var(k, X)], &d1, nullptr);
    put(r + 3, var(k, X), -d1);
  }
  return put.count == nnz_j_;
}

bool CollocationNlp::eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda, bool,
                            Index nele_hess, Index* iRow, Index* jCol, Number* values) {
  if (n != nv_ || m != nr_ || nele_hess != nnz_h_) return false;
  const bool structure = values == nullptr;
  if (!structure) evalNodes(x);
  const double tf = structure ? 0 : x[tfIndex()];
  const double sf = obj_factor;
  const double mbar = p_.torque_max, tbar = p_.thrust_max;
  const int tfi = tfIndex();
  Triplets put{iRow, jCol, values};
  for (int k = 0; k <= n_; ++k) {
    // multiplier weights of the node functions, without the factor t_f of the step lengths
    double u[4] = {0, 0, 0, 0};  // x_rate, alt_rate, accel, gamma_rate
    double u_omega = 0;          // omega in the i_w defects
    if (!structure) {
      for (int s : {k - 1, k}) {
        if (s < 0 || s >= n_) continue;
        for (int d = 0; d < 4; ++d) u[d] -= 0.5 * dsig_[s] * lambda[kDefects * s + d];
        u_omega -= 0.5 * dsig_[s] * lambda[kDefects * s + 4];
      }
    }
    const int rn = kDefects * n_ + kNodeRows * k;
    Eigen::Matrix4d hb = Eigen::Matrix4d::Zero();
    Eigen::Vector4d gt = Eigen::Vector4d::Zero();  // the (t_f, jet variable) entries
    double d = 0, d1 = 0, d2 = 0, cp = 0;
    if (!structure) {
      const auto& r = r_[k];
      const double up = sf * wsig_[k] / p_.power_max();
      hb = tf * (u[0] * r.x_rate.h + u[1] * r.alt_rate.h + u[2] * r.accel.h + u[3] * r.gamma_rate.h +
                 up * r.drive_power.h) +
           lambda[rn] * r.sin_alpha_e.h + lambda[rn + 1] * r.accel.h;
      gt = u[0] * r.x_rate.g + u[1] * r.alt_rate.g + u[2] * r.accel.g + u[3] * r.gamma_rate.g + up * r.drive_power.g;
      // thrust differences of the regularisation
      const int nd = (k >= 1 ? 1 : 0) + (k < n_ ? 1 : 0);
      hb(3, 3) += sf * 2 * prob_.thrust_rate_weight * nd / (tbar * tbar);
      d = x[var(k, Alt)] - pathAlt(x[var(k, X)], &d1, &d2);
      cp = sf * prob_.path_weight * wsig_[k];
    }
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b <= a; ++b) put(var(k, kAd[a]), var(k, kAd[b]), hb(a, b));
    put(var(k, X), var(k, X), 2 * cp * tf * (d1 * d1 - d * d2) - (structure ? 0 : lambda[rn + 3] * d2));
    put(var(k, Alt), var(k, X), -2 * cp * tf * d1);
    put(var(k, Alt), var(k, Alt), 2 * cp * tf);
    put(tfi, var(k, X), -2 * cp * d * d1);
    put(tfi, var(k, Alt), 2 * cp * d);
    for (int i = 0; i < 4; ++i) put(tfi, var(k, kAd[i]), gt(i));
    put(tfi, var(k, Omega), u_omega);
    if (k < n_) {
      put(tfi, var(k, M), structure ? 0 : -dsig_[k] * lambda[kDefects * k + 5] / p_.wing_inertia);
      const int nd = (k >= 1 ? 1 : 0) + (k + 1 < n_ ? 1 : 0);
      put(var(k, M), var(k, M), sf * 2 * prob_.torque_rate_weight * nd / (mbar * mbar));
      if (k >= 1) put(var(k, M), var(k - 1, M), -sf * 2 * prob_.torque_rate_weight / (mbar * mbar));
    }
    if (k >= 1) put(var(k, T), var(k - 1, T), -sf * 2 * prob_.thrust_rate_weight / (tbar * tbar));
  }
  put(tfi, tfi, 0);
  return put.count == nnz_h_;
}

void CollocationNlp::finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                                       const Number*, Index m, const Number* g, const Number* lambda, Number,
                                       const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  if (x != nullptr && n == nv_) x_.assign(x, x + n);
  if (g != nullptr && m == nr_) g_.assign(g, g + m);
  if (lambda != nullptr && m == nr_) lambda_.assign(lambda, lambda + m);
}

bool CollocationNlp::intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                                           Number, Number, Number, Index, const Ipopt::IpoptData*,
                                           Ipopt::IpoptCalculatedQuantities*) {
  return !cancelRequested();
}

const char* CollocationNlp::rowName(int r, int* k) const {
  static const char* const kDefectNames[kDefects] = {
      "x defect (dx/dt = V cos gamma)",   "altitude defect (dalt/dt = V sin gamma)",
      "speed defect, eq (1)",             "flight-path defect, eq (2)",
      "tiltwing defect (di_w/dt = omega)", "tilt-rate defect, eq (3)"};
  static const char* const kNodeNames[kNodeRows] = {"effective angle of attack bound",
                                                    "acceleration limit", "angle of attack range",
                                                    "path band |alt - alt_path(x)|"};
  if (r < kDefects * n_) {
    *k = r / kDefects;
    return kDefectNames[r % kDefects];
  }
  const int q = r - kDefects * n_;
  *k = q / kNodeRows;
  return kNodeNames[q % kNodeRows];
}

}  // namespace tiltwing
