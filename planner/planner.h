// Algorithm 1 of the paper: P1, the DC table, the initial guess, the sequential tube program P2-double-dagger
// with its inner and outer loops, and the reconstruction of thrust, speed and time (26)-(27).
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/aircraft_params.h"
#include "planner/dc_decomposition.h"
#include "planner/path.h"
#include "planner/plan.h"
#include "planner/refinement.h"
#include "planner/solve_status.h"
#include "planner/speed_profile.h"
#include "planner/tube_program.h"

namespace tiltwing {

/// Inconsistent planner input found before solving (exit code 2 at the command line).
class PlannerInputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Path mesh (scenario section `mesh`).
struct MeshSettings {
  long steps = 1000;               // N of the uniform mesh (ignored if step_m > 0)
  double step_m = 0;               // uniform step [m]; 0: length / steps
  bool graded = true;              // refine where the P1 speed is low (docs/paper-notes.md: low-speed stiffness)
  double grade_factor = 0.5;       // c in delta_k <= c m E_k / |f'_k| (docs/paper-notes.md: the stiffness of the gamma step)
  double grade_energy_factor = 0.05;  // c_E in delta_k <= c_E E_k / a_max: |Delta E / E| <= 2 c_E per step keeps
                                   // the O((Delta E / E)^2) error of (31) small (docs/paper-notes.md used 0.5)
  long max_points = 200000;        // guard against a runaway graded mesh
};

/// Loop limits and tolerances of Algorithm 1 (scenario section `planner`).
struct LoopSettings {
  int outer_max_iter = 1;          // P1 / outer gamma* <- gamma iterations (paper: 1)
  int inner_max_iter = 3;          // P2-double-dagger iterations per outer iteration (paper: 3)
  double eps_outer = 1 * M_PI / 180;    // epsilon of the outer test max|gamma* - gamma| [rad]
  double eps_tube = 1e-4 * M_PI / 180;  // inner loop stops when the tube width is below this [rad]
  bool fix_initial_trim = true;    // fix tau_0, tau_1 in P1 to the trim at alpha_0 (docs/paper-notes.md)
  bool update_energy = false;      // update E with (39) between P2 iterations (paper); off: keep P1s E (see docs)
  double lqr_q_iw = 1.0;           // initial-guess tilt tracker: weight on (i_w error / 1 deg)^2
  double lqr_q_rate = 1.0;         //   and on (tilt-rate error / 1 deg/s)^2, against (M / M_bar)^2
};

/// Everything the planner needs besides the aircraft, the path and the boundary conditions.
struct PlannerSettings {
  MeshSettings mesh;
  SpeedProfileSettings p1;
  DcSettings dc;
  TubeSettings tube;
  LoopSettings loop;
  RefineSettings refine;
};

/// One P2-double-dagger iteration as reported in summary.json.
struct IterationRecord {
  int outer = 0, inner = 0;
  double objective = 0;            // sum theta_k^2 delta_k / sqrt(E_k) [rad^2 s]
  double tube_width_max_deg = 0;   // max over k of the tight tube width [deg]
  double gamma_dev_max_deg = 0;    // max |gamma - gamma*| of the updated guess [deg]
  double time_s = 0;               // wall time of the solve [s]
  SolveStatus status = SolveStatus::NumericalError;
  int solver_iterations = 0;
};

/// The planner's result and diagnostics.
struct PlanResult {
  SolveStatus status = SolveStatus::NumericalError;
  std::string diagnosis;                 // binding constraint and step k when not solved
  Plan plan;
  SolveStatus p1_status = SolveStatus::NumericalError;
  double p1_objective = 0, p1_energy = 0, p1_time = 0;  // P1 cost, its energy and time terms
  std::string p1_solver;
  std::vector<IterationRecord> iterations;
  double time_p1 = 0, time_dc = 0, time_p2 = 0, time_total = 0;  // wall times [s]
  double alt_drop = 0, alt_gain = 0;     // max below / above the start altitude [m]
  double max_alpha_e = 0;                // [rad]
  double max_thrust = 0;                 // [N]
  double duration = 0;                   // t_f [s]
  int outer_iterations = 0;
  double final_tube_width = 0;           // [rad]
  double max_gamma_dev = 0;              // max |gamma - gamma*| [rad]
  double tube_excursion = 0;             // max distance of the exact-f gamma outside the tube [rad]
  size_t uniform_points = 0, mesh_points = 0;
  double min_step = 0;
  double worst_step_gain = 0;            // min over k of 1 - delta_k f'_k / (m E_k) at the trim (< -1: unstable)
  DcDecomposition::TableReport dc_report;
  // the stages: Algorithm 1, then the refinement when refine.enabled (the plan above is the last stage's)
  SolveStatus algorithm1_status = SolveStatus::NumericalError;
  std::string algorithm1_diagnosis;
  double algorithm1_alt_gain = 0, algorithm1_alt_drop = 0;  // Algorithm 1's plan [m]
  DynamicsResiduals algorithm1_residuals;  // (1)-(3) of Algorithm 1's plan
  bool refined = false;                    // the plan is the refinement's
  RefineResult refinement;                 // its outcome (its plan moved into `plan`)
  DynamicsResiduals residuals;             // (1)-(3) of the plan written
};

/// Progress sink: one line per stage and per iteration.
using PlanLog = std::function<void(const std::string&)>;

/// The refinement step: Algorithm 1's plan in `res` becomes the start of the full-dynamics refinement, whose
/// plan and status replace it when s.refine.enabled; records both stages' status and residuals either way.
void refineStep(const AircraftParams& p, const Path& path, const BoundaryConditions& bc, const PlannerSettings& s,
                PlanResult* res, const PlanLog& log = {});

/// Runs Algorithm 1. Throws PlannerInputError for inconsistent input; solver outcomes are in status.
PlanResult planTransition(const AircraftParams& p, const Path& path, const BoundaryConditions& bc,
                          const PlannerSettings& s, const PlanLog& log = {});

}  // namespace tiltwing
