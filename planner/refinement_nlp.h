// Internal: the refinement stage's collocation program as an Ipopt::TNLP, exposed for the derivative tests.
#pragma once

#include <vector>

#include <IpTNLP.hpp>

#include "planner/aircraft_params.h"
#include "planner/jet.h"
#include "planner/longitudinal_dynamics.h"
#include "planner/path.h"

namespace tiltwing {

/// Data of one collocation program: the time grid, the bounds and the cost weights (SI units).
struct CollocationProblem {
  std::vector<double> sigma;         // (N+1) normalised node times, 0 = sigma_0 < ... < sigma_N = 1
  double x0 = 0, alt0 = 0, v0 = 0.5, gamma0 = 0, iw0 = 0, omega0 = 0;  // initial state
  double xf = 500, altf = 0, vf = 40;  // final position on the path and final speed
  bool final_trim = true;            // gamma_N = gammaf and omega_N = 0
  double gammaf = 0;                 // [rad]
  double v_min = 0.5, v_max = 40;
  double gamma_max = M_PI / 2;
  double iw_min = 0, iw_max = 100 * M_PI / 180;
  double alpha_min = -M_PI / 2, alpha_max = M_PI / 2;
  double thrust_max = 8855, torque_lo = -50, torque_hi = 50;  // plan bounds (margins applied) [N], [N m]
  double sin_alpha_e_max = 0.2588;   // |sin alpha_e| bound
  double accel_lo = -0.3 * 9.81, accel_hi = 0.3 * 9.81;  // [m/s^2]
  double band = 5;                   // |alt - alt_path(x)| <= band [m]
  double tf_lo = 1, tf_hi = 1000;    // final-time bounds [s]
  double time_weight = 0.05, path_weight = 0, torque_rate_weight = 0, thrust_rate_weight = 0;
  const Path* path = nullptr;        // alt_path(x)
};

/// Collocation of (1)-(4) on a free-final-time grid t_k = t_f sigma_k: trapezoidal for x, alt, V, gamma
/// and i_w with T linear between nodes; the torque is held over each step, so the tilt rate is integrated
/// exactly (omega_{k+1} = omega_k + h_k M_k / J_w) and i_w's trapezoid is exact too.
///
/// Variables, interleaved per node k (kVarsPerNode; the last node has no torque): x, alt, V, gamma, i_w,
/// omega, T, M; then t_f. Rows: per step the six defects (x, alt, V, gamma, i_w, omega); per node
/// sin alpha_e, dV/dt, alpha = i_w - gamma and alt - alt_path(x).
class CollocationNlp : public Ipopt::TNLP {
 public:
  static constexpr int kVarsPerNode = 8;
  static constexpr int kDefects = 6;
  static constexpr int kNodeRows = 4;
  enum Var { X = 0, Alt, V, Gamma, Iw, Omega, T, M };

  CollocationNlp(const AircraftParams& p, const CollocationProblem& prob, std::vector<double> start);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                              Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index m,
                              Ipopt::Number* g_scaling) override;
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

  int nodes() const { return n_ + 1; }
  int numVars() const { return nv_; }
  int numRows() const { return nr_; }
  /// Offset of variable `v` of node k, and of t_f.
  int var(int k, Var v) const { return kVarsPerNode * k + v; }
  int tfIndex() const { return nv_ - 1; }
  /// Name of row r's constraint and its node or step.
  const char* rowName(int r, int* k) const;
  /// Cost terms at a point: energy (tau V over P_bar), path and regularisation; the time term is w_t t_f.
  void costTerms(const double* x, double* energy, double* path_term, double* regularisation) const;

  const std::vector<double>& solution() const { return x_; }
  const std::vector<double>& constraintValues() const { return g_; }
  const std::vector<double>& multipliers() const { return lambda_; }
  Ipopt::SolverReturn returnStatus() const { return status_; }

 private:
  using J4 = Jet<4>;  // in (V, gamma, i_w, T)
  void evalNodes(const double* x);
  double pathAlt(double x, double* d1, double* d2) const;

  const AircraftParams& p_;
  const CollocationProblem& prob_;
  int n_, nv_, nr_, nnz_j_, nnz_h_;
  std::vector<double> dsig_;              // (N) sigma_{k+1} - sigma_k
  std::vector<double> wsig_;              // (N+1) trapezoid weights in sigma
  std::vector<LongitudinalRates<J4>> r_;  // (N+1) node functions with derivatives
  std::vector<double> x_, g_, lambda_;    // start / solution, constraint values, multipliers
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
};

}  // namespace tiltwing
