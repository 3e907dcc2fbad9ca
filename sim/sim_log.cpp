#include "sim/sim_log.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/decimal_number.h"
#include "common/text_file.h"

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
  for (auto* c : columns()) c->reserve(n);
}

void SimLog::resize(size_t n) {
  for (auto* c : columns()) c->assign(n, 0.0);
}

std::vector<std::vector<double>*> SimLog::columns() { return columnsOf<SimLog, std::vector<double>>(*this); }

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

SimLog parseSimCsv(const std::string& text, const std::string& name) {
  static const char* const names[kCols] = {
      "t_s", "x_m", "alt_m", "V_mps", "gamma_deg", "theta_deg", "iw_deg", "alpha_deg", "alpha_e_deg", "T_N", "M_Nm",
      "T_ff_N", "M_ff_Nm", "wind_x_mps", "wind_z_mps", "x_ref_m", "alt_ref_m", "V_ref_mps", "iw_ref_deg",
      "gamma_lo_deg", "gamma_hi_deg"};
  std::string body = text;
  stripUtf8Bom(&body);
  std::istringstream in(body);
  std::string line;
  if (!std::getline(in, line)) throw SimLogError(name + ": empty sim.csv");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kSimCsvHeader) {
    throw SimLogError(name + ":1: header does not match sim.csv's columns (expected '" + std::string(kSimCsvHeader) + "')");
  }
  SimLog log;
  auto cols = log.columns();
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = name + ":" + std::to_string(lineno) + ": ";
    size_t pos = 0;
    for (int c = 0; c < kCols; ++c) {
      if (pos == std::string::npos) throw SimLogError(where + "expected " + std::to_string(kCols) + " columns");
      const size_t end = line.find(',', pos);
      const std::string cell = line.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      double v = 0;
      const DecimalStatus st = parseDecimal(cell, &v);  // plain decimals, as plan.csv
      if (st == DecimalStatus::Syntax) throw SimLogError(where + "column '" + names[c] + "' is not a number");
      if (st != DecimalStatus::Ok) throw SimLogError(where + "column '" + names[c] + "' is not finite");
      cols[c]->push_back(v / (kIsAngle[c] ? kDeg : 1.0));
      pos = end == std::string::npos ? std::string::npos : end + 1;
    }
    if (pos != std::string::npos) throw SimLogError(where + "more than " + std::to_string(kCols) + " columns");
    const size_t k = log.t.size() - 1;
    if (k > 0 && !(log.t[k] > log.t[k - 1])) throw SimLogError(where + "t_s must increase");
    if (log.v[k] < 0) throw SimLogError(where + "V_mps must not be negative");
    if (log.thrust[k] < 0) throw SimLogError(where + "T_N must not be negative");
  }
  if (log.size() < 2) throw SimLogError(name + ": a sim.csv needs at least 2 rows");
  return log;
}

SimLog readSimCsv(const std::string& path) {
  std::string text;
  const TextFileStatus st = readTextFile(path, kMaxSimCsvBytes, &text);
  if (st == TextFileStatus::Missing || st == TextFileStatus::ReadFailed) throw SimLogError(path + ": cannot open sim.csv");
  if (st != TextFileStatus::Ok) throw SimLogError(path + ": sim.csv " + describe(st, kMaxSimCsvBytes));
  return parseSimCsv(text, path);
}

}  // namespace tiltwing
