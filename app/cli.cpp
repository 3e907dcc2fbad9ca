#include "app/cli.h"

#include <cmath>

#include "common/decimal_number.h"
#include "common/format.h"

namespace tiltwing {

namespace {

// "--name" or "--name=value": an option, never a value
bool looksLikeOption(const std::string& a) { return a.size() > 2 && a.compare(0, 2, "--") == 0; }

// "-x", but not "-5" or "-.5" (a negative number is a value)
bool looksLikeShortOption(const std::string& a) {
  return a.size() > 1 && a[0] == '-' && a[1] != '-' && !(a[1] >= '0' && a[1] <= '9') && a[1] != '.';
}

}  // namespace

CliArgs::CliArgs(const std::vector<std::string>& args, const std::set<std::string>& with_value,
                 const std::set<std::string>& flags, size_t positional_min, size_t positional_max) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (looksLikeOption(a)) {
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
          // `--samples --out D` once said "unexpected argument 'D'"; a value that must start with
          // "--" can be given as --samples=--x
          if (looksLikeOption(args[i + 1])) {
            throw UsageError("option " + name + " needs a value (found the option " +
                             args[i + 1].substr(0, args[i + 1].find('=')) + " after it)");
          }
          val = args[++i];
        }
        if (values_.count(name)) throw UsageError("option " + name + " given twice");
        values_[name] = val;
      } else if (flags.count(name)) {
        if (inline_val) throw UsageError("option " + name + " takes no value (got '" + a + "')");
        flags_.insert(name);
      } else {
        throw UsageError("unknown option " + name);
      }
    } else if (looksLikeShortOption(a)) {
      throw UsageError("unknown option " + a + " (options are spelled --name)");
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
  double v = 0;
  // plain decimals only: std::stod alone also took 0x1A, " 5" and "infinity"
  if (parseDecimal(it->second, &v) != DecimalStatus::Ok) {
    throw UsageError("option " + opt + " expects a number, got '" + it->second + "'");
  }
  if (v < lo || v > hi) {
    throw UsageError(strprintf("option %s = %s is outside [%g, %g]", opt.c_str(), it->second.c_str(), lo, hi));
  }
  return v;
}

long CliArgs::integer(const std::string& opt, long def, long lo, long hi) const {
  auto it = values_.find(opt);
  if (it == values_.end()) return def;
  double v = 0;
  if (parseDecimal(it->second, &v) != DecimalStatus::Ok || v != std::floor(v)) {
    throw UsageError("option " + opt + " expects a whole number, got '" + it->second + "'");
  }
  // compared as doubles before any conversion: a long cannot hold 1e300
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
    throw UsageError(strprintf("option %s = %s is outside [%ld, %ld]", opt.c_str(), it->second.c_str(), lo, hi));
  }
  // beyond 2^53 a double skips whole numbers (and a range that wide could round up past LONG_MAX)
  if (std::fabs(v) > 9007199254740992.0) {
    throw UsageError("option " + opt + " expects a whole number below 2^53, got '" + it->second + "'");
  }
  return static_cast<long>(v);
}

}  // namespace tiltwing
