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

/// Looks the elements up; throws ModelError naming `source` and the missing element.
AircraftIndices findAircraftIndices(const mjModel* m, const std::string& source);

/// Control range [lo, hi] of actuator `id` (infinite when the actuator is not ctrllimited).
void controlRange(const mjModel* m, int id, double* lo, double* hi);

}  // namespace tiltwing
