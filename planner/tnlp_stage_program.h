// An IPOPT TNLP seen as a StageProgram, so that one formulation is solved by IPOPT or by StructuredIpm.
#pragma once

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
    Ipopt::TNLP::IndexStyleEnum style;
    nlp_.get_nlp_info(n_, m_, nj_, nh_, style);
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

 private:
  Ipopt::TNLP& nlp_;
  int stages_;
  std::vector<int> var_stage_, var_slot_, row_stage_;
  Ipopt::Index n_ = 0, m_ = 0, nj_ = 0, nh_ = 0;
};

}  // namespace tiltwing
