// Aircraft parameters used by the planner and the simulator (Table I of the paper).
// The single source of truth is the MJCF model; sim/aircraft_loader.h fills this struct from it.
#pragma once

#include <cmath>

namespace tiltwing {

/// Plain parameter set of the longitudinal tiltwing model. SI units, angles in radians,
/// except the aerodynamic slopes, which the paper gives per degree.
struct AircraftParams {
  double mass = 752.2;          // m [kg], total
  double gravity = 9.81;        // g [m/s^2]
  double wing_area = 8.93;      // S [m^2]
  double disk_area = 2.83;      // A [m^2], per propeller
  int prop_count = 4;           // n
  double wing_inertia = 1100;   // J_w [kg m^2], about the tilt hinge
  double rho = 1.225;           // air density [kg/m^3]
  double b0 = 0.43;             // lift: C_L = b1*alpha_e_deg + b0
  double b1 = 0.11;             // [1/deg]
  double a0 = 0.02;             // drag: C_D = a2*alpha_e_deg^2 + a1*alpha_e_deg + a0
  double a1 = 0.004;            // [1/deg]
  double a2 = 7.6e-5;           // [1/deg^2]
  double thrust_max = 8855;     // T_bar [N]
  double torque_min = -50;      // M_lo [N m]
  double torque_max = 50;       // M_hi [N m]
  double speed_max = 40;        // V_bar [m/s]
  double accel_min = -0.3 * 9.81;  // a_lo [m/s^2]
  double accel_max = 0.3 * 9.81;   // a_hi [m/s^2]
  double alpha_min = -M_PI / 2, alpha_max = M_PI / 2;  // [rad]
  double gamma_min = -M_PI / 2, gamma_max = M_PI / 2;  // [rad]
  double iw_min = 0, iw_max = 100 * M_PI / 180;        // [rad]

  /// lambda = a1/b1 (dimensionless: both per degree).
  double lambda() const { return a1 / b1; }
  /// S* = S/(A n).
  double s_star() const { return wing_area / (disk_area * prop_count); }
  /// kappa = S*(a0 - lambda b0), the wake term of the virtual input (18).
  double kappa() const { return s_star() * (a0 - lambda() * b0); }
  /// rho A n, the momentum-theory constant of the wake (10).
  double rho_a_n() const { return rho * disk_area * prop_count; }
  /// Maximum drive power P_bar = T_bar V_bar used to normalise the cost.
  double power_max() const { return thrust_max * speed_max; }
};

}  // namespace tiltwing
