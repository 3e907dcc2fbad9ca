#include "render/flight_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "planner/atomic_file.h"

namespace tiltwing {

const char* const kFlightLogCsvHeader =
    "t_s,x_m,alt_m,V_mps,gamma_deg,theta_deg,iw_deg,alpha_deg,alpha_e_deg,T_N,M_Nm,T_ff_N,M_ff_Nm,"
    "wind_x_mps,wind_z_mps,x_ref_m,alt_ref_m,V_ref_mps,iw_ref_deg,gamma_lo_deg,gamma_hi_deg";

namespace {

constexpr int kCols = 21;
constexpr double kDeg = 180.0 / M_PI;
const char* const kNames[kCols] = {"t_s", "x_m", "alt_m", "V_mps", "gamma_deg", "theta_deg", "iw_deg",
                                   "alpha_deg", "alpha_e_deg", "T_N", "M_Nm", "T_ff_N", "M_ff_Nm",
                                   "wind_x_mps", "wind_z_mps", "x_ref_m", "alt_ref_m", "V_ref_mps",
                                   "iw_ref_deg", "gamma_lo_deg", "gamma_hi_deg"};
// the columns whose header ends in _deg are stored in degrees
bool isAngle(int c) {
  const std::string n = kNames[c];
  return n.size() > 4 && n.compare(n.size() - 4, 4, "_deg") == 0;
}

double lerp(const std::vector<double>& c, size_t i, double f) { return c[i] + f * (c[i + 1] - c[i]); }

}  // namespace

void FlightLog::resize(size_t n) {
  for (auto* c : columns()) c->assign(n, 0.0);
}

std::vector<std::vector<double>*> FlightLog::columns() {
  return {&t,        &x,        &alt,    &v,      &gamma,  &theta,  &iw,     &alpha,    &alpha_e,  &thrust,  &torque,
          &thrust_ff, &torque_ff, &wind_x, &wind_z, &x_ref, &alt_ref, &v_ref, &iw_ref, &gamma_lo, &gamma_hi};
}

FlightSample sampleFlight(const FlightLog& log, double t, size_t* hint) {
  FlightSample s;
  const size_t n = log.size();
  if (n == 0) return s;
  size_t i = 0;
  double f = 0;
  if (n == 1 || t <= log.t.front()) {
    i = 0;
  } else if (t >= log.t.back()) {
    i = n - 2;
    f = 1;
  } else {
    // sequential playback moves forward a little per frame: walk from the hint, else bisect
    size_t k = hint ? std::min(*hint, n - 2) : 0;
    if (hint && log.t[k] <= t && t < log.t[k + 1]) {
      i = k;
    } else if (hint && k + 2 < n && log.t[k + 1] <= t && t < log.t[k + 2]) {
      i = k + 1;
    } else {
      i = static_cast<size_t>(std::upper_bound(log.t.begin(), log.t.end(), t) - log.t.begin()) - 1;
    }
    f = (t - log.t[i]) / (log.t[i + 1] - log.t[i]);
  }
  if (hint) *hint = i;
  if (n == 1) {
    f = 0;
    s.t = log.t[0];
    s.x = log.x[0], s.alt = log.alt[0], s.v = log.v[0], s.gamma = log.gamma[0], s.theta = log.theta[0];
    s.iw = log.iw[0], s.alpha = log.alpha[0], s.alpha_e = log.alpha_e[0], s.thrust = log.thrust[0];
    s.torque = log.torque[0], s.gamma_lo = log.gamma_lo[0], s.gamma_hi = log.gamma_hi[0];
    return s;
  }
  s.t = lerp(log.t, i, f);
  s.x = lerp(log.x, i, f);
  s.alt = lerp(log.alt, i, f);
  s.v = lerp(log.v, i, f);
  s.gamma = lerp(log.gamma, i, f);
  s.theta = lerp(log.theta, i, f);
  s.iw = lerp(log.iw, i, f);
  s.alpha = lerp(log.alpha, i, f);
  s.alpha_e = lerp(log.alpha_e, i, f);
  s.thrust = lerp(log.thrust, i, f);
  s.torque = lerp(log.torque, i, f);
  s.gamma_lo = lerp(log.gamma_lo, i, f);
  s.gamma_hi = lerp(log.gamma_hi, i, f);
  return s;
}

FlightLog parseFlightLogCsv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw FlightLogError(name + ": empty flight log");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kFlightLogCsvHeader) {
    throw FlightLogError(name + ":1: header does not match sim.csv's columns (expected '" +
                         std::string(kFlightLogCsvHeader) + "')");
  }
  FlightLog log;
  auto cols = log.columns();
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = name + ":" + std::to_string(lineno) + ": ";
    size_t pos = 0;
    for (int c = 0; c < kCols; ++c) {
      if (pos == std::string::npos) throw FlightLogError(where + "expected " + std::to_string(kCols) + " columns");
      const size_t end = line.find(',', pos);
      const std::string cell = line.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      char* e = nullptr;
      const double v = std::strtod(cell.c_str(), &e);
      if (cell.empty() || e != cell.c_str() + cell.size()) {
        throw FlightLogError(where + "column '" + kNames[c] + "' is not a number");
      }
      if (!std::isfinite(v)) throw FlightLogError(where + "column '" + kNames[c] + "' is not finite");
      cols[c]->push_back(isAngle(c) ? v / kDeg : v);
      pos = end == std::string::npos ? std::string::npos : end + 1;
    }
    if (pos != std::string::npos) throw FlightLogError(where + "more than " + std::to_string(kCols) + " columns");
    const size_t k = log.t.size() - 1;
    if (k > 0 && !(log.t[k] > log.t[k - 1])) throw FlightLogError(where + "t_s must increase");
    if (log.v[k] < 0) throw FlightLogError(where + "V_mps must not be negative");
    if (log.thrust[k] < 0) throw FlightLogError(where + "T_N must not be negative");
  }
  if (log.size() < 2) throw FlightLogError(name + ": a flight log needs at least 2 rows");
  return log;
}

FlightLog readFlightLogCsv(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw FlightLogError(path + ": cannot open flight log");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parseFlightLogCsv(ss.str(), path);
}

void writeFlightLogCsv(const FlightLog& log, const std::string& path) {
  AtomicFile f(path);
  auto& o = f.stream();
  o << kFlightLogCsvHeader << "\n";
  auto cols = const_cast<FlightLog&>(log).columns();  // columns() only hands out pointers here
  char buf[64];
  for (size_t k = 0; k < log.size(); ++k) {
    for (int c = 0; c < kCols; ++c) {
      std::snprintf(buf, sizeof(buf), "%.10g", (*cols[c])[k] * (isAngle(c) ? kDeg : 1.0));
      o << (c ? "," : "") << buf;
    }
    o << "\n";
  }
  f.commit();
}

}  // namespace tiltwing
