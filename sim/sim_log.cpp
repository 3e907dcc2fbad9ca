#include "sim/sim_log.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "planner/atomic_file.h"

namespace tiltwing {

const char* const kSimCsvHeader =
    "t_s,x_m,alt_m,V_mps,gamma_deg,theta_deg,iw_deg,alpha_deg,alpha_e_deg,T_N,M_Nm,T_ff_N,M_ff_Nm,"
    "wind_x_mps,wind_z_mps,x_ref_m,alt_ref_m,V_ref_mps,iw_ref_deg,gamma_lo_deg,gamma_hi_deg";

namespace {

constexpr int kCols = 21;
constexpr double kDeg = 180.0 / M_PI;
constexpr bool kIsAngle[kCols] = {false, false, false, false, true,  true,  true,  true,  true,  false, false,
                                  false, false, false, false, false, false, false, true,  true,  true};

template <typename L, typename V>
auto columnsOf(L& log) -> std::vector<V*> {
  return {&log.t,         &log.x,         &log.alt,     &log.v,      &log.gamma,  &log.theta,   &log.iw,
          &log.alpha,     &log.alpha_e,   &log.thrust,  &log.torque, &log.thrust_ff, &log.torque_ff,
          &log.wind_x,    &log.wind_z,    &log.x_ref,   &log.alt_ref, &log.v_ref, &log.iw_ref,  &log.gamma_lo,
          &log.gamma_hi};
}

}  // namespace

void SimLog::reserve(size_t n) {
  for (auto* c : columnsOf<SimLog, std::vector<double>>(*this)) c->reserve(n);
}

void writeSimCsv(const SimLog& log, const std::string& path) {
  const auto cols = columnsOf<const SimLog, const std::vector<double>>(log);
  for (const auto* c : cols) {
    if (c->size() != log.size()) throw std::logic_error("writeSimCsv: columns of unequal length");
  }
  AtomicFile f(path);
  auto& o = f.stream();
  o << kSimCsvHeader << "\n";
  char buf[40];
  for (size_t k = 0; k < log.size(); ++k) {
    for (int c = 0; c < kCols; ++c) {
      std::snprintf(buf, sizeof(buf), "%.10g", (*cols[c])[k] * (kIsAngle[c] ? kDeg : 1.0));
      if (c) o << ',';
      o << buf;
    }
    o << '\n';
  }
  f.commit();
}

SimLog readSimCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  if (!std::getline(in, line) || line != kSimCsvHeader) throw std::runtime_error(path + ": not a sim.csv header");
  SimLog log;
  auto cols = columnsOf<SimLog, std::vector<double>>(log);
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const char* p = line.c_str();
    for (int c = 0; c < kCols; ++c) {
      char* e = nullptr;
      const double v = std::strtod(p, &e);
      if (e == p || (c + 1 < kCols && *e != ',') || (c + 1 == kCols && *e != '\0')) {
        throw std::runtime_error(path + ":" + std::to_string(lineno) + ": bad column " + std::to_string(c + 1));
      }
      cols[c]->push_back(v / (kIsAngle[c] ? kDeg : 1.0));
      p = e + 1;
    }
  }
  return log;
}

}  // namespace tiltwing
