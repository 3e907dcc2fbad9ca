// The linear-quadratic horizon problem of a receding-horizon controller, and its interior-point solver:
//
//   min  sum_k [ 1/2 z_k' Q_k z_k + z_k' M_k u_k + 1/2 u_k' R_k u_k + q_k' z_k + r_k' u_k ]
//        + 1/2 z_N' P z_N + p' z_N
//   s.t. z_{k+1} = A_k z_k + B_k u_k + c_k,  z_0 given,  C_k z_k + D_k u_k <= e_k   (k = 0 .. N-1)
//
// A Mehrotra predictor-corrector on slacks s = e - C z - D u >= 0 and their multipliers. Each Newton step
// is itself an LQ problem (the barrier adds C' W C, C' W D, D' W D to Q, M, R with W = lambda / s), solved
// by one backward Riccati factorisation and two linear sweeps (predictor and corrector): O(N) per
// iteration, fixed-size Eigen blocks, nothing allocated after construction. Pure maths, no MuJoCo.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "planner/solve_status.h"

namespace tiltwing {

/// Settings of LqHorizon::solve().
struct LqHorizonSettings {
  int max_iter = 30;          // interior-point iterations; 0 returns IterationLimit at once (a test hook)
  double tol_mu = 1e-9;       // average complementarity lambda' s / rows at convergence
  double tol_feas = 1e-8;     // max |C z + D u + s - e| at convergence
  double tol_step = 1e-8;     // max |step of u| of the last iteration at convergence
  double time_budget_s = 0;   // wall-clock limit of one solve, checked per iteration; 0: none
  double cold_slack = 1;      // cold start: slacks and multipliers at least this
  double warm_floor = 1e-2;   // warm start: slacks and multipliers raised to at least this, so the
                              // first steps are not blocked at the boundary
};

/// Outcome of one solve.
struct LqHorizonResult {
  SolveStatus status = SolveStatus::NumericalError;
  int iterations = 0;
  double mu = 0;              // final average complementarity
  double infeasibility = 0;   // final max |C z + D u + s - e|
  bool timed_out = false;     // stopped by time_budget_s (status IterationLimit)
};

/// The horizon problem with NX states, NU inputs and NC inequality rows per stage, for up to
/// max_stages stages, and its solver. The caller fills stage(k), terminal and x0, then solve().
template <int NX, int NU, int NC>
class LqHorizon {
 public:
  using VecX = Eigen::Matrix<double, NX, 1>;
  using VecU = Eigen::Matrix<double, NU, 1>;
  using VecC = Eigen::Matrix<double, NC, 1>;
  using MatXX = Eigen::Matrix<double, NX, NX>;
  using MatXU = Eigen::Matrix<double, NX, NU>;
  using MatUX = Eigen::Matrix<double, NU, NX>;
  using MatUU = Eigen::Matrix<double, NU, NU>;
  using MatCX = Eigen::Matrix<double, NC, NX>;
  using MatCU = Eigen::Matrix<double, NC, NU>;

  /// One stage's data.
  struct Stage {
    MatXX a = MatXX::Identity();
    MatXU b = MatXU::Zero();
    VecX c = VecX::Zero();
    MatXX q = MatXX::Zero();
    MatXU m = MatXU::Zero();
    MatUU r = MatUU::Identity();
    VecX ql = VecX::Zero();   // linear state cost q_k
    VecU rl = VecU::Zero();   // linear input cost r_k
    MatCX cc = MatCX::Zero(); // C_k
    MatCU dd = MatCU::Zero(); // D_k
    VecC e = VecC::Constant(1);
  };

  /// Sizes every buffer for up to max_stages stages.
  explicit LqHorizon(int max_stages)
      : max_(max_stages), st_(max_stages), z_(max_stages + 1), u_(max_stages), s_(max_stages), l_(max_stages),
        pk_(max_stages + 1), kk_(max_stages), hu_(max_stages), dz_(max_stages + 1), du_(max_stages),
        ds_(max_stages), dl_(max_stages), dsa_(max_stages), dla_(max_stages), rl_(max_stages), tgt_(max_stages),
        cbar_(max_stages), kff_(max_stages) {}

  int maxStages() const { return max_; }
  /// Sets the horizon length N (1 .. maxStages()).
  void setStages(int n) { n_ = std::clamp(n, 1, max_); }
  int stages() const { return n_; }
  Stage& stage(int k) { return st_[k]; }
  const Stage& stage(int k) const { return st_[k]; }
  MatXX& terminalP() { return p_; }
  const MatXX& terminalP() const { return p_; }
  VecX& terminalLinear() { return pl_; }
  const VecX& terminalLinear() const { return pl_; }
  VecX& initialState() { return x0_; }
  const VecX& initialState() const { return x0_; }

