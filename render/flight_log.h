// A simulated flight as render/ draws it: the columns of sim.csv, independent of the simulator.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace tiltwing {

/// Exact header of sim.csv.
extern const char* const kFlightLogCsvHeader;

/// Malformed sim.csv; the message names the file, the line and the column.
class FlightLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One row per logged time step (SI, angles in radians, altitude up).
struct FlightLog {
  std::vector<double> t, x, alt, v;            // time [s], position [m], altitude [m], airspeed [m/s]
  std::vector<double> gamma, theta, iw;        // flight-path, pitch and tiltwing angles [rad]
  std::vector<double> alpha, alpha_e;          // angle of attack, effective AoA [rad]
  std::vector<double> thrust, torque;          // applied T [N], tilt torque M [N m]
  std::vector<double> thrust_ff, torque_ff;    // feedforward parts from the plan [N], [N m]
  std::vector<double> wind_x, wind_z;          // wind [m/s]
  std::vector<double> x_ref, alt_ref, v_ref;   // reference position [m] and speed [m/s]
  std::vector<double> iw_ref;                  // reference tiltwing angle [rad]
  std::vector<double> gamma_lo, gamma_hi;      // tube bounds at this time [rad]

  size_t size() const { return t.size(); }
  /// Resizes every column to n rows of zeros.
  void resize(size_t n);
  /// Pointers to every column in header order (21 of them).
  std::vector<std::vector<double>*> columns();
};

/// One instant of a flight, linearly interpolated between rows.
struct FlightSample {
  double t = 0, x = 0, alt = 0, v = 0, gamma = 0, theta = 0, iw = 0, alpha = 0, alpha_e = 0;
  double thrust = 0, torque = 0, gamma_lo = 0, gamma_hi = 0;
};

/// The flight at time t (clamped to the log's time span); `hint` speeds sequential lookups.
FlightSample sampleFlight(const FlightLog& log, double t, size_t* hint = nullptr);

/// Parses and validates sim.csv text; `name` labels errors.
FlightLog parseFlightLogCsv(const std::string& text, const std::string& name);

/// Reads and validates a sim.csv file.
FlightLog readFlightLogCsv(const std::string& path);

/// Writes sim.csv atomically (degrees in the angle columns); used by tests and tools.
void writeFlightLogCsv(const FlightLog& log, const std::string& path);

}  // namespace tiltwing
