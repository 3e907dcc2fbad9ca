// How far a flight's flight-path angle left the planned gamma tube. The planner's tubes are about
// 1e-5 deg wide, so "inside the tube" is near impossible for a real flight; the distance outside
// it says how far the flight strayed, and lets a study count flights within a tolerance band.
#pragma once

#include <vector>

#include "sim/sim_log.h"

namespace tiltwing {

/// Largest distance outside [gamma_lo, gamma_hi] over a log's rows (0 when always inside) [deg].
/// Rows whose planned speed is below a floor are left out: near hover a flight-path angle is
/// not defined (a 1 m/s gust turns the air-relative gamma of a 0.5 m/s flight by 60 deg).
struct TubeExcursion {
  double max_air_deg = 0;     // the logged, air-relative gamma (the angle the tube's aerodynamics use)
  double max_ground_deg = 0;  // the flight-path angle over the ground, from the logged positions
};

/// Excursions of a log whose gamma_lo/gamma_hi columns are filled (fillTubeColumns), over the rows
/// with v_ref >= min_ref_speed [m/s].
TubeExcursion tubeExcursion(const SimLog& log, double min_ref_speed);

/// Flight-path angle over the ground at each row, atan2 of the position differences (central inside,
/// one-sided at the ends) [rad]; empty for fewer than 2 rows.
std::vector<double> groundFlightPathAngle(const SimLog& log);

}  // namespace tiltwing
