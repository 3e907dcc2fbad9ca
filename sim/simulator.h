// Replays a plan in MuJoCo: the planned T(t), M(t) as feedforward, a tracking controller on top,
// wind, the paper's aerodynamics in the passive callback, and a fixed-rate log (sim.csv).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

#include "planner/aircraft_params.h"
#include "planner/plan.h"
#include "sim/sim_log.h"
#include "sim/tracking_controller.h"
#include "sim/tracking_metrics.h"
#include "sim/wind.h"

namespace tiltwing {

/// Inconsistent simulator settings (e.g. a log period that is not a multiple of the step).
class SimInputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Outcome of a simulation, apart from errors in its input.
enum class SimStatus {
  Ok,             // ran to the end
  Diverged,       // non-finite state, or beyond the divergence guards
  MujocoWarning,  // MuJoCo reported a warning (e.g. bad qacc): the run is not trustworthy
  MujocoError,    // MuJoCo raised a fatal error
  DesignFailed,   // the controller could not be designed (non-finite linearisation or Riccati)
};

/// Lower-case name used in logs and summary.json.
const char* toString(SimStatus s);

/// Simulator settings (scenario section `sim`).
struct SimSettings {
  double log_hz = 100;             // sim.csv rate; its period must be a multiple of the physics step
  double timestep_s = 0;           // physics step [s]; 0: the model's <option timestep> (2 ms, RK4)
  double extra_time_s = 0;         // simulate this long past the plan's end (last thrust, wing held);
                                   // the run ends on the first log tick at or after that time
  double blend_speed_mps = 0.05;   // low-speed regularisation of the lift direction (sim/aerodynamics.h)
  double max_airspeed_mps = 200;   // divergence guard on the air-relative speed
  double max_deviation_m = 5000;   // divergence guard on the distance from the reference position
  double initial_tilt_rate = NAN;  // d i_w/dt at the start [rad/s]; NaN: the slope of the plan's first
                                   // step (exactly Omega_0 in the planner's scheme (30)-(31))
};

/// Everything a simulation produced.
struct SimResult {
  SimStatus status = SimStatus::Ok;
  std::string message;             // what went wrong and when, if status is not Ok
  SimLog log;
  TrackingMetrics metrics;
};

/// Simulates `plan` on `model` (not modified; copied once). Throws SimInputError for inconsistent
/// settings and ModelError for a model without the expected elements; everything that happens while
/// simulating is reported in the status. Installs and restores MuJoCo's hooks and mjcb_passive.
SimResult simulate(const mjModel* model, const AircraftParams& params, const Plan& plan, const SimSettings& s,
                   const WindSettings& wind, const ControllerSettings& c);

}  // namespace tiltwing
