// A plan as functions of time: the references and feedforward inputs the simulator replays.
#pragma once

#include <cstddef>
#include <vector>

#include "planner/plan.h"

namespace tiltwing {

/// Reference state and feedforward input at one instant (SI, angles in radians, altitude up).
struct ReferenceSample {
  double x = 0, alt = 0;        // position [m]
  double vx = 0, vz = 0;        // velocity V (cos gamma, sin gamma) [m/s]
  double v = 0, gamma = 0;      // speed [m/s], flight-path angle [rad]
  double iw = 0, iw_rate = 0;   // tiltwing angle [rad] and its rate [rad/s]
  double thrust = 0;            // T_ff [N]
  double torque = 0;            // M_ff [N m]
};

/// Interpolates a plan in time. States and thrust are linear between plan points; the torque is held
/// over each step, as in the planner's tilt dynamics (31), where M_k acts from s_k to s_{k+1}; the
/// tilt rate is the slope of i_w over each step, consistent with the linear i_w.
class PlanReference {
 public:
  explicit PlanReference(const Plan& plan);
  /// Reference at time t. Before the start the first values hold; from the end on the last state holds
  /// with the last thrust, zero torque and zero tilt rate.
  ReferenceSample at(double t) const;
  double startTime() const { return t_.front(); }
  double endTime() const { return t_.back(); }
  const Plan& plan() const { return plan_; }

 private:
  Plan plan_;
  std::vector<double> t_;         // (N+1) plan times [s]
  std::vector<double> iw_rate_;   // (N+1) slope of i_w over step k (the last repeats) [rad/s]
};

}  // namespace tiltwing
