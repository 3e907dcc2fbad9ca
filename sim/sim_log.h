// sim.csv: the simulator's fixed-rate log, one row per sample.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace tiltwing {

/// Exact header of sim.csv.
extern const char* const kSimCsvHeader;

/// Malformed sim.csv; the message names the file, the line and the column.
class SimLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The log, one vector per column (SI, angles in radians here; sim.csv writes degrees).
/// V, gamma, alpha and alpha_e are relative to the air. The reference columns are the plan at the same
/// time; gamma_lo/gamma_hi are the planned tube at the aircraft's nearest point of the planned path.
struct SimLog {
  std::vector<double> t, x, alt, v, gamma, theta, iw, alpha, alpha_e;  // state [s, m, m, m/s, rad...]
  std::vector<double> thrust, torque, thrust_ff, torque_ff;           // applied and planned inputs [N, N m]
  std::vector<double> wind_x, wind_z;                                 // wind at the aero centre [m/s]
  std::vector<double> x_ref, alt_ref, v_ref, iw_ref;                  // time-indexed references
  std::vector<double> gamma_lo, gamma_hi;                             // tube at the nearest plan point [rad]

  size_t size() const { return t.size(); }
  /// Reserves every column for n rows.
  void reserve(size_t n);
  /// Resizes every column to n rows of zeros.
  void resize(size_t n);
  /// Pointers to every column in header order (21 of them).
  std::vector<std::vector<double>*> columns();
};

/// Writes sim.csv atomically (degrees in the angle columns).
void writeSimCsv(const SimLog& log, const std::string& path);

/// Parses and validates sim.csv text (angles back to radians); `name` labels errors. Throws SimLogError.
SimLog parseSimCsv(const std::string& text, const std::string& name);

/// Largest sim.csv read, in bytes: the simulator's 2 million rows at most, about 250 bytes each.
constexpr size_t kMaxSimCsvBytes = 512u << 20;

/// Reads and validates a sim.csv file (at most kMaxSimCsvBytes, a UTF-8 BOM skipped); throws SimLogError.
SimLog readSimCsv(const std::string& path);

}  // namespace tiltwing
