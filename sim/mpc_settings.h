// Settings of the receding-horizon controller `mpc` (scenario section `controller.mpc`;
// sim/mpc_controller.cpp, docs/architecture.md).
#pragma once

namespace tiltwing {

/// The horizon problem's solver: the planner's structured interior-point method, or the MPC's own
/// Riccati interior-point method (sim/lq_horizon.h), kept as the second, independent solver.
enum class MpcSolver { Structured, Riccati };

/// MPC settings. The tracking cost is ControllerSettings::weights (as tvlqr's); these add the horizon,
/// the input-rate cost, the limits and the solver's budget.
struct MpcSettings {
  double horizon_s = 1.5;          // prediction horizon; the tvlqr cost-to-go prices what lies beyond
  double update_hz = 20;           // re-solve rate; its period must be a whole number of control ticks.
                                   // The correction is held between updates (and is the QP's input step)
  double thrust_rate_Nps = 20000;  // Bryson maxima of the correction's rate of change: the input-rate
  double torque_rate_Nmps = 1000;  // cost (u_k - u_{k-1})' S (u_k - u_{k-1}) / dt^2 per update
  double alpha_e_max_deg = 15;     // |alpha_e| bound, linearised about the plan (tube.alpha_e_max_deg)
  double speed_margin_mps = 2;     // V <= V_bar + this (the forward plan ends at V_bar itself)
  double soft_weight = 1000;       // alpha_e and V are soft: quadratic cost per (deg or m/s)^2 of violation
  double soft_linear = 100;        // and linear cost per deg or m/s (exact penalty), so the QP stays feasible
  MpcSolver solver = MpcSolver::Structured;  // `structured` or `riccati`
  int max_iter = 30;               // interior-point iterations per update; 0 forces the fallback (tests)
  double time_budget_ms = 25;      // wall-clock budget of one solve; over it the fallback applies.
                                   // 0: none (runs then do not depend on the machine's load)
  bool warm_start = true;          // start from the previous solution shifted by one update
  bool prestabilised = true;       // optimise a held correction v on top of tvlqr's feedback at every
                                   // tick, u = u_ref - K e + v: with the limits inactive v = 0 and the
                                   // mpc flies tvlqr itself (docs/architecture.md)
  bool ancillary_feedback = false; // held form only (prestabilised takes precedence; the scenario reader
                                   // rejects both): between updates add tvlqr's gain on the error from the horizon's
                                   // prediction. Off: on forward_gust it gains 0.07 m but loses 0.5-1 mm
                                   // of calm-air tracking on backward.yaml (docs/evaluation.md)
};

}  // namespace tiltwing
