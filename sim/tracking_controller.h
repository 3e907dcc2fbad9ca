// Tracking controllers that replay a plan: open_loop (feedforward only) and tvlqr (feedforward plus
// time-varying LQR feedback from mjd_transitionFD linearisations of the MuJoCo model along the plan).
// They run at their own rate with a zero-order hold, apart from the physics step.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/aircraft_indices.h"
#include "sim/plan_reference.h"

namespace tiltwing {

enum class ControllerType { OpenLoop, Tvlqr };

/// Scenario name of a controller type ("open_loop", "tvlqr").
const char* toString(ControllerType t);
/// Parses a controller name; false if unknown.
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

/// Controller settings (scenario section `controller`).
struct ControllerSettings {
  ControllerType type = ControllerType::Tvlqr;
  double rate_hz = 100;           // control rate; commands are held between ticks
  TrackingWeights weights;
  double fd_eps = 1e-6;           // finite-difference step of mjd_transitionFD (centred)
  int linearise_every = 5;        // linearise every this many ticks (20 Hz at 100 Hz); A, B are linear
                                  // in between: the plan changes over seconds, not ticks
  int terminal_iterations = 20000;  // Riccati iterations for the terminal cost (DARE at the plan's end)
};

/// One control command, after saturation at the actuator limits.
struct ControlCommand {
  double thrust = 0, torque = 0;        // applied T [N], M [N m]
  double thrust_ff = 0, torque_ff = 0;  // feedforward from the plan
  bool thrust_saturated = false, torque_saturated = false;
};

/// The controller of one simulation. Not copyable; allocates only in design().
class TrackingController {
 public:
  TrackingController(const ControllerSettings& s, const PlanReference& ref, const AircraftIndices& ix,
                     const mjModel* m);
  /// Prepares the controller up to time t_end. tvlqr linearises m (with the control period as its
  /// timestep) along the plan: the aerodynamic callback must be installed, in still air.
  /// Returns false (with a message) if the linearisation or the Riccati recursion is not finite.
  bool design(const mjModel* m, double t_end, std::string* message);
  /// Command at time t for the state in d (qpos, qvel).
  ControlCommand compute(double t, const mjData* d) const;
  /// Gain matrix K (2 x 2nv, row-major) at tick k, for tests.
  const double* gain(size_t k) const { return &gains_[k * kGainSize]; }
  size_t ticks() const { return ticks_; }
  double period() const { return 1.0 / s_.rate_hz; }
  const ControllerSettings& settings() const { return s_; }

  static constexpr int kNx = 8;                 // 2 nv: positions x, z, theta, i_w and their rates
  static constexpr int kGainSize = 2 * kNx;

 private:
  void referenceState(const ReferenceSample& r, double x[kNx]) const;
  ControllerSettings s_;
  const PlanReference& ref_;
  AircraftIndices ix_;
  double t0_ = 0;
  size_t ticks_ = 0;
  std::vector<double> gains_;                   // (ticks x 2 x kNx) row-major
  double lo_[2], hi_[2];                        // thrust and torque control ranges
};

}  // namespace tiltwing
