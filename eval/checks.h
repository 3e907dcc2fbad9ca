// Pass/fail gates on a run's results: the scenario's `checks:` list, each a threshold on a number
// in summary.json's `planner` or `tracking` object, e.g. "max_alt_dev_m <= 5".
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tiltwing {

/// One check as written in the scenario, resolved against the summary's schema at load time.
struct Check {
  std::string text;       // as written, e.g. "abs(final_speed_err_mps) <= 0.5"
  std::string where;      // "file:line" of the entry, for messages
  std::string metric;     // the resolved JSON path, e.g. "tracking.final_speed_err_mps"
  bool absolute = false;  // abs(...) around the metric
  std::string op;         // one of <=, <, >=, >
  double threshold = 0;
};

/// The outcome of one check.
struct CheckResult {
  Check check;
  std::optional<double> value;  // the measured value (abs applied); empty if the summary has none
  bool passed = false;
  std::string message;          // e.g. "7.31 > 5" or "no value (the metric is not finite)"
};

/// Parses one check; `schema` is a summary with every metric present (eval/scenario_render.cpp makes it
/// with the functions that write summary.json).
/// Throws ScenarioError naming `where` and `key` (e.g. "checks[2]") for bad syntax or an unknown metric.
Check parseCheck(const std::string& text, const std::string& where, const std::string& key,
                 const nlohmann::json& schema);

/// Evaluates `c` on a run's summary.json object.
CheckResult evaluateCheck(const Check& c, const nlohmann::json& summary);

/// The dotted paths of every number in `schema`'s `tracking` and `planner` objects, sorted.
std::vector<std::string> metricNames(const nlohmann::json& schema);

/// The `checks` object of summary.json: verdict ("pass", "fail", "none" or "not_evaluated"),
/// counts and one entry per check. `not_evaluated` names the stage that stopped the run, if any.
nlohmann::json checksSummary(const std::vector<Check>& checks, const std::vector<CheckResult>& results,
                             const std::string& not_evaluated_because);

/// Prints a fixed-width pass/fail table with a verdict line.
void printCheckTable(const std::vector<CheckResult>& results, std::ostream& out);

}  // namespace tiltwing
