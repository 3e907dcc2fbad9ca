// The receding-horizon LQ problem of sim/lq_horizon.h solved by the planner's structured interior-point
// method (planner/structured_ipm.h), so that the MPC and the tube program share one solver.
//
// The horizon problem becomes a StageProgram with N + 1 stages: stage 0 holds u_0 (z_0 is the measured
// state, a constant), stages 1 .. N-1 hold (z_k, u_k), stage N holds z_N. Stage k's rows are the dynamics
// z_{k+1} - A_k z_k - B_k u_k = c_k (equalities coupling k to k+1) and its limits C_k z_k + D_k u_k <= e_k.
// The blocks are dense, so the sparsity pattern does not depend on the values of an update. LqHorizon
// stays the second, independent solver of the same problem (its Riccati recursion), the tests' cross-check.
#pragma once

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "planner/structured_ipm.h"
#include "sim/lq_horizon.h"

namespace tiltwing {

/// Outcome of StructuredHorizon::solve, in LqHorizon's terms.
struct StructuredHorizonResult {
  SolveStatus status = SolveStatus::NumericalError;
  int iterations = 0;
  bool timed_out = false;     // stopped by the time budget (status IterationLimit)
  bool resetup = false;       // a bound changed kind: the solver was set up again (and started cold)
  std::string message;
};

/// The interior-point settings for a receding horizon: warm starts from the shifted solution get a
/// push of 1e-2 into the interior and complementarity products of at least 1e-4 (the planner's 1e-9
/// suit an unchanged program; a shifted horizon's active set moves).
inline StructuredIpmSettings recedingHorizonIpmSettings() {
  StructuredIpmSettings s;
  s.warm_push = 1e-2;
  s.warm_mu = 1e-4;
  return s;
}

/// Solves an LqHorizon<NX, NU, NC>'s problem (its stages, terminal cost and initial state) with
/// StructuredIpm<NX + NU, NX>. Sized once for the LqHorizon's maximum horizon; set the horizon length
/// there before the first solve and keep it.
template <int NX, int NU, int NC>
class StructuredHorizon {
 public:
  using Horizon = LqHorizon<NX, NU, NC>;
  using VecU = typename Horizon::VecU;
  using VecC = typename Horizon::VecC;
  using Ipm = StructuredIpm<NX + NU, NX>;

  /// Reads the structure of `h`'s problem at its current horizon length; false with `error` if the
  /// solver rejects it.
  bool setup(const Horizon& h, const StructuredIpmSettings& s, std::string* error) {
    prog_.h = &h;
    prog_.n = h.stages();
    ipm_ = std::make_unique<Ipm>(s);
    point_ = IpmPoint();
    u_.assign(prog_.n, VecU::Zero());
    slack_.assign(prog_.n, VecC::Zero());
    return ipm_->setup(prog_, error);
  }

  /// Solves from the previous solution shifted by one stage (`warm`, when there is one), else cold; a
  /// positive `budget_s` stops the iterations once that much wall-clock time has passed.
  StructuredHorizonResult solve(bool warm, double budget_s, int max_iter) {
    StructuredHorizonResult res;
    if (!ipm_) {
      res.message = "StructuredHorizon::solve before setup";
      return res;
    }
    bool use_warm = warm && point_.valid();
    bool resetup = false;
    // the initial state and the limits move between updates; they are the rows' bounds. A limit that
    // appears or vanishes (an infinite bound) changes the KKT layout: set the solver up again, cold
    if (!ipm_->refreshBounds(prog_, &res.message)) {
      if (!ipm_->setup(prog_, &res.message)) {
        point_ = IpmPoint();
        readSolution();
        return res;
      }
      point_ = IpmPoint();
      use_warm = false;
      resetup = true;
    }
    if (use_warm) shiftPoint();
    prog_.deadline = budget_s > 0 ? std::chrono::steady_clock::now() +
                                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                            std::chrono::duration<double>(budget_s))
                                  : std::chrono::steady_clock::time_point::max();
    ipm_->settings().max_iter = max_iter;
    const StructuredIpmResult r = ipm_->solve(prog_, &point_, use_warm);
    res.status = r.status;
    res.iterations = r.iterations;
    res.timed_out = r.cancelled;
    res.message = r.message;
    res.resetup = resetup;
    if (r.cancelled) res.status = SolveStatus::IterationLimit;
    if (!usable(res.status)) point_ = IpmPoint();  // the next solve starts cold
    readSolution();
    return res;
  }

  /// The solution: input and limit slack e - C z - D u of stage k.
  const VecU& input(int k) const { return u_[k]; }
  const VecC& slack(int k) const { return slack_[k]; }

 private:
  // the StageProgram view of the LqHorizon's data
  struct Program : StageProgram {
    const Horizon* h = nullptr;
    int n = 1;  // horizon stages N
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();

