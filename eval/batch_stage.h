// The stages `tiltwing batch` and `tiltwing tune` share: the nominal plan (planned once, or read),
// the controllers designed on the nominal model, and the samples drawn from the batch section.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/batch_sampler.h"
#include "eval/scenario.h"
#include "planner/plan.h"
#include "sim/simulator.h"

namespace tiltwing {

/// The plan every sample flies.
struct NominalPlan {
  Plan plan;
  nlohmann::json planner;  // summary.json's `planner` object; null when read from a file without one
  std::string source;      // "planned" or the plan file
};

/// Plans `sc` (printing the planner's progress) or, when `plan_file` is not empty, reads it and its
/// folder's summary.json. Returns nothing, after printing why, if planning failed (exit code 3);
/// a bad plan file throws PlanFileError (exit code 2).
std::optional<NominalPlan> nominalPlan(const Scenario& sc, const AircraftParams& params, const std::string& plan_file);

/// The controllers of a batch: `cli` if given, else the batch section's, else the scenario's own.
std::vector<ControllerType> batchControllers(const Scenario& sc, const std::vector<ControllerType>& cli);

/// Designs `c` on the nominal model (with the scenario's sim settings); throws ScenarioError for
/// inconsistent settings. A failed design is reported by the design's status.
std::unique_ptr<TrackingDesign> designController(const mjModel* nominal, const AircraftParams& params,
                                                 const Plan& plan, const Scenario& sc, const ControllerSettings& c);

/// Throws ScenarioError if `flights` flights of `plan` (samples x controllers x evaluations) would
/// exceed 1e11 physics steps in all, or (with `traces`) keep more than 5e7 altitude-trace points
/// (batch.trace_hz); `flights_name` names the options that set the count ("--samples 1000 x 2 controllers").
void checkBatchSize(const Scenario& sc, const Plan& plan, double model_timestep_s, double flights,
                    const std::string& flights_name, bool traces);

/// Samples first .. first + count - 1 of the batch seeded with `seed`.
std::vector<BatchSample> drawSamples(const Scenario& sc, uint64_t seed, long first, long count);

}  // namespace tiltwing
