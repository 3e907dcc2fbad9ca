// The stages `tiltwing batch` and `tiltwing tune` share: the nominal plan (planned once, or read),
// the controllers designed on the nominal model, and the samples drawn from the batch section.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/batch_report.h"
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

/// What one batch flies: the nominal aircraft and plan, the controllers and the sample range.
struct BatchFlights {
  const mjModel* nominal = nullptr;   // the nominal model; not kept
  AircraftParams params;              // its parameters
  const Plan* plan = nullptr;         // the plan every sample flies
  nlohmann::json planner;             // the plan's planner summary; null when it has none (a plan file alone)
  std::string plan_source;            // "planned", or where the plan was read from
  std::vector<ControllerType> controllers;
  uint64_t seed = 0;
  long first = 0, samples = 0;        // samples first .. first + samples - 1
  int threads = 0;                    // 0: one per core
};

/// Designs each controller once on the nominal model, flies every sample with each, and judges
/// them into `report` (scenario, seed, samples, outcomes, plan checks, wall times). `progress`, if
/// set, gets (done, total) samples. False, with `error` naming the scenario and the controller, if a
/// design fails.
bool flyBatch(const Scenario& sc, const BatchFlights& in, BatchReport* report, std::string* error,
              const std::function<void(long, long)>& progress = {});

}  // namespace tiltwing
