// An IPOPT TNLP seen as a StageProgram, so that one formulation is solved by IPOPT or by StructuredIpm.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <IpTNLP.hpp>

#include "common/cancellation.h"
#include "planner/structured_ipm.h"

namespace tiltwing {

/// Adapts `nlp` (which must outlive this object) with an explicit stage map of its variables and rows.
class TnlpStageProgram : public StageProgram {
 public:
  TnlpStageProgram(Ipopt::TNLP& nlp, int stages, std::vector<int> var_stage, std::vector<int> var_slot,
                   std::vector<int> row_stage)
      : nlp_(nlp), stages_(stages), var_stage_(std::move(var_stage)), var_slot_(std::move(var_slot)),
        row_stage_(std::move(row_stage)) {
    nlp_.get_nlp_info(n_, m_, nj_, nh_, style_);
  }
  int numVars() override { return n_; }
  int numRows() override { return m_; }
  int numStages() override { return stages_; }
  int varStage(int i) override { return var_stage_[i]; }
  int varSlot(int i) override { return var_slot_[i]; }
  int rowStage(int r) override { return row_stage_[r]; }
  bool bounds(double* xl, double* xu, double* gl, double* gu) override {
    return nlp_.get_bounds_info(n_, xl, xu, m_, gl, gu);
  }
  bool startingPoint(double* x) override {
    return nlp_.get_starting_point(n_, true, x, false, nullptr, nullptr, m_, false, nullptr);
  }
  bool objective(const double* x, double* f) override { return nlp_.eval_f(n_, x, true, *f); }
  bool gradient(const double* x, double* grad) override { return nlp_.eval_grad_f(n_, x, true, grad); }
  bool rows(const double* x, double* g) override { return nlp_.eval_g(n_, x, true, m_, g); }
  int jacobianNonzeros() override { return nj_; }
  bool jacobianStructure(int* row, int* col) override {
    return nlp_.eval_jac_g(n_, nullptr, false, m_, nj_, row, col, nullptr);
  }
  bool jacobianValues(const double* x, double* values) override {
    return nlp_.eval_jac_g(n_, x, true, m_, nj_, nullptr, nullptr, values);
  }
  int hessianNonzeros() override { return nh_; }
  bool hessianStructure(int* row, int* col) override {
    return nlp_.eval_h(n_, nullptr, false, 0, m_, nullptr, false, nh_, row, col, nullptr);
  }
  bool hessianValues(const double* x, double obj_factor, const double* lambda, double* values) override {
    return nlp_.eval_h(n_, x, true, obj_factor, m_, lambda, true, nh_, nullptr, nullptr, values);
  }
  bool stopRequested() override { return cancelRequested(); }

