// A tracking controller written in Python: any callable (t, state, reference) -> (T, M), called at
// the scenario's control rate with the GIL taken, inside the same simulator the CLI runs.
#pragma once

#include <pybind11/pybind11.h>

#include "eval/scenario.h"
#include "planner/plan.h"
#include "sim/simulator.h"

namespace tiltwing::python {

/// The controller's name in the tracking metrics (summary.json's tracking.controller).
constexpr const char* kPythonControllerName = "python";

/// Simulates `plan` for `sc` in its wind with `fn` as the controller; the same size checks and
/// settings as `tiltwing sim`. Call without the GIL: fn is called with it, on this thread. An exception
/// raised by fn, or a result that is not two finite numbers, stops the simulation and propagates.
SimResult simulateWithCallable(const Scenario& sc, const Plan& plan, pybind11::handle fn);

}  // namespace tiltwing::python
