// What a controller written in Python sees at a control tick: the aircraft's state (as the built-in
// controllers and the C plugins see it, never the wind) and the plan's reference at that time.
#pragma once

#include <mujoco/mujoco.h>
#include <pybind11/pybind11.h>

#include "sim/aircraft_indices.h"
#include "sim/plan_reference.h"

namespace tiltwing::python {

/// The aircraft's state at one tick, with its time.
struct Observation : MeasuredState {
  double t = 0;                          // time [s]
};

/// The state in d (qpos, qvel) at time t.
Observation observe(double t, const mjData* d, const AircraftIndices& ix);

/// {"t", "x", "alt", "vx", "vz", "V", "gamma", "theta", "iw", "theta_rate", "iw_rate"}; V and gamma
/// are the ground speed and its angle (the controller is not told the wind). Needs the GIL.
pybind11::dict stateDict(const Observation& o);

/// {"x", "alt", "vx", "vz", "V", "gamma", "iw", "iw_rate", "T", "M"}: the plan at that time. Needs the GIL.
pybind11::dict referenceDict(const ReferenceSample& r);

}  // namespace tiltwing::python