    static constexpr int kRowsPerStage = NX + NC;
    // variable index of u_k (k = 0 .. N-1) and of z_k (k = 1 .. N)
    int uIndex(int k) const { return k == 0 ? 0 : NU + (k - 1) * (NX + NU) + NX; }
    int zIndex(int k) const { return NU + (k - 1) * (NX + NU); }

    int numVars() override { return n * (NX + NU); }
    int numRows() override { return n * kRowsPerStage; }
    int numStages() override { return n + 1; }
    int varStage(int i) override { return i < NU ? 0 : 1 + (i - NU) / (NX + NU); }
    int varSlot(int i) override { return i < NU ? NX + i : (i - NU) % (NX + NU); }
    int rowStage(int r) override { return r / kRowsPerStage; }

    bool bounds(double* xl, double* xu, double* gl, double* gu) override {
      std::fill(xl, xl + numVars(), -1e20);
      std::fill(xu, xu + numVars(), 1e20);
      for (int k = 0; k < n; ++k) {
        const auto& g = h->stage(k);
        typename Horizon::VecX c = g.c;
        typename Horizon::VecC e = g.e;
        if (k == 0) {  // the measured state is a constant of stage 0's rows
          c += g.a * h->initialState();
          e -= g.cc * h->initialState();
        }
        for (int i = 0; i < NX; ++i) gl[k * kRowsPerStage + i] = gu[k * kRowsPerStage + i] = c(i);
        for (int j = 0; j < NC; ++j) {
          gl[k * kRowsPerStage + NX + j] = -1e20;
          gu[k * kRowsPerStage + NX + j] = e(j);
        }
      }
      return true;
    }

    bool startingPoint(double* x) override {
      // zero inputs and their rollout: the dynamics hold at the start
      typename Horizon::VecX z = h->initialState();
      for (int k = 0; k < n; ++k) {
        for (int i = 0; i < NU; ++i) x[uIndex(k) + i] = 0;
        z = h->stage(k).a * z + h->stage(k).c;
        for (int i = 0; i < NX; ++i) x[zIndex(k + 1) + i] = z(i);
      }
      return true;
    }

    // the stage-k state (z_0 for k = 0) and input of x
    typename Horizon::VecX stateOf(const double* x, int k) const {
      if (k == 0) return h->initialState();
      return Eigen::Map<const typename Horizon::VecX>(x + zIndex(k));
    }
    VecU inputOf(const double* x, int k) const { return Eigen::Map<const VecU>(x + uIndex(k)); }

    bool objective(const double* x, double* f) override {
      double sum = 0;
      for (int k = 0; k < n; ++k) {
        const auto& g = h->stage(k);
        const auto z = stateOf(x, k);
        const VecU u = inputOf(x, k);
        sum += 0.5 * z.dot(g.q * z) + z.dot(g.m * u) + 0.5 * u.dot(g.r * u) + g.ql.dot(z) + g.rl.dot(u);
      }
      const auto zn = stateOf(x, n);
      sum += 0.5 * zn.dot(h->terminalP() * zn) + h->terminalLinear().dot(zn);
      *f = sum;
      return true;
    }

    bool gradient(const double* x, double* grad) override {
      for (int k = 0; k < n; ++k) {
        const auto& g = h->stage(k);
        const auto z = stateOf(x, k);
        const VecU u = inputOf(x, k);
        const typename Horizon::MatXX qs = 0.5 * (g.q + g.q.transpose());
        const typename Horizon::MatUU rs = 0.5 * (g.r + g.r.transpose());
        Eigen::Map<VecU>(grad + uIndex(k)) = g.m.transpose() * z + rs * u + g.rl;
        if (k > 0) Eigen::Map<typename Horizon::VecX>(grad + zIndex(k)) = qs * z + g.m * u + g.ql;
      }
      const typename Horizon::MatXX ps = 0.5 * (h->terminalP() + h->terminalP().transpose());
      Eigen::Map<typename Horizon::VecX>(grad + zIndex(n)) = ps * stateOf(x, n) + h->terminalLinear();
      return true;
    }

    bool rows(const double* x, double* g) override {
      for (int k = 0; k < n; ++k) {
        const auto& s = h->stage(k);
        const VecU u = inputOf(x, k);
        typename Horizon::VecX dyn = stateOf(x, k + 1) - s.b * u;
        typename Horizon::VecC lim = s.dd * u;
        if (k > 0) {
          const auto z = stateOf(x, k);
          dyn -= s.a * z;
          lim += s.cc * z;
        }
        Eigen::Map<typename Horizon::VecX>(g + k * kRowsPerStage) = dyn;
        Eigen::Map<typename Horizon::VecC>(g + k * kRowsPerStage + NX) = lim;
      }
      return true;
    }

