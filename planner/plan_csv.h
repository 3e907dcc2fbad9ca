// plan.csv: the planner's output and the simulator's input.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "planner/plan.h"

namespace tiltwing {

/// Exact header of plan.csv.
extern const char* const kPlanCsvHeader;

/// Malformed plan file; the message names the file, the line and the column.
class PlanFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes plan.csv atomically (degrees in the angle columns).
void writePlanCsv(const Plan& plan, const std::string& path);

/// Largest plan.csv read, in bytes (about 700 000 rows; the shipped scenarios' plans are under 1 MiB).
constexpr size_t kMaxPlanCsvBytes = 128u << 20;

/// Reads and validates plan.csv text (a UTF-8 BOM is skipped); `name` labels errors. The plan's
/// internal consistency is checked too (planner/plan_integrity.h): refused above its thresholds,
/// and its warnings appended to `*warnings` when given.
Plan parsePlanCsv(const std::string& text, const std::string& name, std::vector<std::string>* warnings = nullptr);

/// Reads and validates a plan.csv file (at most kMaxPlanCsvBytes); warnings go to stderr.
Plan readPlanCsv(const std::string& path);

}  // namespace tiltwing
