#include "eval/batch_settings.h"

#include <algorithm>

#include "common/format.h"

namespace tiltwing {

namespace {
std::string num(double v) { return strprintf("%g", v); }
}  // namespace

double Distribution::lowest() const {
  switch (kind) {
    case Kind::Fixed: return a;
    case Kind::Uniform: return a;
    case Kind::Normal: return a - 3 * b;
    case Kind::Choice: return *std::min_element(choices.begin(), choices.end());
  }
  return a;
}

double Distribution::highest() const {
  switch (kind) {
    case Kind::Fixed: return a;
    case Kind::Uniform: return b;
    case Kind::Normal: return a + 3 * b;
    case Kind::Choice: return *std::max_element(choices.begin(), choices.end());
  }
  return a;
}

std::string Distribution::describe() const {
  switch (kind) {
    case Kind::Fixed: return num(a);
    case Kind::Uniform: return "uniform [" + num(a) + ", " + num(b) + "]";
    case Kind::Normal: return "normal " + num(a) + " sigma " + num(b) + " (truncated at 3 sigma)";
    case Kind::Choice: {
      std::string s = "choice {";
      for (size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + num(choices[i]);
      return s + "}";
    }
  }
  return "";
}

const std::vector<std::string>& trackingWeightNames() {
  static const std::vector<std::string> names = {"along_m",     "cross_m",   "speed_mps",      "normal_speed_mps",
                                                 "iw_deg",      "iw_rate_dps", "theta_deg",    "theta_rate_dps",
                                                 "thrust_N",    "torque_Nm"};
  return names;
}

double* trackingWeight(TrackingWeights* w, const std::string& name) {
  if (name == "along_m") return &w->along_m;
  if (name == "cross_m") return &w->cross_m;
  if (name == "speed_mps") return &w->speed_mps;
  if (name == "normal_speed_mps") return &w->normal_speed_mps;
  if (name == "iw_deg") return &w->iw_deg;
  if (name == "iw_rate_dps") return &w->iw_rate_dps;
  if (name == "theta_deg") return &w->theta_deg;
  if (name == "theta_rate_dps") return &w->theta_rate_dps;
  if (name == "thrust_N") return &w->thrust_N;
  if (name == "torque_Nm") return &w->torque_Nm;
  return nullptr;
}

}  // namespace tiltwing
