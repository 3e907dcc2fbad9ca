// Minimal strict command-line parsing: positional arguments and declared --options.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace tiltwing {

/// Bad command-line usage (exit code 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The command line a subcommand accepts.
struct CliSpec {
  std::set<std::string> with_value;  // options taking a value: --out DIR or --out=DIR
  std::set<std::string> flags;       // options without one
  size_t positional_min = 1, positional_max = 1;
};

/// Parsed arguments of one subcommand.
class CliArgs {
 public:
  /// Parses `args`; `with_value` are options taking a value, `flags` options without one.
  CliArgs(const std::vector<std::string>& args, const std::set<std::string>& with_value,
          const std::set<std::string>& flags, size_t positional_min, size_t positional_max);
  /// Parses `args` as `spec` declares.
  CliArgs(const std::vector<std::string>& args, const CliSpec& spec)
      : CliArgs(args, spec.with_value, spec.flags, spec.positional_min, spec.positional_max) {}

  const std::vector<std::string>& positional() const { return pos_; }
  bool has(const std::string& opt) const { return values_.count(opt) || flags_.count(opt); }
  std::string value(const std::string& opt, const std::string& def = "") const;
  /// Integer option in [lo, hi].
  long integer(const std::string& opt, long def, long lo, long hi) const;
  /// Number option in [lo, hi].
  double number(const std::string& opt, double def, double lo, double hi) const;

 private:
  std::vector<std::string> pos_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace tiltwing