 protected:
  Ipopt::TNLP& nlp_;
  int stages_;
  std::vector<int> var_stage_, var_slot_, row_stage_;
  Ipopt::Index n_ = 0, m_ = 0, nj_ = 0, nh_ = 0;
  Ipopt::TNLP::IndexStyleEnum style_ = Ipopt::TNLP::C_STYLE;
};

/// The same with the TNLP's own scaling (get_scaling_parameters, as IPOPT applies it): the interior point
/// sees x~ = d_x x, g~ = d_g g and f~ = s_f f, so that its tolerances mean what IPOPT's do.
class ScaledTnlpStageProgram : public TnlpStageProgram {
 public:
  ScaledTnlpStageProgram(Ipopt::TNLP& nlp, int stages, std::vector<int> var_stage, std::vector<int> var_slot,
                         std::vector<int> row_stage)
      : TnlpStageProgram(nlp, stages, std::move(var_stage), std::move(var_slot), std::move(row_stage)),
        dx_(n_, 1.0), dg_(m_, 1.0), x_(n_), lam_(m_) {
    // the scaled callbacks index the scaling with the TNLP's own row and column numbers
    if (style_ != Ipopt::TNLP::C_STYLE) throw std::logic_error("ScaledTnlpStageProgram needs a C_STYLE TNLP");
    bool use_x = false, use_g = false;
    if (!nlp_.get_scaling_parameters(sf_, use_x, n_, dx_.data(), use_g, m_, dg_.data())) sf_ = 1, use_x = use_g = false;
    if (!use_x) std::fill(dx_.begin(), dx_.end(), 1.0);
    if (!use_g) std::fill(dg_.begin(), dg_.end(), 1.0);
  }
  bool bounds(double* xl, double* xu, double* gl, double* gu) override {
    if (!TnlpStageProgram::bounds(xl, xu, gl, gu)) return false;
    for (int i = 0; i < n_; ++i) scaleBound(&xl[i], &xu[i], dx_[i]);
    for (int r = 0; r < m_; ++r) scaleBound(&gl[r], &gu[r], dg_[r]);
    return true;
  }
  bool startingPoint(double* x) override {
    if (!TnlpStageProgram::startingPoint(x)) return false;
    for (int i = 0; i < n_; ++i) x[i] *= dx_[i];
    return true;
  }
  bool objective(const double* x, double* f) override {
    if (!TnlpStageProgram::objective(unscale(x), f)) return false;
    *f *= sf_;
    return true;
  }
  bool gradient(const double* x, double* grad) override {
    if (!TnlpStageProgram::gradient(unscale(x), grad)) return false;
    for (int i = 0; i < n_; ++i) grad[i] *= sf_ / dx_[i];
    return true;
  }
  bool rows(const double* x, double* g) override {
    if (!TnlpStageProgram::rows(unscale(x), g)) return false;
    for (int r = 0; r < m_; ++r) g[r] *= dg_[r];
    return true;
  }
  bool jacobianStructure(int* row, int* col) override {
    if (!TnlpStageProgram::jacobianStructure(row, col)) return false;
    jrow_.assign(row, row + nj_);
    jcol_.assign(col, col + nj_);
    return true;
  }
  bool jacobianValues(const double* x, double* values) override {
    if (static_cast<int>(jrow_.size()) != nj_ && !readJacobianStructure()) return false;
    if (!TnlpStageProgram::jacobianValues(unscale(x), values)) return false;
    for (int e = 0; e < nj_; ++e) values[e] *= dg_[jrow_[e]] / dx_[jcol_[e]];
    return true;
  }
  bool hessianStructure(int* row, int* col) override {
    if (!TnlpStageProgram::hessianStructure(row, col)) return false;
    hrow_.assign(row, row + nh_);
    hcol_.assign(col, col + nh_);
    return true;
  }
  bool hessianValues(const double* x, double obj_factor, const double* lambda, double* values) override {
    if (static_cast<int>(hrow_.size()) != nh_ && !readHessianStructure()) return false;
    for (int r = 0; r < m_; ++r) lam_[r] = lambda[r] * dg_[r];
    if (!TnlpStageProgram::hessianValues(unscale(x), obj_factor * sf_, lam_.data(), values)) return false;
    for (int e = 0; e < nh_; ++e) values[e] /= dx_[hrow_[e]] * dx_[hcol_[e]];
    return true;
  }
  /// The unscaled point and row multipliers of a scaled solution (IPOPT's conventions); not the bounds'.
  void unscalePoint(const IpmPoint& scaled, std::vector<double>* x, std::vector<double>* lambda) const {
    x->resize(n_);
    lambda->resize(m_);
    for (int i = 0; i < n_; ++i) (*x)[i] = scaled.x[i] / dx_[i];
    for (int r = 0; r < m_; ++r) (*lambda)[r] = scaled.lambda[r] * dg_[r] / sf_;
  }

 private:
  // a finite bound stays finite once scaled, and none becomes finite
  static void scaleBound(double* lo, double* hi, double d) {
    *lo = *lo > -1e19 ? std::max(*lo * d, -9e18) : -1e20;
    *hi = *hi < 1e19 ? std::min(*hi * d, 9e18) : 1e20;
  }
  const double* unscale(const double* x) {
    for (int i = 0; i < n_; ++i) x_[i] = x[i] / dx_[i];
    return x_.data();
  }
  bool readJacobianStructure() {
    std::vector<int> r(nj_), c(nj_);
    return jacobianStructure(r.data(), c.data());
  }
  bool readHessianStructure() {
    std::vector<int> r(nh_), c(nh_);
    return hessianStructure(r.data(), c.data());
  }
  double sf_ = 1;
  std::vector<double> dx_, dg_, x_, lam_;
  std::vector<int> jrow_, jcol_, hrow_, hcol_;
};

}  // namespace tiltwing
