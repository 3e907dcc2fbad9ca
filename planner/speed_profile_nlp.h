// Internal: the IPOPT TNLP of P1-dagger with the time term, exposed so that tests can check its
// derivatives against finite differences. Not part of the public API; needs the IPOPT headers.
#pragma once

#include <IpTNLP.hpp>
#include <vector>

#include "planner/speed_profile_internal.h"

namespace tiltwing {
namespace p1 {

/// min sum tau_k delta_k / P_bar + w_t sum_{k<N} delta_k / sqrt(E_k) subject to the 2N linear rows of Data.
/// x = [tau (N), E (N+1)]. The Jacobian is constant (5N entries); the Hessian is diagonal in E_0..E_{N-1}.
class SpeedProfileNlp : public Ipopt::TNLP {
 public:
  /// Keeps a reference to `data`, which must outlive this object. `x0` (2N+1) is the starting point.
  SpeedProfileNlp(const Data& data, std::vector<double> x0);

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
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  /// Polled every IPOPT iteration: returning false stops the solve when a cancellation was requested.
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  /// Final iterate (2N+1) after finalize_solution; the starting point before.
  const std::vector<double>& solution() const { return x_; }

 private:
  const Data& dt_;
  LpMatrix jac_;             // the constant Jacobian, column-major (5N)
  std::vector<double> x_;    // (2N+1) starting point, then the final iterate
};

}  // namespace p1
}  // namespace tiltwing
