// Problem P1-dagger: the speed profile along the prescribed path (paper, Sec. III-B/C).
// With time weight w_t = 0 it is an LP (CLP or GLPK); with w_t > 0 a convex NLP (IPOPT, or the structured
// interior point of structured_ipm.h, which factorises the banded KKT system stage by stage).
#pragma once

#include <string>
#include <vector>

#include "planner/aircraft_params.h"
#include "planner/solve_status.h"

namespace tiltwing {

/// Settings of P1 (scenario section `p1`).
struct SpeedProfileSettings {
  double v_min = 0.5;           // E_k >= V_min^2 (docs/paper-notes.md: without it E reaches 0 and t is infinite) [m/s]
  double time_weight = 0.05;    // w_t: adds w_t * sum delta_k / sqrt(E_k) to the cost [1/s]
  double drag_device = 0.0;     // d: high-drag device, added to c(gamma*') [N/(m/s)^2]
  enum class Solver { Auto, Clp, Glpk, Ipopt, CuttingPlane, Structured };
  Solver solver = Solver::Auto; // Auto: CLP for w_t = 0, IPOPT otherwise
  int max_iter = 3000;          // iteration limit of IPOPT and of the structured interior point
  double tol = 1e-9;            // tolerance of IPOPT and of the structured interior point
  double start_jerk = 0;        // tilt-aware start (beyond the paper; 0 = off, the paper): the acceleration limit at s
                                // is what a constant-jerk ramp a_0 + j t from the initial trim acceleration a_0 has
                                // reached there (planner.cpp); P1 rides it while it binds [m/s^3]
};

/// Data of one P1 instance on a mesh of N steps.
struct SpeedProfileProblem {
  std::vector<double> delta;       // (N) step lengths [m]
  std::vector<double> gamma;       // (N) gamma*_k [rad]
  std::vector<double> gamma_rate;  // (N) gamma*'_k [rad/m]
  double e0 = 0.25, ef = 1600;     // E_0 = V0^2, E_N = Vf^2 [m^2/s^2]
  std::vector<int> fixed_tau_index;     // steps whose tau is fixed (initial trim, docs/paper-notes.md)
  std::vector<double> fixed_tau_value;  // their values [N]
  std::vector<double> accel_lo, accel_hi;  // (N or empty) per-step acceleration limits, tightening the aircraft's [m/s^2]
};

/// Solution of P1.
struct SpeedProfileResult {
  SolveStatus status = SolveStatus::NumericalError;
  std::vector<double> energy;   // (N+1) E_k = V_k^2
  std::vector<double> tau;      // (N)   virtual input tau_k [N]
  double objective = 0;         // sum tau_k delta_k / P_bar + w_t * time
  double energy_term = 0;       // sum tau_k delta_k / P_bar [s]
  double time = 0;              // sum delta_k / sqrt(E_k) [s]
  int iterations = 0;           // solver iterations (cutting_plane: LP rounds)
  std::string solver;           // name of the backend used
  std::string message;          // diagnosis when not solved
};

/// c_k = lambda m gamma*'_k + rho S (a0 - lambda b0)/2 + d, the coefficient of E in (17).
double energyCoefficient(const AircraftParams& p, double gamma_rate, double drag_device);
/// d_k = m g (sin gamma*_k + lambda cos gamma*_k), the gravity term of (17).
double gravityTerm(const AircraftParams& p, double gamma);

/// Solves P1 with the backend chosen in `settings`; the outcome is r.status, never an exception.
/// Throws std::invalid_argument only for malformed input (sizes, NaN/Inf, non-positive steps).
SpeedProfileResult solveSpeedProfile(const AircraftParams& p, const SpeedProfileProblem& prob,
                                     const SpeedProfileSettings& settings);

/// Checks the data for obvious infeasibility (e.g. V0 above V_bar); empty string if none found.
/// Also runs an exact O(N) reachability test, so a non-empty answer names the binding limit and step k.
std::string speedProfilePrecheck(const AircraftParams& p, const SpeedProfileProblem& prob,
                                 const SpeedProfileSettings& settings);

}  // namespace tiltwing
