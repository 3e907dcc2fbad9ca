// The planning stage shared by `tiltwing plan` and `tiltwing run`.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "eval/scenario.h"
#include "planner/aircraft_params.h"
#include "planner/planner.h"

namespace tiltwing {

/// Runs Algorithm 1 for a scenario, printing progress lines to stderr.
PlanResult runPlanStage(const Scenario& sc, const AircraftParams& params);

/// The `planner` object of summary.json.
nlohmann::json plannerSummary(const PlanResult& r, const Scenario& sc);

/// One-paragraph diagnosis of a failed plan for stderr.
std::string planFailureMessage(const PlanResult& r, const Scenario& sc);

}  // namespace tiltwing
