// The C++ objects behind the Python classes Scenario, Plan and SimResult. Shared pointers, so that a
// NumPy column can keep its owner alive as its base object without a copy.
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "eval/scenario.h"
#include "planner/plan.h"
#include "render/figures.h"
#include "sim/simulator.h"

namespace tiltwing::python {

/// A plan and where it came from.
struct PlanHandle {
  Plan plan;
  std::string source;          // names the plan in error messages ("plan.csv", "the plan of forward_ci.yaml")
  nlohmann::json summary;      // the planner object of summary.json; null for a plan read from a file
  std::vector<IterationPoint> iterations;  // the tube program's iterations, for the figures; empty if read
};

/// A finished simulation and its summary.
struct SimResultHandle {
  SimResult result;
  nlohmann::json tracking;     // the tracking object of summary.json
};

/// The log of a SimResultHandle, as its own Python object (SimResult.log) that keeps the result alive.
struct SimLogView {
  std::shared_ptr<SimResultHandle> owner;
};

using PlanPtr = std::shared_ptr<PlanHandle>;
using SimResultPtr = std::shared_ptr<SimResultHandle>;

/// A handle for a finished simulation of `plan_name` in `sc`, with its tracking summary (sim_binding.cpp).
SimResultPtr makeSimResult(SimResult r, const Scenario& sc, const std::string& plan_name);

}  // namespace tiltwing::python
