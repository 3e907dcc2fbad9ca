// The benchmarks' command line: an optional scenario file, then `--name value` options and `--name` flags.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace tiltwing {

/// Parsed `[SCENARIO] [--option value] [--flag]`; the scenario defaults to paper_forward.yaml.
class BenchArgs {
 public:
  /// Parses argv against the valued options and the flags; false (usage on stderr) on anything else.
  bool parse(int argc, char** argv, const std::vector<std::string>& valued, const std::vector<std::string>& flags,
             const std::string& usage);
  /// The scenario file given, or the shipped paper_forward.yaml.
  const std::string& scenario() const { return scenario_; }
  /// The integer value of --name, or `fallback` if it was not given.
  long number(const std::string& name, long fallback) const;
  /// The comma-separated integers of --name, or `fallback` if it was not given.
  std::vector<long> numbers(const std::string& name, const std::vector<long>& fallback) const;
  /// Whether the flag --name was given.
  bool flag(const std::string& name) const { return values_.count(name) > 0; }

 private:
  std::string scenario_;
  std::map<std::string, std::string> values_;
};

}  // namespace tiltwing