    // visits the Jacobian's entries in one fixed order: (row, column, value)
    template <class F>
    void visitJacobian(F&& f) const {
      for (int k = 0; k < n; ++k) {
        const auto& s = h->stage(k);
        const int r0 = k * kRowsPerStage;
        for (int i = 0; i < NX; ++i) {
          f(r0 + i, zIndex(k + 1) + i, 1.0);
          if (k > 0) {
            for (int j = 0; j < NX; ++j) f(r0 + i, zIndex(k) + j, -s.a(i, j));
          }
          for (int j = 0; j < NU; ++j) f(r0 + i, uIndex(k) + j, -s.b(i, j));
        }
        for (int i = 0; i < NC; ++i) {
          if (k > 0) {
            for (int j = 0; j < NX; ++j) f(r0 + NX + i, zIndex(k) + j, s.cc(i, j));
          }
          for (int j = 0; j < NU; ++j) f(r0 + NX + i, uIndex(k) + j, s.dd(i, j));
        }
      }
    }
    int jacobianNonzeros() override {
      int count = 0;
      visitJacobian([&](int, int, double) { ++count; });
      return count;
    }
    bool jacobianStructure(int* row, int* col) override {
      int e = 0;
      visitJacobian([&](int r, int c, double) {
        row[e] = r;
        col[e] = c;
        ++e;
      });
      return true;
    }
    bool jacobianValues(const double*, double* values) override {
      int e = 0;
      visitJacobian([&](int, int, double v) { values[e++] = v; });
      return true;
    }

    // visits the lower triangle of the objective's Hessian (row >= column) in one fixed order
    template <class F>
    void visitHessian(F&& f) const {
      for (int k = 0; k < n; ++k) {
        const auto& s = h->stage(k);
        const int u0 = uIndex(k);
        if (k > 0) {
          const int z0 = zIndex(k);  // z_k precedes u_k: the M block is below the diagonal as M'
          for (int a = 0; a < NX; ++a) {
            for (int b = 0; b <= a; ++b) f(z0 + a, z0 + b, 0.5 * (s.q(a, b) + s.q(b, a)));
          }
          for (int a = 0; a < NU; ++a) {
            for (int b = 0; b < NX; ++b) f(u0 + a, z0 + b, s.m(b, a));
          }
        }
        for (int a = 0; a < NU; ++a) {
          for (int b = 0; b <= a; ++b) f(u0 + a, u0 + b, 0.5 * (s.r(a, b) + s.r(b, a)));
        }
      }
      const auto& p = h->terminalP();
      const int zn = zIndex(n);
      for (int a = 0; a < NX; ++a) {
        for (int b = 0; b <= a; ++b) f(zn + a, zn + b, 0.5 * (p(a, b) + p(b, a)));
      }
    }
    int hessianNonzeros() override {
      int count = 0;
      visitHessian([&](int, int, double) { ++count; });
      return count;
    }
    bool hessianStructure(int* row, int* col) override {
      int e = 0;
      visitHessian([&](int r, int c, double) {
        row[e] = r;
        col[e] = c;
        ++e;
      });
      return true;
    }
    bool hessianValues(const double*, double obj_factor, const double*, double* values) override {
      int e = 0;  // the rows are affine: only the objective has curvature
      visitHessian([&](int, int, double v) { values[e++] = obj_factor * v; });
      return true;
    }
    bool stopRequested() override { return std::chrono::steady_clock::now() > deadline; }
  };

  // the stored point one stage on: stage k takes stage k + 1's values, the last stage's repeat
  void shiftPoint() {
    const int n = prog_.n;
    std::vector<double>& x = point_.x;
    for (int k = 0; k + 1 < n; ++k) {
      std::copy_n(x.begin() + prog_.uIndex(k + 1), NU, x.begin() + prog_.uIndex(k));
      std::copy_n(x.begin() + prog_.zIndex(k + 2), NX, x.begin() + prog_.zIndex(k + 1));
    }
    std::vector<double>& l = point_.lambda;
    constexpr int R = Program::kRowsPerStage;
    for (int k = 0; k + 1 < n; ++k) std::copy_n(l.begin() + (k + 1) * R, R, l.begin() + k * R);
  }

  void readSolution() {
    const double* x = point_.valid() ? point_.x.data() : nullptr;
    for (int k = 0; k < prog_.n; ++k) {
      if (!x) {
        u_[k].setZero();
        slack_[k].setZero();
        continue;
      }
      u_[k] = prog_.inputOf(x, k);
      const auto& s = prog_.h->stage(k);
      slack_[k] = s.e - s.cc * prog_.stateOf(x, k) - s.dd * u_[k];
    }
  }

  Program prog_;
  std::unique_ptr<Ipm> ipm_;
  IpmPoint point_;             // the last solution (empty: none)
  std::vector<VecU> u_;        // (N) inputs of the last solve
  std::vector<VecC> slack_;    // (N) limit slacks of the last solve
};

}  // namespace tiltwing
