// The pieces of the extension module `tiltwing._tiltwing`, each binding one concept; module.cpp calls
// them in order (errors first: the others' docstrings and translators refer to its exception types).
#pragma once

#include <pybind11/pybind11.h>

namespace tiltwing::python {

void bindErrors(pybind11::module_& m);            // errors.cpp
void bindScenario(pybind11::module_& m);          // scenario_binding.cpp
void bindPlan(pybind11::module_& m);              // plan_binding.cpp
void bindSim(pybind11::module_& m);               // sim_binding.cpp
void bindSteppedSimulator(pybind11::module_& m);  // stepped_simulator_binding.cpp
void bindRender(pybind11::module_& m);            // render_binding.cpp
void bindBatch(pybind11::module_& m);             // batch_binding.cpp

}  // namespace tiltwing::python
