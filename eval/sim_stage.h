// The simulation stage shared by `tiltwing sim` and `tiltwing run`.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "eval/scenario.h"
#include "planner/plan.h"
#include "sim/simulator.h"

namespace tiltwing {

/// Throws PlanFileError (exit code 2) if `plan` does not belong to `sc`: its first or last speed
/// differs from V0/Vf, its first tiltwing angle from iw0, its path length from the scenario's, or its
/// speed, thrust or torque lies far (1.5x) outside the limits of the scenario's aircraft.
void checkPlanMatchesScenario(const Plan& plan, const Scenario& sc, const std::string& plan_name);

/// Throws ScenarioError (exit code 2) if simulating `plan` would not fit in time or memory: more than
/// an hour of flight, 2e6 rows of sim.csv, 4e5 control ticks or 5e7 physics steps (`model_timestep_s`
/// unless sim.timestep_s is set).
void checkSimulationSize(const Scenario& sc, const Plan& plan, const ControllerSettings& controller,
                         double model_timestep_s);

/// Simulates `plan` for scenario `sc` with `controller` (the scenario's, possibly overridden),
/// printing a progress line to stderr. Bad settings, and flights longer than an hour, throw
/// ScenarioError; sim outcomes are in status.
SimResult runSimStage(const Scenario& sc, const Plan& plan, const ControllerSettings& controller);

/// The `tracking` object of summary.json.
nlohmann::json trackingSummary(const SimResult& r, const Scenario& sc, const std::string& plan_name);

/// Writes DIR/sim.csv and DIR/summary.json with its `tracking` object: both files change, or neither.
/// With `keep_planner` (DIR's summary.json is the planning of this scenario's plan just flown), the
/// summary keeps its `planner` object; every other object of an earlier run is dropped, so that the
/// summary never mixes runs.
void writeSimOutputs(const std::string& dir, const SimResult& r, const Scenario& sc, const std::string& plan_name,
                     bool keep_planner);

}  // namespace tiltwing
