// The wing's lift and drag as world-frame forces, from the air-relative state of the aircraft.
// Pure functions: the law itself is planner/aerodynamics.h (eqs 9-12); this adds the directions.
#pragma once

#include "planner/aircraft_params.h"

namespace tiltwing {

/// Air-relative condition of the wing and the resulting force. World frame: x forward, z up.
struct AeroState {
  double v = 0;               // air-relative speed V [m/s]
  double gamma = 0;           // direction of the lift/drag reference (the air-relative flight-path angle) [rad]
  double alpha = 0;           // angle of attack alpha = i_w + theta - gamma, in (-pi, pi] [rad]
  double alpha_e = 0;         // effective angle of attack (9) [rad]
  double ve = 0;              // effective velocity (10) [m/s]
  double lift = 0;            // L (12) [N]
  double drag = 0;            // D (11), full quadratic law [N]
  double force[2] = {0, 0};   // lift + drag in the world frame (x, z) [N]
};

/// Lift and drag for air speed v [m/s], flight-path angle gamma [rad], angle of attack alpha [rad] and
/// thrust [N]: L along (-sin gamma, cos gamma), perpendicular to the air-relative velocity, D along
/// -(cos gamma, sin gamma), opposite to it.
AeroState liftDragWorld(const AircraftParams& p, double v, double gamma, double alpha, double thrust);

/// Lift and drag from the aircraft's velocity relative to the air, v_air[2] (x, z) [m/s], the angle of
/// the propeller axis from horizontal, chord_angle = theta + i_w [rad], and the thrust [N].
/// The law is singular at V = 0 (the lift direction follows the velocity), so below blend_speed [m/s]
/// the reference direction is blended linearly in angle towards the propeller axis, the direction of the
/// wake the wing sits in; at or above blend_speed this is exactly liftDragWorld.
AeroState aeroForces(const AircraftParams& p, const double v_air[2], double chord_angle, double thrust,
                     double blend_speed);

/// aeroForces with the propeller axis given as the unit vector axis[2] = (cos, sin) of chord_angle;
/// the callback's form, which avoids recomputing trigonometric functions.
AeroState aeroForcesAxis(const AircraftParams& p, const double v_air[2], const double axis[2], double thrust,
                         double blend_speed);

/// Angle wrapped to (-pi, pi].
double wrapAngle(double a);

}  // namespace tiltwing
