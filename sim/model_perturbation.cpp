#include "sim/model_perturbation.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sim/aircraft_loader.h"

namespace tiltwing {

bool ModelPerturbation::nominal() const {
  return mass == 1 && wing_inertia == 1 && lift == 1 && drag == 1 && thrust_limit == 1;
}

void validatePerturbation(const ModelPerturbation& p) {
  const struct {
    const char* name;
    double v;
  } factors[] = {{"mass", p.mass}, {"wing_inertia", p.wing_inertia}, {"lift", p.lift}, {"drag", p.drag},
                 {"thrust_limit", p.thrust_limit}};
  for (const auto& f : factors) {
    if (!std::isfinite(f.v) || !(f.v > 0)) {
      throw std::invalid_argument(std::string("model perturbation: the ") + f.name + " factor must be positive, got " +
                                  std::to_string(f.v));
    }
  }
}

AircraftParams perturbParams(const AircraftParams& nominal, const ModelPerturbation& p) {
  validatePerturbation(p);
  AircraftParams a = nominal;
  a.mass *= p.mass;
  a.wing_inertia *= p.wing_inertia;
  a.b0 *= p.lift;
  a.b1 *= p.lift;
  a.a0 *= p.drag;
  a.a1 *= p.drag;
  a.a2 *= p.drag;
  a.thrust_max *= p.thrust_limit;
  return a;
}

void applyPerturbation(const mjModel* nominal, const ModelPerturbation& p, mjModel* plant) {
  validatePerturbation(p);
  if (plant->nbody != nominal->nbody || plant->nu != nominal->nu) {
    throw std::invalid_argument("applyPerturbation: the plant is not a copy of the nominal model");
  }
  const int wing = requireId(nominal, mjOBJ_BODY, "wing", "model");
  const int thrust = requireId(nominal, mjOBJ_ACTUATOR, "thrust", "model");
  // body 0 is the world; the slide joints carry the sum of the others' masses
  for (int b = 1; b < nominal->nbody; ++b) plant->body_mass[b] = nominal->body_mass[b] * p.mass;
  // subtree masses are compile-time sums that MuJoCo keeps in the model
  for (int b = 0; b < nominal->nbody; ++b) plant->body_subtreemass[b] = nominal->body_subtreemass[b] * p.mass;
  // the wing's centre of mass is on the hinge, so J_w = a' R diag(I) R' a is linear in its principal
  // inertias: scaling all three scales J_w exactly and keeps the triangle inequality
  for (int k = 0; k < 3; ++k) plant->body_inertia[3 * wing + k] = nominal->body_inertia[3 * wing + k] * p.wing_inertia;
  plant->actuator_ctrlrange[2 * thrust] = nominal->actuator_ctrlrange[2 * thrust];
  plant->actuator_ctrlrange[2 * thrust + 1] = nominal->actuator_ctrlrange[2 * thrust + 1] * p.thrust_limit;
}

std::string describePerturbation(const ModelPerturbation& p) {
  std::string out;
  auto add = [&](const char* name, double v) {
    if (v == 1) return;
    char buf[48];
    std::snprintf(buf, sizeof(buf), "%s%s x%.4g", out.empty() ? "" : ", ", name, v);
    out += buf;
  };
  add("mass", p.mass);
  add("J_w", p.wing_inertia);
  add("C_L", p.lift);
  add("C_D", p.drag);
  add("T_bar", p.thrust_limit);
  return out.empty() ? "nominal" : out;
}

}  // namespace tiltwing
