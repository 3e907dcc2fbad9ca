// The physical check (logged motion against the equations of motion), shared by the sim tests: finite differences of a sim.csv log
// against the paper's equations of motion (1)-(3) applied to the logged states and inputs, with the
// independent reference of tests/sim/paper_reference.h.
#pragma once

#include <cstddef>

#include "sim/sim_log.h"

namespace tiltwing {
namespace ref {

struct Residuals {
  double vdot_rms_g = 0;      // (1): RMS of the dV/dt residual / g (air-relative, calm air only)
  double normal_rms_g = 0;    // (2): RMS of the V dgamma/dt residual / g (calm air only)
  double accel_rms_g = 0;     // (1)-(2) in the world frame: RMS |a_fd - F/m| / g (any wind)
  double iw_rms = 0;          // (3): RMS of the i_w'' residual / (M_bar / J_w), off the tilt stops
  size_t rows = 0;
  size_t rows_at_stop = 0;    // rows within 0.5 deg of the tilt joint's stops (0, 100 deg), where the
                              // stop's constraint force acts and (3) does not hold
};

/// Residuals of a log with inputs held over each row interval; `calm` adds the polar form (1)-(2).
Residuals physicsResiduals(const SimLog& log, bool calm);

/// One line with the residuals, for the test output.
void printResiduals(const char* name, const Residuals& r);

}  // namespace ref
}  // namespace tiltwing
