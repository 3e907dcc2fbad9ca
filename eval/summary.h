// summary.json: one JSON object per output folder, extended by each stage (planner, tracking, ...).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace tiltwing {

/// Reads DIR/summary.json, or an empty object if there is none (or it is not valid JSON).
nlohmann::json readSummary(const std::string& dir);

/// Writes DIR/summary.json atomically, pretty-printed.
void writeSummary(const std::string& dir, const nlohmann::json& summary);

/// JSON number for a double; non-finite values become null so the file stays valid JSON.
nlohmann::json jsonNumber(double v);

}  // namespace tiltwing
