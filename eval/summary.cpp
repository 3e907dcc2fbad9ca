#include "eval/summary.h"

#include <cmath>
#include <fstream>

#include "common/atomic_file.h"

namespace tiltwing {

nlohmann::json readSummary(const std::string& dir) {
  std::ifstream in(dir + "/summary.json");
  if (!in) return nlohmann::json::object();
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return nlohmann::json::object();
  return j;
}

void writeSummary(const std::string& dir, const nlohmann::json& summary) {
  writeFileAtomic(dir + "/summary.json", summary.dump(2) + "\n");
}

nlohmann::json jsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace tiltwing
