// A simulated flight as render/ draws it: sim.csv's SimLog (sim/sim_log.h, its one reader and writer),
// sampled at any playback time.
#pragma once

#include <cstddef>

#include "sim/sim_log.h"

namespace tiltwing {

/// The flight render/ draws: sim.csv's columns (SI, angles in radians, altitude up).
using FlightLog = SimLog;

/// One instant of a flight, linearly interpolated between rows.
struct FlightSample {
  double t = 0, x = 0, alt = 0, v = 0, gamma = 0, theta = 0, iw = 0, alpha = 0, alpha_e = 0;
  double thrust = 0, torque = 0, gamma_lo = 0, gamma_hi = 0;
};

/// The flight at time t (clamped to the log's time span); `hint` speeds sequential lookups.
FlightSample sampleFlight(const FlightLog& log, double t, size_t* hint = nullptr);

}  // namespace tiltwing
