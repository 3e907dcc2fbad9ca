// Problem P2-double-dagger: the robust tube program (36)-(38) for the tiltwing angle and torque,
// solved with IPOPT using its exact sparse Jacobian and Hessian.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planner/aircraft_params.h"
#include "planner/dc_decomposition.h"
#include "planner/solve_status.h"

namespace tiltwing {

/// Solver of P2-double-dagger: IPOPT (general sparse, MUMPS) or the structured interior-point method
/// (block-tridiagonal KKT factorisation, planner/structured_ipm.h). Both solve the same TubeNlp.
enum class TubeSolver { Ipopt, Structured };

/// Settings of P2-double-dagger (scenario section `tube`).
struct TubeSettings {
  TubeSolver solver = TubeSolver::Ipopt;  // `tube.solver: ipopt | structured`
  double alpha_e_max = 15 * M_PI / 180;  // |alpha_e| <= alpha_e,max, imposed as per-step alpha bounds [rad]
  bool thrust_limit = true;              // T(tau, alpha) <= T_bar at the tube vertices (docs/paper-notes.md, 'Thrust limit in P2')
  double refit_half_width = 5 * M_PI / 180;  // window of the quadratic refits of g_k, h_k [rad]
  int max_iter = 300;                    // solver iterations per solve
  double structured_tol = 1e-6;          // the structured solver's dual and complementarity tolerance (same
                                         // scaling as tol). Against IPOPT at 1e-10 on paper_forward (N = 1000,
                                         // its first three inner programs): i_w within 3.4e-3 deg, objective 2e-8,
                                         // closer than IPOPT at 1e-6 (0.022 deg) or at its default 1e-4 (0.097 deg)
  double tol = 1e-4;                     // IPOPT's overall (optimality) tolerance on the scaled problem, where 1 is a
                                         // 1-degree deviation along the whole path; feasibility is held to 1e-10 rad
                                         // apart. Tubes, climbs and excursions agree with 1e-9 to the digits reported,
                                         // in 28 instead of 79 IPOPT iterations on paper_forward
  bool exact_tilt_step = false;          // integrate (16) exactly over a step instead of (31)'s expansion
                                         // (beyond the paper; see tiltRateDecay)
  bool warm_start = true;                // start each inner P2 iteration from the previous primal-dual point
  bool has_iw_final = false;             // impose i_w(s_f) = iw_final
  double iw_final = 0;                   // [rad]
  int print_level = 0;                   // IPOPT's own output (0: silent); structured: > 0 one line per iteration
};

/// One instance of P2-double-dagger around a guess.
struct TubeProblem {
  std::vector<double> delta;          // (N) steps [m]
  std::vector<double> energy;         // (N+1) E_k [m^2/s^2]
  std::vector<double> tau;            // (N) P1 virtual input [N]
  std::vector<double> gamma_ref;      // (N) gamma*_k [rad]
  std::vector<double> alpha_lo, alpha_hi;  // (N) per-step alpha bounds [rad]
  std::vector<Quadratic> g, h;        // (N) quadratic refits of the DC pair around alpha°_k
  std::vector<double> gamma_guess;    // (N+1) gamma°_k: linearised gravity of (37), and the start [rad]
  std::vector<double> iw_guess, zeta_guess;  // (N+1) the guess's tilt state, IPOPT's starting point
  std::vector<double> torque_guess;   // (N) the guess's torque [N m]
  double iw0 = 0, zeta0 = 0, gamma0 = 0;   // initial state
};

struct StructuredTubeSetUp;  // the structured solver set up for one program's structure (tube_program.cpp)

/// Primal-dual point of the previous solve, and the structured solver's set-up, which the next solve reuses
/// while the program's structure (mesh, rows, bounds' kinds) is unchanged. One chain of solves: a copy
/// shares the set-up, so copies must not solve concurrently.
struct TubeWarmStart {
  std::vector<double> x, z_lower, z_upper, lambda;
  std::shared_ptr<StructuredTubeSetUp> structured;
  bool valid() const { return !x.empty(); }
};

/// Solution of one P2-double-dagger solve.
struct TubeSolution {
  SolveStatus status = SolveStatus::NumericalError;
  std::vector<double> gamma_lo, gamma_hi;  // (N+1) tube bounds as solved [rad]
  std::vector<double> iw, zeta;            // (N+1) tiltwing angle [rad] and its path rate [rad/m]
  std::vector<double> torque;              // (N) [N m]
  double objective = 0;                    // sum theta_k^2 delta_k / sqrt(E_k) [rad^2 s]
  int iterations = 0;
  std::string message;                     // diagnosis when not solved: binding constraint and step
};

/// Solves P2-double-dagger; `warm` (optional) is used as a starting point if valid and refreshed on return.
TubeSolution solveTubeProgram(const AircraftParams& p, const TubeProblem& prob, const TubeSettings& s,
                              TubeWarmStart* warm = nullptr);

/// Tight tube for given inputs: (36)-(37) propagated with equality from gamma_0 (docs/paper-notes.md, 'Tube reporting').
void tightTube(const AircraftParams& p, const TubeProblem& prob, const std::vector<double>& iw,
               std::vector<double>* gamma_lo, std::vector<double>* gamma_hi);

}  // namespace tiltwing
