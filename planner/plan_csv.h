// plan.csv: the planner's output and the simulator's input.
#pragma once

#include <stdexcept>
#include <string>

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

/// Reads and validates plan.csv text; `name` labels errors.
Plan parsePlanCsv(const std::string& text, const std::string& name);

/// Reads and validates a plan.csv file.
Plan readPlanCsv(const std::string& path);

}  // namespace tiltwing
