// Indices of the model elements the simulator drives, looked up once by name.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

namespace tiltwing {

/// Element indices of models/vahana.xml (and of any model with the same names).
struct AircraftIndices {
  int body_wing = -1;                 // body the aerodynamic force is applied to
  int site_aero = -1;                 // aero_centre: point of application of lift and drag
  int site_thrust = -1;               // thrust_site: its z axis is the propeller axis
  int act_thrust = -1, act_tilt = -1, act_pitch = -1;   // actuators thrust, tilt_torque, pitch_hold
  int qpos_x = -1, qpos_z = -1, qpos_pitch = -1, qpos_tilt = -1;  // qpos addresses of the joints
  int dof_x = -1, dof_z = -1, dof_pitch = -1, dof_tilt = -1;      // dof (qvel) addresses
};

/// The measured state a controller sees (SI, angles in radians, x forward, altitude up), never the wind.
struct MeasuredState {
  double x = 0, alt = 0;                 // position [m]
  double vx = 0, vz = 0;                 // velocity over the ground [m/s]
  double theta = 0, iw = 0;              // pitch and tiltwing angles [rad]
  double theta_rate = 0, iw_rate = 0;    // their rates [rad/s]
};

/// The state in d (qpos, qvel), read through the indices: the one place that maps joints to state.
inline MeasuredState measuredState(const mjData* d, const AircraftIndices& ix) {
  MeasuredState s;
  s.x = d->qpos[ix.qpos_x];
  s.alt = d->qpos[ix.qpos_z];
  s.theta = d->qpos[ix.qpos_pitch];
  s.iw = d->qpos[ix.qpos_tilt];
  s.vx = d->qvel[ix.dof_x];
  s.vz = d->qvel[ix.dof_z];
  s.theta_rate = d->qvel[ix.dof_pitch];
  s.iw_rate = d->qvel[ix.dof_tilt];
  return s;
}

/// Looks the elements up; throws ModelError naming `source` and the missing element.
AircraftIndices findAircraftIndices(const mjModel* m, const std::string& source);

/// Control range [lo, hi] of actuator `id` (infinite when the actuator is not ctrllimited).
void controlRange(const mjModel* m, int id, double* lo, double* hi);

}  // namespace tiltwing
