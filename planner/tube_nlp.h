// Internal: the IPOPT formulation of P2-double-dagger, exposed for the derivative tests.
#pragma once

#include <cmath>
#include <vector>

#include <IpTNLP.hpp>

#include "planner/tnlp_stage_program.h"
#include "planner/tube_program.h"

namespace tiltwing {

/// P2-double-dagger as an Ipopt::TNLP with exact sparse Jacobian and Hessian.
///
/// An equivalent reformulation of (36)-(38) for speed: the tube cell at step k is described by the
/// tiltwing angle i_w,k and the angles of attack at its two vertices, a_k = i_w,k - gamma_hi,k (lowest)
/// and b_k = i_w,k - gamma_lo,k (highest). The alpha bounds from alpha_e,max and the thrust limit
/// T(tau_k, alpha) <= T_bar (an interval of alpha, as cos a + lambda sin a - kappa is concave) then
/// become simple bounds on a_k and b_k instead of 4N rows. Without feedback gains the i_w tube has
/// zero width (the i_w dynamics are linear and exact), so i_w needs one variable per step.
///
/// Variables, interleaved per step k (kVarsPerStep, the last step has only the first four):
/// i_w, a, b, zeta, u = M / M_scale, theta. Rows per step k (kRowsPerStep): the tilt dynamics (30),
/// (31); (36) at both vertices; (37) at both vertices; the two theta rows of the objective's slack.
class TubeNlp : public Ipopt::TNLP {
 public:
  static constexpr int kVarsPerStep = 6;
  static constexpr int kRowsPerStep = 8;

  /// Keeps references to its arguments, which must outlive it and not change: the per-step weights, the
  /// alpha boxes and the reference angle's cosine and sine are computed here, once.
  TubeNlp(const AircraftParams& p, const TubeProblem& prob, const TubeSettings& s, const TubeWarmStart* start);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  /// Polled every IPOPT iteration: returning false stops the solve when a cancellation was requested.
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  int numVars() const { return nv_; }
  int numRows() const { return nr_; }
  /// Variable offsets.
  int iw(int k) const { return kVarsPerStep * k; }
  int aLo(int k) const { return kVarsPerStep * k + 1; }
  int aHi(int k) const { return kVarsPerStep * k + 2; }
  int zeta(int k) const { return kVarsPerStep * k + 3; }
  int u(int k) const { return kVarsPerStep * k + 4; }
  int theta(int k) const { return kVarsPerStep * k + 5; }
  double torqueScale() const { return m_scale_; }
  /// Name of row r's constraint and its step.
  const char* rowName(int r, int* step) const;
  /// Bounds of a and b at step k (alpha_e limit, fit range and thrust limit); false if empty.
  bool alphaBox(int k, double* lo, double* hi) const;

  const TubeWarmStart& result() const { return result_; }
  Ipopt::SolverReturn returnStatus() const { return status_; }

 private:
  const AircraftParams& p_;
  const TubeProblem& prob_;
  const TubeSettings& s_;
  const TubeWarmStart* start_;
  int n_, nv_, nr_, nnz_j_, nnz_h_;
  double m_scale_, obj_scale_;
  std::vector<double> c_, w_;          // (N) delta_k/(m E_k); objective weights delta_k / sqrt(E_k)
  std::vector<double> cos_g0_, sin_g0_;  // (N) of the reference gamma_k of (37)
  std::vector<double> box_lo_, box_hi_;  // (N) alpha box of the cell vertices
  // step k's vertex angles v = i_w - alpha at the lower and upper alpha, with their cosines and sines, for the
  // last (i_w, alpha_lo, alpha_hi) they were computed at: the rows, the Jacobian and the Hessian at one point
  // share them (the trigonometry was most of the evaluation). So the evaluation callbacks write this cache:
  // one TubeNlp is not evaluated from two threads at once
  struct VertexTrig {
    double i = NAN, al = NAN, ah = NAN;  // NaN: never computed
    double cos_l = 0, sin_l = 0, cos_h = 0, sin_h = 0;
  };
  std::vector<VertexTrig> trig_;  // (N)
  const VertexTrig& vertexTrig(int k, double i, double al, double ah);
  TubeWarmStart result_;
  std::vector<double> g_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;

 public:
  const std::vector<double>& rows() const { return g_; }
};

/// The structured solver's view of `nlp` (which must outlive it): step k's variables and rows are stage k,
/// the last point's four variables a stage of their own.
TnlpStageProgram tubeStageProgram(TubeNlp& nlp);

}  // namespace tiltwing