  /// Solution (or the last iterate): state z_k (k = 0 .. N), input u_k, slack and multiplier of stage k.
  const VecX& state(int k) const { return z_[k]; }
  const VecU& input(int k) const { return u_[k]; }
  const VecC& slack(int k) const { return s_[k]; }
  const VecC& multiplier(int k) const { return l_[k]; }
  /// Sets the input guess of stage k (a warm start).
  void setInput(int k, const VecU& u) { u_[k] = u; }

  /// Moves the stored solution one stage earlier (stage k takes k + 1's; the last repeats): the warm
  /// start of the next update of a receding horizon.
  void shift() {
    for (int k = 0; k + 1 < n_; ++k) {
      u_[k] = u_[k + 1];
      s_[k] = s_[k + 1];
      l_[k] = l_[k + 1];
    }
  }

  /// Solves the problem; warm: from the stored inputs, slacks and multipliers (e.g. after shift()),
  /// else from zero inputs.
  LqHorizonResult solve(const LqHorizonSettings& set, bool warm) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    LqHorizonResult res;
    const int n = n_;
    if (!warm) {
      for (int k = 0; k < n; ++k) u_[k].setZero();
    }
    // states from the inputs, then slacks inside their bounds
    z_[0] = x0_;
    for (int k = 0; k < n; ++k) z_[k + 1] = st_[k].a * z_[k] + st_[k].b * u_[k] + st_[k].c;
    const double floor = warm ? set.warm_floor : set.cold_slack;
    for (int k = 0; k < n; ++k) {
      const VecC g = st_[k].e - st_[k].cc * z_[k] - st_[k].dd * u_[k];
      for (int i = 0; i < NC; ++i) {
        s_[k](i) = std::max(g(i), floor);
        l_[k](i) = warm ? std::max(l_[k](i), floor) : set.cold_slack;
      }
    }
    const double rows = static_cast<double>(n) * NC;
    double last_step = INFINITY;
    for (int it = 0;; ++it) {
      // residuals and complementarity at the current point
      double mu = 0, infeas = 0;
      for (int k = 0; k < n; ++k) {
        rl_[k] = st_[k].cc * z_[k] + st_[k].dd * u_[k] + s_[k] - st_[k].e;
        infeas = std::max(infeas, rl_[k].cwiseAbs().maxCoeff());
        mu += l_[k].dot(s_[k]);
        cbar_[k] = st_[k].a * z_[k] + st_[k].b * u_[k] + st_[k].c - z_[k + 1];
      }
      mu /= rows;
      res.iterations = it;
      res.mu = mu;
      res.infeasibility = infeas;
      if (!std::isfinite(mu) || !std::isfinite(infeas)) {
        res.status = SolveStatus::NumericalError;
        return res;
      }
      if (mu <= set.tol_mu && infeas <= set.tol_feas && last_step <= set.tol_step) {
        res.status = SolveStatus::Solved;
        return res;
      }
      if (it >= set.max_iter) {
        res.status = SolveStatus::IterationLimit;
        return res;
      }
      if (set.time_budget_s > 0 && std::chrono::duration<double>(Clock::now() - start).count() > set.time_budget_s) {
        res.status = SolveStatus::IterationLimit;
        res.timed_out = true;
        return res;
      }
      if (!factorize()) {
        // near the solution lambda / s grows without bound and the Riccati factor can break down; with
        // complementarity and feasibility already converged the point is usable, short of the step test
        const bool converged = mu <= set.tol_mu && infeas <= set.tol_feas;
        res.status = converged ? SolveStatus::Inaccurate : SolveStatus::NumericalError;
        return res;
      }
      // predictor: the affine-scaling direction (target complementarity 0)
      for (int k = 0; k < n; ++k) target(k) = l_[k].cwiseProduct(s_[k]);
      sweep(dz_, du_, ds_, dl_);
      const double a_aff = stepToBoundary(ds_, dl_, 1.0);
      double mu_aff = 0;
      for (int k = 0; k < n; ++k) mu_aff += (l_[k] + a_aff * dl_[k]).dot(s_[k] + a_aff * ds_[k]);
      mu_aff /= rows;
      const double sigma = std::pow(std::clamp(mu_aff / std::max(mu, 1e-300), 0.0, 1.0), 3);
      // corrector: centring plus the second-order term of the predictor
      for (int k = 0; k < n; ++k) {
        dsa_[k] = ds_[k];
        dla_[k] = dl_[k];
        target(k) = l_[k].cwiseProduct(s_[k]) + dsa_[k].cwiseProduct(dla_[k]) - VecC::Constant(sigma * mu);
      }
      sweep(dz_, du_, ds_, dl_);
      const double alpha = stepToBoundary(ds_, dl_, 0.995);
      double step = 0;
      for (int k = 0; k < n; ++k) {
        z_[k + 1] += alpha * dz_[k + 1];
        u_[k] += alpha * du_[k];
        s_[k] += alpha * ds_[k];
        l_[k] += alpha * dl_[k];
        step = std::max(step, alpha * du_[k].cwiseAbs().maxCoeff());
      }
      last_step = step;
    }
  }

