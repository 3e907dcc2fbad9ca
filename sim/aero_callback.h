// The paper's aerodynamics inside MuJoCo: an mjcb_passive callback that applies lift and drag at the
// site aero_centre through mj_applyFT into qfrc_passive (recomputed every evaluation, unlike the
// persistent xfrc_applied). MuJoCo 2.2.2 has no plugin API, so the callback is a process-wide global,
// installed and restored by one RAII guard; the context it reads is per thread, so simulations may run
// on several threads at once.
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

/// Sets this thread's aerodynamic context for its lifetime and restores the thread's previous one on
/// destruction; guards on one thread must be destroyed in reverse order of creation. mjcb_passive is
/// installed by the first live guard of the process (any thread) and the previous callback restored
/// by the last; a thread without a guard meanwhile gets that previous callback. Thread-safe.
class AeroCallbackGuard {
 public:
  explicit AeroCallbackGuard(const AeroContext* ctx);
  ~AeroCallbackGuard();
  AeroCallbackGuard(const AeroCallbackGuard&) = delete;
  AeroCallbackGuard& operator=(const AeroCallbackGuard&) = delete;

 private:
  const AeroContext* prev_ctx_;  // this thread's context before the guard
};

}  // namespace tiltwing
