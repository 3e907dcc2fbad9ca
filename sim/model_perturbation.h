// Model error for robustness studies: factors on the aircraft's mass, wing inertia, aerodynamic
// coefficients and thrust limit, applied to the simulated plant only (the plan and the controller's
// design stay nominal, which is what a robustness test asks).
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "planner/aircraft_params.h"

namespace tiltwing {

/// Multiplicative factors on the nominal aircraft; 1 everywhere is the nominal model.
struct ModelPerturbation {
  double mass = 1;          // every body's mass (the point-mass m of (1)-(2)); inertias unchanged
  double wing_inertia = 1;  // the wing body's inertia, hence J_w about the tilt hinge (3)
  double lift = 1;          // C_L = b1 alpha_e + b0: both b0 and b1
  double drag = 1;          // C_D = a2 alpha_e^2 + a1 alpha_e + a0: a0, a1 and a2
  double thrust_limit = 1;  // upper control range of the thrust actuator (T_bar)

  /// True when every factor is exactly 1.
  bool nominal() const;
};

/// Throws std::invalid_argument naming the factor if one is not finite and positive.
void validatePerturbation(const ModelPerturbation& p);

/// The aerodynamic parameters the plant's callback uses: `nominal` with C_L and C_D scaled, and the
/// mass, J_w and T_bar entries scaled as in the perturbed model (so readAircraftParams of the
/// perturbed mjModel agrees with it).
AircraftParams perturbParams(const AircraftParams& nominal, const ModelPerturbation& p);

/// Writes the perturbed plant into `plant`, which must be a copy of `nominal` (same sizes): body
/// masses, the wing's inertia and the thrust actuator's upper ctrlrange are set from the nominal
/// values times the factors, so applying a second perturbation never compounds the first. Only
/// those fields are touched (the timestep of a Simulator's copy is kept). Throws ModelError if the
/// model lacks the wing body or the thrust actuator, std::invalid_argument for a bad factor.
void applyPerturbation(const mjModel* nominal, const ModelPerturbation& p, mjModel* plant);

/// "mass x1.05, J_w x0.97, ..." naming the factors that differ from 1, or "nominal".
std::string describePerturbation(const ModelPerturbation& p);

}  // namespace tiltwing
