// tiltwing's Python exceptions, and the translation of the C++ errors into them: the same messages as
// the CLI prints, under types a Python caller can catch (ScenarioError is a ValueError, and so on).
#pragma once

#include <stdexcept>

#include <pybind11/pybind11.h>

namespace tiltwing::python {

/// Planning ended without a usable plan (the CLI's exit code 3); the message is the CLI's diagnosis.
class PlanningError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A simulation stage that cannot go on: a batch's controller design that failed (the CLI's exit code 4).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tiltwing::python
