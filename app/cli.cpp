#include "app/cli.h"

#include <cmath>

namespace tiltwing {

CliArgs::CliArgs(const std::vector<std::string>& args, const std::set<std::string>& with_value,
                 const std::set<std::string>& flags, size_t positional_min, size_t positional_max) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a, val;
      const size_t eq = a.find('=');
      const bool inline_val = eq != std::string::npos;
      if (inline_val) {
        name = a.substr(0, eq);
        val = a.substr(eq + 1);
      }
      if (with_value.count(name)) {
        if (!inline_val) {
          if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value");
          val = args[++i];
        }
        if (values_.count(name)) throw UsageError("option " + name + " given twice");
        values_[name] = val;
      } else if (flags.count(name) && !inline_val) {
        flags_.insert(name);
      } else {
        throw UsageError("unknown option " + name);
      }
    } else {
      pos_.push_back(a);
    }
  }
  if (pos_.size() < positional_min) throw UsageError("missing argument");
  if (pos_.size() > positional_max) throw UsageError("unexpected argument '" + pos_[positional_max] + "'");
}

std::string CliArgs::value(const std::string& opt, const std::string& def) const {
  auto it = values_.find(opt);
  return it == values_.end() ? def : it->second;
}

double CliArgs::number(const std::string& opt, double def, double lo, double hi) const {
  auto it = values_.find(opt);
  if (it == values_.end()) return def;
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != it->second.size() || !std::isfinite(v)) {
    throw UsageError("option " + opt + " expects a number, got '" + it->second + "'");
  }
  if (v < lo || v > hi) {
    throw UsageError("option " + opt + " = " + it->second + " is outside [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  }
  return v;
}

long CliArgs::integer(const std::string& opt, long def, long lo, long hi) const {
  const double v = number(opt, static_cast<double>(def), static_cast<double>(lo), static_cast<double>(hi));
  if (v != std::floor(v)) throw UsageError("option " + opt + " expects a whole number");
  return static_cast<long>(v);
}

}  // namespace tiltwing
