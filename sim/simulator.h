// Replays a plan in MuJoCo: the planned T(t), M(t) as feedforward, a tracking controller on top,
// wind, the paper's aerodynamics in the passive callback, and a fixed-rate log (sim.csv).
#pragma once

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

#include "planner/aircraft_params.h"
#include "planner/plan.h"
#include "sim/aircraft_indices.h"
#include "sim/aircraft_loader.h"
#include "sim/controller_registry.h"
#include "sim/plan_consistency.h"
#include "sim/plan_reference.h"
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
  MetricSettings metrics;          // how the tracking metrics judge the flight (sim/tracking_metrics.h)
};

/// Everything a simulation produced.
struct SimResult {
  SimStatus status = SimStatus::Ok;
  std::string message;             // what went wrong and when, if status is not Ok
  SimLog log;
  TrackingMetrics metrics;
};

/// A plan with its tracking controller designed on the nominal model in still air: everything a
/// simulation of that plan needs that depends neither on the plant nor on the wind. Built once, then
/// shared read-only by any number of simulations, on any number of threads.
class TrackingDesign {
 public:
  /// Designs `c` for `plan` on `nominal` (copied with the step of `s`; not modified). Throws
  /// SimInputError for inconsistent settings and ModelError for a model without the expected
  /// elements; a design that fails is reported by status() and message().
  /// The controller is the one `registry` lists under c.type (SimInputError if none does).
  TrackingDesign(const mjModel* nominal, const AircraftParams& nominal_params, const Plan& plan,
                 const SimSettings& s, const ControllerSettings& c,
                 const ControllerRegistry& registry = controllerRegistry());
  TrackingDesign(const TrackingDesign&) = delete;
  TrackingDesign& operator=(const TrackingDesign&) = delete;

  /// Ok, or why the design failed (DesignFailed, MujocoWarning, MujocoError).
  SimStatus status() const { return status_; }
  const std::string& message() const { return message_; }
  const Plan& plan() const { return ref_.plan(); }
  const PlanReference& reference() const { return ref_; }
  const Controller& controller() const { return *controller_; }
  const SimSettings& settings() const { return s_; }
  const AircraftIndices& indices() const { return ix_; }
  double timestep() const { return dt_; }          // physics step [s]
  long stepsPerTick() const { return steps_per_tick_; }
  long stepsPerLog() const { return steps_per_log_; }
  long steps() const { return n_steps_; }          // physics steps of one run
  double designSeconds() const { return design_s_; }
  /// The plan's own residuals of (1)-(2), on the nominal parameters.
  const PlanConsistency& consistency() const { return consistency_; }

 private:
  PlanReference ref_;
  SimSettings s_;
  AircraftIndices ix_;
  double dt_ = 0;
  long steps_per_tick_ = 0, steps_per_log_ = 0, n_steps_ = 0;
  std::unique_ptr<Controller> controller_;  // refers to ref_
  SimStatus status_ = SimStatus::Ok;
  std::string message_;
  double design_s_ = 0;
  PlanConsistency consistency_;
};

/// A simulation workspace: one copy of the model (the plant, which a caller may perturb between runs,
/// e.g. with sim/model_perturbation.h) and one mjData, allocated once and reused by every run.
/// One per thread; runs on different Simulators may proceed concurrently.
class Simulator {
 public:
  /// Copies `nominal` with the physics step of `s`.
  Simulator(const mjModel* nominal, const SimSettings& s);
  /// The plant model the runs step.
  mjModel* plant() { return m_.get(); }
  const mjModel* plant() const { return m_.get(); }
  /// Flies `design` on the plant, whose aerodynamics are `plant_params`, in `wind`, into `out` (its
  /// log vectors keep their capacity). The controller's commands are clamped to the plant's actuator
  /// ranges too, which may be narrower than the nominal ones the controller knows. Throws
  /// SimInputError for inconsistent settings; everything that happens in flight is in out->status.
  void run(const TrackingDesign& design, const AircraftParams& plant_params, const WindSettings& wind,
           SimResult* out);

 private:
  UniqueMjModel m_;
  UniqueMjData d_;
};

/// Simulates `plan` on `model` (not modified; copied once): TrackingDesign, then one Simulator run.
/// Throws SimInputError for inconsistent settings and ModelError for a model without the expected
/// elements; everything that happens while simulating is reported in the status.
SimResult simulate(const mjModel* model, const AircraftParams& params, const Plan& plan, const SimSettings& s,
                   const WindSettings& wind, const ControllerSettings& c);

}  // namespace tiltwing
