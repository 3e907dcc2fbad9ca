// The tracking-controller interface and its settings: a controller replays a plan at its own rate,
// with a zero-order hold, apart from the physics step. The controllers themselves (open_loop,
// tvlqr, ...) each live in their own file and are listed in sim/controller_registry.h.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "planner/aircraft_params.h"

#include "sim/aircraft_indices.h"
#include "sim/mpc_settings.h"
#include "sim/plan_reference.h"

namespace tiltwing {

struct TrackingMetrics;

/// A controller kind: its name in the scenario's `controller.type` and in the registry
/// (sim/controller_registry.h).
struct ControllerType {
  std::string name = "tvlqr";
  bool operator==(const ControllerType& o) const { return name == o.name; }
  bool operator!=(const ControllerType& o) const { return name != o.name; }
};

/// Scenario name of a controller type.
const char* toString(const ControllerType& t);
/// Parses a controller name against the registry; false if no controller has it.
bool parseControllerType(const std::string& name, ControllerType* out);

/// LQR weights by Bryson's rule: each entry is the largest acceptable size of its term, so the cost
/// weight is 1 / value^2. Position and velocity errors are taken in the reference path frame.
/// along/cross/speed were re-balanced on forward.yaml, whose plan asks for more speed than its thrust
/// gives: (5, 0.5, 0.5) kept altitude within 1.05 m but lost 1.93 m/s; these give 1.72 m, 1.53 m/s.
struct TrackingWeights {
  double along_m = 20;            // along-path position error (the time schedule)
  double cross_m = 1;             // cross-track position error (altitude on a level path)
  double speed_mps = 0.25;        // speed error, V - V_ref
  double normal_speed_mps = 0.5;  // flight-path angle error as a normal velocity, V (gamma - gamma_ref)
  double iw_deg = 2;              // tiltwing angle error
  double iw_rate_dps = 2;         // tilt-rate error
  double theta_deg = 5;           // pitch error; the pitch-hold loop owns theta, T and M barely affect it
  double theta_rate_dps = 20;     // pitch-rate error
  double thrust_N = 500;          // thrust correction
  double torque_Nm = 25;          // tilt-torque correction
};

/// One entry of a plugin's `controller.settings` (include/tiltwing/controller.h).
struct PluginSetting {
  std::string key;
  std::string text;        // the value as written
  bool is_number = false;  // a decimal number: `number` holds it
  double number = 0;
};

/// Controller settings (scenario section `controller`).
struct ControllerSettings {
  ControllerType type;            // the registry name; tvlqr by default
  double rate_hz = 100;           // control rate; commands are held between ticks
  TrackingWeights weights;
  double fd_eps = 1e-6;           // finite-difference step of mjd_transitionFD (centred)
  int linearise_every = 5;        // linearise every this many ticks (20 Hz at 100 Hz); A, B are linear
                                  // in between: the plan changes over seconds, not ticks
  int terminal_iterations = 20000;  // Riccati iterations for the terminal cost (DARE at the plan's end)
  MpcSettings mpc;                // mpc: horizon, rates, limits and solver budget (sim/mpc_settings.h)
  std::string library;            // plugin: the shared library; a scenario's relative path is resolved
                                  // against its folder when read; empty for the built-in controllers
  std::vector<PluginSetting> plugin_settings;  // plugin: its own settings, in the YAML's order
};

/// One control command, after saturation at the actuator limits.
struct ControlCommand {
  double thrust = 0, torque = 0;        // applied T [N], M [N m]
  double thrust_ff = 0, torque_ff = 0;  // feedforward from the plan
  bool thrust_saturated = false, torque_saturated = false;
};

/// What a controller is made with: its settings, the plan it tracks and the aircraft's actuators.
struct ControllerContext {
  const ControllerSettings& settings;
  const PlanReference& ref;   // outlives the controller
  const AircraftIndices& ix;
  const mjModel* model;       // the nominal model: actuator limits; not kept
  const AircraftParams* params = nullptr;  // the nominal aircraft (mass, limits); not kept
};

/// The inputs a controller asks for, before saturation.
struct ControlInputs {
  double thrust = 0, torque = 0;  // T [N], M [N m]
};

/// The state one simulation keeps of a controller that has any (a plugin's handle): made when the
/// flight starts, used by that flight's thread only, destroyed when it ends. The Controller itself is
/// shared read-only by all the flights of a batch.
class ControllerFlight {
 public:
  virtual ~ControllerFlight() = default;
  /// The inputs at time t for the state in d.
  virtual ControlInputs compute(double t, const mjData* d) = 0;
  /// Adds this flight's own figures (the mpc's solve times) to the run's metrics; none by default.
  virtual void addMetrics(TrackingMetrics* /*m*/) const {}
};

/// The interface of a tracking controller: designed once on the plan, then asked for (T, M) at its
/// control rate; the simulator holds each command until the next tick. Not copyable.
class Controller {
 public:
  explicit Controller(const ControllerContext& c);
  virtual ~Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// Prepares the controller up to time t_end on the nominal model m (aerodynamic callback installed,
  /// still air). Returns false, with a message, if the design fails.
  virtual bool design(const mjModel* m, double t_end, std::string* message) = 0;
  /// The inputs at time t for the state in d (qpos, qvel).
  virtual ControlInputs compute(double t, const mjData* d) const = 0;

  /// A flight's own state, for controllers that keep one; nullptr (the default): compute() serves.
  virtual std::unique_ptr<ControllerFlight> startFlight() const { return nullptr; }

  /// compute() (or flight->compute() if given) with the plan's feedforward recorded and the actuator
  /// limits applied.
  ControlCommand command(double t, const mjData* d, ControllerFlight* flight = nullptr) const;
  double period() const { return 1.0 / s_.rate_hz; }
  const ControllerSettings& settings() const { return s_; }
  const PlanReference& reference() const { return ref_; }
  const AircraftIndices& indices() const { return ix_; }
  double thrustMin() const { return lo_[0]; }
  double thrustMax() const { return hi_[0]; }
  double torqueMin() const { return lo_[1]; }
  double torqueMax() const { return hi_[1]; }

 protected:
  ControllerSettings s_;
  const PlanReference& ref_;
  AircraftIndices ix_;
  double lo_[2], hi_[2];  // thrust and torque control ranges
};

}  // namespace tiltwing
