// The paper's aerodynamics inside MuJoCo: an mjcb_passive callback that applies lift and drag at the
// site aero_centre through mj_applyFT into qfrc_passive (recomputed every evaluation, unlike the
// persistent xfrc_applied). MuJoCo 2.2.2 has no plugin API, so the callback is a process-wide global,
// installed and restored by one RAII guard.
#pragma once

#include <mujoco/mujoco.h>

#include "planner/aircraft_params.h"
#include "sim/aerodynamics.h"
#include "sim/aircraft_indices.h"
#include "sim/wind.h"

namespace tiltwing {

/// Everything the callback reads. The wind is optional (null: still air).
struct AeroContext {
  AircraftParams params;
  AircraftIndices ids;
  const WindField* wind = nullptr;  // not owned
  double blend_speed = 0.05;        // see aeroForces() [m/s]
};

/// Air-relative state and force at the current mjData (positions and velocities computed), with the
/// thrust taken as the thrust actuator's clamped control. wind_out[2] receives the wind used [m/s].
AeroState evaluateAero(const mjModel* m, const mjData* d, const AeroContext& ctx, double wind_out[2]);

/// Installs the aerodynamic mjcb_passive for its lifetime; restores the previous callback (and
/// context) on destruction. Guards must be destroyed in reverse order of creation. Not thread-safe.
class AeroCallbackGuard {
 public:
  explicit AeroCallbackGuard(const AeroContext* ctx);
  ~AeroCallbackGuard();
  AeroCallbackGuard(const AeroCallbackGuard&) = delete;
  AeroCallbackGuard& operator=(const AeroCallbackGuard&) = delete;

 private:
  mjfGeneric prev_cb_;
  const AeroContext* prev_ctx_;
};

}  // namespace tiltwing
