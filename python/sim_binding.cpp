// tiltwing.simulate, tiltwing.SimResult and tiltwing.SimLog: the simulation stage of `tiltwing sim`
// (eval/sim_stage.h) with a built-in controller or a Python callable, its log as NumPy views.
#include <memory>
#include <optional>

#include <pybind11/stl.h>

#include "eval/sim_stage.h"
#include "python/arrays.h"
#include "python/bindings.h"
#include "python/handles.h"
#include "python/interruptible.h"
#include "python/json_to_python.h"
#include "python/python_controller.h"
#include "sim/controller_registry.h"

namespace tiltwing::python {

namespace py = pybind11;

namespace {

struct LogColumn {
  const char* name;
  std::vector<double> SimLog::*member;
  const char* doc;
};

// sim/sim_log.h's columns, SI units and radians (sim.csv writes degrees)
const LogColumn kLogColumns[] = {
    {"t", &SimLog::t, "Time [s] at the log rate (sim.log_hz), shape (rows,)."},
    {"x", &SimLog::x, "Horizontal position [m]."},
    {"alt", &SimLog::alt, "Altitude [m]."},
    {"v", &SimLog::v, "Airspeed V relative to the air [m/s]."},
    {"gamma", &SimLog::gamma, "Flight-path angle relative to the air [rad]."},
    {"theta", &SimLog::theta, "Fuselage pitch angle [rad]."},
    {"iw", &SimLog::iw, "Tiltwing angle [rad]."},
    {"alpha", &SimLog::alpha, "Angle of attack [rad]."},
    {"alpha_e", &SimLog::alpha_e, "Effective angle of attack [rad]."},
    {"thrust", &SimLog::thrust, "Applied thrust [N] (after saturation)."},
    {"torque", &SimLog::torque, "Applied tilt torque [N m] (after saturation)."},
    {"thrust_ff", &SimLog::thrust_ff, "Planned (feedforward) thrust [N]."},
    {"torque_ff", &SimLog::torque_ff, "Planned (feedforward) tilt torque [N m]."},
    {"wind_x", &SimLog::wind_x, "Wind at the aerodynamic centre, forward [m/s]."},
    {"wind_z", &SimLog::wind_z, "Wind at the aerodynamic centre, up [m/s]."},
    {"x_ref", &SimLog::x_ref, "Planned position at the same time [m]."},
    {"alt_ref", &SimLog::alt_ref, "Planned altitude at the same time [m]."},
    {"v_ref", &SimLog::v_ref, "Planned speed at the same time [m/s]."},
    {"iw_ref", &SimLog::iw_ref, "Planned tiltwing angle at the same time [rad]."},
    {"gamma_lo", &SimLog::gamma_lo, "Planned tube's lower bound at the nearest plan point [rad]."},
    {"gamma_hi", &SimLog::gamma_hi, "Planned tube's upper bound at the nearest plan point [rad]."},
};

// the scenario with the turbulence seed of this call, if one is given
Scenario withSeed(const Scenario& sc, std::optional<uint64_t> seed) {
  Scenario s = sc;
  if (seed) s.wind.dryden.seed = *seed;
  return s;
}

// a built-in controller by name, as `tiltwing sim --controller NAME` accepts it
ControllerSettings namedController(const Scenario& sc, const std::string& name) {
  ControllerSettings c = sc.controller;
  if (!parseControllerType(name, &c.type)) {
    throw py::value_error("unknown controller '" + name + "' (expected one of: " + controllerNames() +
                          ", or a Python callable (t, state, reference) -> (T, M))");
  }
  if (c.type.name == "plugin" && c.library.empty()) {
    throw py::value_error("controller 'plugin' needs a library: give the scenario 'controller: {type: plugin, library: ...}'");
  }
  return c;
}

}  // namespace

SimResultPtr makeSimResult(SimResult r, const Scenario& sc, const std::string& plan_name) {
  auto h = std::make_shared<SimResultHandle>();
  h->tracking = trackingSummary(r, sc, plan_name);
  h->result = std::move(r);
  return h;
}

void bindSim(py::module_& m) {
  py::class_<SimLogView, std::shared_ptr<SimLogView>> log(m, "SimLog",
                                                          "The simulation log, one array per column of sim.csv.");
  for (const LogColumn& c : kLogColumns) {
    const auto member = c.member;
    log.def_property_readonly(
        c.name,
        [member](py::object self) { return columnView(self.cast<SimLogView&>().owner->result.log.*member, self); },
        c.doc);
  }
  log.def_property_readonly_static(
         "columns",
         [](py::object) {
           py::list names;
           for (const LogColumn& c : kLogColumns) names.append(c.name);
           return names;
         },
         "Names of the column attributes, in sim.csv's order.")
      .def("__len__", [](const SimLogView& v) { return v.owner->result.log.size(); }, "Number of rows.")
      .def(
          "write_csv", [](const SimLogView& v, const std::string& path) { writeSimCsv(v.owner->result.log, path); },
          py::arg("path"), "Writes sim.csv (angles in degrees), atomically.");

  py::class_<SimResultHandle, SimResultPtr>(m, "SimResult", "What a simulation produced: status, log and metrics.")
      .def_property_readonly(
          "status", [](const SimResultHandle& h) { return std::string(toString(h.result.status)); },
          "'ok', 'diverged', 'mujoco_warning', 'mujoco_error' or 'design_failed'.")
      .def_property_readonly(
          "ok", [](const SimResultHandle& h) { return h.result.status == SimStatus::Ok; }, "True if it ran to the end.")
      .def_property_readonly(
          "message", [](const SimResultHandle& h) { return h.result.message; }, "What went wrong and when, or ''.")
      .def_property_readonly(
          "log", [](SimResultPtr h) { return std::make_shared<SimLogView>(SimLogView{h}); }, "The SimLog (NumPy columns).")
      .def_property_readonly(
          "metrics", [](const SimResultHandle& h) { return toPython(h.tracking); },
          "The tracking object of summary.json as a dict (max_alt_dev_m, rms_path_dev_m, ...).")
      .def("__repr__", [](const SimResultHandle& h) {
        return "<tiltwing.SimResult " + std::string(toString(h.result.status)) + ", " +
               std::to_string(h.result.log.size()) + " rows>";
      });

  m.def(
      "simulate",
      [](const Scenario& scenario, const PlanHandle& plan, py::object controller, std::optional<uint64_t> seed) {
        const Scenario sc = withSeed(scenario, seed);
        checkPlanMatchesScenario(plan.plan, sc, plan.source);
        if (controller.is_none() || py::isinstance<py::str>(controller)) {
          const ControllerSettings cs =
              controller.is_none() ? sc.controller : namedController(sc, controller.cast<std::string>());
          SimResult r = runInterruptibleFor([&] { return runSimStage(sc, plan.plan, cs); });
          return makeSimResult(std::move(r), sc, plan.source);
        }
        if (!PyCallable_Check(controller.ptr())) {
          throw py::type_error("controller must be a built-in name (" + controllerNames() +
                               ") or a callable (t, state, reference) -> (T, M), got " +
                               std::string(py::repr(controller)));
        }
        SimResult r = runInterruptibleFor([&] { return simulateWithCallable(sc, plan.plan, controller); });
        return makeSimResult(std::move(r), sc, plan.source);
      },
      py::arg("scenario"), py::arg("plan"), py::arg("controller") = py::none(), py::arg("seed") = py::none(),
      "Flies the plan in the scenario's wind with a built-in controller (name) or a Python callable.");
}

}  // namespace tiltwing::python
