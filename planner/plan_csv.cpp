#include "planner/plan_csv.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "common/atomic_file.h"
#include "common/decimal_number.h"
#include "common/text_file.h"
#include "planner/plan_integrity.h"

namespace tiltwing {

const char* const kPlanCsvHeader =
    "s_m,t_s,x_m,alt_m,V_mps,gamma_deg,gamma_ref_deg,gamma_lo_deg,gamma_hi_deg,iw_deg,alpha_deg,alpha_e_deg,T_N,M_Nm,tau_N";

namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr int kCols = 15;

std::vector<double*> columns(Plan& p, size_t k) {
  return {&p.s[k], &p.t[k], &p.x[k], &p.alt[k], &p.v[k], &p.gamma[k], &p.gamma_ref[k], &p.gamma_lo[k],
          &p.gamma_hi[k], &p.iw[k], &p.alpha[k], &p.alpha_e[k], &p.thrust[k], &p.torque[k], &p.tau[k]};
}
// which columns are angles stored in degrees
constexpr bool kIsAngle[kCols] = {false, false, false, false, false, true, true, true, true, true, true, true,
                                  false, false, false};

}  // namespace

void Plan::resize(size_t n) {
  for (auto* c : {&s, &t, &x, &alt, &v, &gamma, &gamma_ref, &gamma_lo, &gamma_hi, &iw, &alpha, &alpha_e, &thrust,
                  &torque, &tau}) {
    c->assign(n, 0.0);
  }
}

void writePlanCsv(const Plan& plan, const std::string& path) {
  AtomicFile f(path);
  auto& o = f.stream();
  o << kPlanCsvHeader << "\n";
  Plan& p = const_cast<Plan&>(plan);  // columns() only reads here
  char buf[64];
  for (size_t k = 0; k < plan.size(); ++k) {
    const auto cols = columns(p, k);
    for (int c = 0; c < kCols; ++c) {
      const double v = *cols[c] * (kIsAngle[c] ? kDeg : 1.0);
      std::snprintf(buf, sizeof(buf), "%.10g", v);
      o << (c ? "," : "") << buf;
    }
    o << "\n";
  }
  f.commit();
}

Plan parsePlanCsv(const std::string& text, const std::string& name, std::vector<std::string>* warnings) {
  std::string body = text;
  stripUtf8Bom(&body);  // as the scenario reader does: editors on Windows write one
  std::istringstream in(body);
  std::string line;
  if (!std::getline(in, line)) throw PlanFileError(name + ": empty plan file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kPlanCsvHeader) throw PlanFileError(name + ":1: header does not match plan.csv's columns");
  std::vector<std::vector<double>> rows;
  int lineno = 1;
  static const char* names[kCols] = {"s_m", "t_s", "x_m", "alt_m", "V_mps", "gamma_deg", "gamma_ref_deg",
                                     "gamma_lo_deg", "gamma_hi_deg", "iw_deg", "alpha_deg", "alpha_e_deg",
                                     "T_N", "M_Nm", "tau_N"};
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<double> r;
    size_t pos = 0;
    for (int c = 0; c < kCols; ++c) {
      const size_t end = line.find(',', pos);
      const std::string cell = line.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      double v = 0;
      // plain decimals only: strtod alone would also take 0x1A, " 1" or "infinity"
      const DecimalStatus st = parseDecimal(cell, &v);
      if (st == DecimalStatus::Syntax) {
        throw PlanFileError(name + ":" + std::to_string(lineno) + ": column '" + names[c] + "' is not a number");
      }
      if (st != DecimalStatus::Ok) {
        throw PlanFileError(name + ":" + std::to_string(lineno) + ": column '" + names[c] + "' is not finite");
      }
      r.push_back(v);
      if (end == std::string::npos) {
        if (c != kCols - 1) {
          throw PlanFileError(name + ":" + std::to_string(lineno) + ": expected " + std::to_string(kCols) + " columns");
        }
        pos = std::string::npos;
      } else {
        pos = end + 1;
      }
    }
    if (pos != std::string::npos) {
      throw PlanFileError(name + ":" + std::to_string(lineno) + ": more than " + std::to_string(kCols) + " columns");
    }
    if (!rows.empty()) {
      if (!(r[0] > rows.back()[0])) throw PlanFileError(name + ":" + std::to_string(lineno) + ": s_m must increase");
      if (!(r[1] > rows.back()[1])) throw PlanFileError(name + ":" + std::to_string(lineno) + ": t_s must increase");
    }
    if (r[4] < 0) throw PlanFileError(name + ":" + std::to_string(lineno) + ": V_mps must not be negative");
    rows.push_back(std::move(r));
  }
  if (rows.size() < 2) throw PlanFileError(name + ": a plan needs at least 2 rows");
  Plan p;
  p.resize(rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    const auto cols = columns(p, k);
    for (int c = 0; c < kCols; ++c) *cols[c] = rows[k][c] / (kIsAngle[c] ? kDeg : 1.0);
  }
  const std::vector<std::string> w = checkPlanIntegrity(p, name);
  if (warnings) warnings->insert(warnings->end(), w.begin(), w.end());
  return p;
}

Plan readPlanCsv(const std::string& path) {
  std::string text;
  const TextFileStatus st = readTextFile(path, kMaxPlanCsvBytes, &text);
  if (st == TextFileStatus::Missing || st == TextFileStatus::ReadFailed) {
    throw PlanFileError(path + ": cannot open plan file");
  }
  if (st != TextFileStatus::Ok) throw PlanFileError(path + ": plan file " + describe(st, kMaxPlanCsvBytes));
  std::vector<std::string> warnings;
  Plan p = parsePlanCsv(text, path, &warnings);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  return p;
}

}  // namespace tiltwing
