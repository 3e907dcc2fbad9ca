// summary.json's objects as Python dicts, with the same keys and values as the CLI writes.
#pragma once

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace tiltwing::python {

/// dict, list, float, int, str, bool or None for a JSON value.
pybind11::object toPython(const nlohmann::json& j);

}  // namespace tiltwing::python
