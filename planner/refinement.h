// The refinement stage (beyond the paper): the complete longitudinal model (1)-(4), with the tilt
// dynamics and the wake aerodynamics, solved as one nonlinear program by direct collocation, warm-started
// from Algorithm 1's plan. Algorithm 1 fixes the speed profile with gamma = gamma* and ignores the tilt
// torque limit, so its plans cannot always be flown; a refined plan obeys (1)-(3) to integration accuracy.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "planner/aircraft_params.h"
#include "planner/boundary_conditions.h"
#include "planner/path.h"
#include "planner/plan.h"
#include "planner/solve_status.h"

namespace tiltwing {

/// Settings of the refinement stage (scenario section `refine`). Margins keep authority for feedback.
struct RefineSettings {
  bool enabled = false;            // off: Algorithm 1's plan is the plan (the paper)
  double path_band_m = 5;          // |alt - alt_path(x)| <= band at every node [m]
  double path_weight = 1e-3;       // adds w * integral (alt - alt_path)^2 dt to the cost [1/(m^2 s)]
  double input_margin = 0.15;      // T <= (1 - margin) T_bar and M within (1 - margin) [M_lo, M_hi]
  double alpha_e_margin = 2 * M_PI / 180;  // |alpha_e| <= alpha_e,max - margin [rad]
  double gamma_max = 10 * M_PI / 180;      // |gamma| <= gamma_max [rad]; pi/2: no bound
  double torque_rate_weight = 1e-3;  // adds w * sum ((M_{k+1} - M_k) / M_bar)^2 (regularisation)
  double thrust_rate_weight = 1e-3;  // adds w * sum ((T_{k+1} - T_k) / T_bar)^2 (regularisation)
  bool final_trim = true;          // end on the path's slope with the wing at rest (tilt rate 0)
  bool structured = false;         // `solver: structured`: the block-tridiagonal interior point instead of
                                   // IPOPT (`ipopt`, the default and the cross-check)
  int max_iter = 1000;             // iteration limit per stage
  double max_cpu_s = 60;           // time limit per stage [s] (IPOPT: CPU, structured: wall clock): a
                                   // failing solve ends, never hangs
  double tol = 1e-8;               // tolerance (the structured solver's is IPOPT's, on the same scaling)
  int print_level = 0;             // solver output (0: none; structured: > 0 one line per iteration)
};

/// Limits the refined plan must respect (from the aircraft, the tube settings and the margins).
struct RefineLimits {
  double alpha_e_max = 15 * M_PI / 180;  // |alpha_e| bound before the margin [rad]
  double v_min = 0.5;                    // V >= v_min [m/s]
  double time_weight = 0.05;             // w_t of P1's cost [1/s]
};

/// Residuals of the equations of motion over a plan's steps (time-weighted RMS and maximum).
struct DynamicsResiduals {
  double accel_rms_g = 0, accel_max_g = 0;    // (1) in g
  double normal_rms_g = 0, normal_max_g = 0;  // (2), V dgamma/dt, in g
  double torque_rms = 0, torque_max = 0;      // (3) in units of M_bar
};

/// The refined plan with its cost terms and diagnostics.
struct RefineResult {
  SolveStatus status = SolveStatus::NumericalError;
  std::string diagnosis;             // the binding constraint and its location when not solved
  Plan plan;
  double objective = 0;              // energy + w_t t_f: the paper's cost, as P1 counts it
  double cost = 0;                   // what IPOPT minimised: objective + path term + regularisation
  double energy_term = 0;            // integral tau V dt / P_bar, as P1 counts energy [s]
  double duration = 0;               // t_f [s]
  double path_term = 0;              // w * integral (alt - alt_path)^2 dt
  double regularisation = 0;         // the input-rate terms
  double max_path_dev = 0;           // max |alt - alt_path(x)| [m]
  double max_alpha_e = 0;            // [rad]
  double max_thrust = 0, max_torque = 0;  // [N], [N m]
  double torque_saturation = 0;      // share of the flight time with |M| within 0.5% of its plan bound
  double time_s = 0;                 // wall time [s]
  int iterations = 0;                // IPOPT iterations over all stages
  int stages = 0;                    // continuation stages solved
  DynamicsResiduals residuals;
};

/// Refines `guess` (Algorithm 1's plan on its mesh) into a plan that obeys (1)-(4). The nodes keep the
/// guess's distribution in normalised time; the final time is free. Never throws for solver outcomes.
RefineResult refineTrajectory(const AircraftParams& p, const Path& path, const BoundaryConditions& bc,
                              const RefineLimits& lim, const RefineSettings& s, const Plan& guess);

/// Residuals of (1)-(3) of any plan, in its own discretisation: the trapezoidal rule for (1)-(2) with
/// thrust linear between points, and the torque held over each step for (3).
DynamicsResiduals dynamicsResiduals(const AircraftParams& p, const Plan& plan);

}  // namespace tiltwing