 private:
  // the complementarity target lambda o s - sigma mu (+ correction) of the next sweep
  VecC& target(int k) { return tgt_[k]; }

  // backward Riccati factorisation of the barrier-modified problem: K_k, the Cholesky factor of H_uu
  bool factorize() {
    const int n = n_;
    pk_[n] = p_;
    for (int k = n - 1; k >= 0; --k) {
      const Stage& g = st_[k];
      const VecC w = l_[k].cwiseQuotient(s_[k]);
      const MatXX qt = g.q + g.cc.transpose() * w.asDiagonal() * g.cc;
      const MatXU mt = g.m + g.cc.transpose() * w.asDiagonal() * g.dd;
      const MatUU rt = g.r + g.dd.transpose() * w.asDiagonal() * g.dd;
      const MatXX& p = pk_[k + 1];
      const MatUX pb_a = (p * g.b).transpose() * g.a;
      const MatUU huu = rt + g.b.transpose() * p * g.b;
      const MatUX hux = mt.transpose() + pb_a;
      hu_[k].compute(huu);
      if (hu_[k].info() != Eigen::Success) return false;
      kk_[k] = -hu_[k].solve(hux);
      if (k > 0) {
        MatXX pn = qt + g.a.transpose() * p * g.a + hux.transpose() * kk_[k];
        pk_[k] = 0.5 * (pn + pn.transpose());
        if (!pk_[k].allFinite()) return false;
      }
    }
    return kk_[0].allFinite();
  }

  // one Newton direction for the complementarity target tgt_: backward linear sweep, forward rollout
  void sweep(std::vector<VecX>& dz, std::vector<VecU>& du, std::vector<VecC>& ds, std::vector<VecC>& dl) {
    const int n = n_;
    VecX pnext = p_ * z_[n] + pl_;  // p_N: the gradient of the terminal cost
    for (int k = n - 1; k >= 0; --k) {
      const Stage& g = st_[k];
      const VecC v = (l_[k].cwiseProduct(rl_[k]) - tgt_[k]).cwiseQuotient(s_[k]);
      const VecC lam = l_[k] + v;
      const VecX gz = g.q * z_[k] + g.m * u_[k] + g.ql + g.cc.transpose() * lam;
      const VecU gu = g.m.transpose() * z_[k] + g.r * u_[k] + g.rl + g.dd.transpose() * lam;
      const VecX pc = pk_[k + 1] * cbar_[k] + pnext;
      const VecU hu = gu + g.b.transpose() * pc;
      kff_[k] = -hu_[k].solve(hu);
      if (k > 0) pnext = gz + g.a.transpose() * pc + kk_[k].transpose() * hu;
    }
    dz[0].setZero();
    for (int k = 0; k < n; ++k) {
      const Stage& g = st_[k];
      du[k] = kk_[k] * dz[k] + kff_[k];
      dz[k + 1] = g.a * dz[k] + g.b * du[k] + cbar_[k];
      ds[k] = -rl_[k] - g.cc * dz[k] - g.dd * du[k];
      dl[k] = (-tgt_[k] - l_[k].cwiseProduct(ds[k])).cwiseQuotient(s_[k]);
    }
  }

  // largest step in (0, 1] keeping s and lambda positive, times `fraction`
  double stepToBoundary(const std::vector<VecC>& ds, const std::vector<VecC>& dl, double fraction) const {
    double a = 1;
    for (int k = 0; k < n_; ++k) {
      for (int i = 0; i < NC; ++i) {
        if (ds[k](i) < 0) a = std::min(a, -fraction * s_[k](i) / ds[k](i));
        if (dl[k](i) < 0) a = std::min(a, -fraction * l_[k](i) / dl[k](i));
      }
    }
    return a;
  }

  int max_ = 0, n_ = 1;
  std::vector<Stage> st_;
  MatXX p_ = MatXX::Zero();
  VecX pl_ = VecX::Zero(), x0_ = VecX::Zero();
  std::vector<VecX> z_;
  std::vector<VecU> u_;
  std::vector<VecC> s_, l_;
  std::vector<MatXX> pk_;                      // Riccati matrices of the current factorisation
  std::vector<MatUX> kk_;                      // feedback gains
  std::vector<Eigen::LLT<MatUU>> hu_;          // Cholesky factors of H_uu
  std::vector<VecX> dz_;
  std::vector<VecU> du_;
  std::vector<VecC> ds_, dl_, dsa_, dla_, rl_, tgt_;
  std::vector<VecX> cbar_;                     // dynamics residuals
  std::vector<VecU> kff_;                      // feedforward terms of the Newton direction
};

}  // namespace tiltwing
