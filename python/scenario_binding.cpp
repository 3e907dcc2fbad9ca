// tiltwing.Scenario and tiltwing.load_scenario: a validated scenario file, read by eval/scenario.h
// exactly as the CLI reads it. The settings are exposed read-only; the stages take the object whole.
#include <cmath>
#include <memory>

#include <pybind11/stl.h>

#include "eval/scenario.h"
#include "python/bindings.h"
#include "python/handles.h"

namespace tiltwing::python {

namespace py = pybind11;

namespace {

constexpr double kDeg = 180.0 / M_PI;

// the boundary conditions under the scenario file's own keys and units
py::dict boundaryDict(const BoundaryConditions& b) {
  py::dict d;
  d["V0_mps"] = b.v0;
  d["Vf_mps"] = b.vf;
  d["iw0_deg"] = b.iw0 * kDeg;
  d["omega0_dps"] = b.omega0 * kDeg;
  d["gamma0_deg"] = b.gamma0 * kDeg;
  return d;
}

}  // namespace

void bindScenario(py::module_& m) {
  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario",
                                                  "A validated scenario file (read with load_scenario).")
      .def_readonly("file", &Scenario::file, "The YAML file as given.")
      .def_readonly("name", &Scenario::name, "The scenario's name, or the file's stem.")
      .def_readonly("description", &Scenario::description, "The scenario's description.")
      .def_readonly("aircraft", &Scenario::aircraft, "Resolved path of the MJCF aircraft model.")
      .def_readonly("includes", &Scenario::includes, "Files merged by `include`.")
      .def_property_readonly("output_dir", [](const Scenario& s) { return s.output.dir; },
                             "Default output folder (output.dir).")
      .def_property_readonly("boundary", [](const Scenario& s) { return boundaryDict(s.boundary); },
                             "Boundary conditions as the file's keys: V0_mps, Vf_mps, iw0_deg, omega0_dps, gamma0_deg.")
      .def_property_readonly("controller", [](const Scenario& s) { return s.controller.type.name; },
                             "Name of the scenario's tracking controller (controller.type).")
      .def_property_readonly("control_rate_hz", [](const Scenario& s) { return s.controller.rate_hz; },
                             "Control rate [Hz] (controller.rate_hz): the period of Simulator.step().")
      .def_property_readonly("log_hz", [](const Scenario& s) { return s.sim.log_hz; },
                             "Rate of the simulation log [Hz] (sim.log_hz).")
      .def_property_readonly("extra_time_s", [](const Scenario& s) { return s.sim.extra_time_s; },
                             "Simulated time past the plan's end [s] (sim.extra_time_s).")
      .def_property_readonly("wind", [](const Scenario& s) { return describeWind(s.wind); },
                             "One-line description of the wind (section wind), e.g. 'calm'.")
      .def_property_readonly("has_batch", [](const Scenario& s) { return s.batch.present; },
                             "True if the scenario has a batch section (needed by batch()).")
      .def_property_readonly(
          "batch_samples", [](const Scenario& s) { return s.batch.present ? py::cast(s.batch.samples) : py::object(py::none()); },
          "batch.samples: the samples tiltwing.batch flies by default; None without a batch section.")
      .def_property_readonly(
          "batch_seed", [](const Scenario& s) { return s.batch.present ? py::cast(s.batch.seed) : py::object(py::none()); },
          "batch.seed: the batch seed tiltwing.batch uses by default; None without a batch section.")
      .def("__repr__", [](const Scenario& s) { return "<tiltwing.Scenario " + s.name + " from " + s.file + ">"; });

  m.def(
      "load_scenario", [](const std::string& path) { return std::make_shared<Scenario>(loadScenario(path)); },
      py::arg("path"), "Reads and validates a scenario file; raises ScenarioError naming the file, line and key.");
  m.def(
      "parse_scenario",
      [](const std::string& text, const std::string& file) {
        return std::make_shared<Scenario>(parseScenario(text, file));
      },
      py::arg("text"), py::arg("file"),
      "Parses scenario YAML text; `file` labels errors and anchors relative paths.");
}

}  // namespace tiltwing::python
