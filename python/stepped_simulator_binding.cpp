// tiltwing.Simulator: a flight stepped from Python one control period at a time, with the reset/step
// convention of Gymnasium environments (without depending on Gymnasium).
#include <cmath>
#include <memory>
#include <optional>

#include <pybind11/stl.h>

#include "python/bindings.h"
#include "python/handles.h"
#include "python/stepped_simulation.h"

namespace tiltwing::python {

namespace py = pybind11;

namespace {

// the Python object: the C++ flight and the result handle made once it ends
struct SteppedHandle {
  std::unique_ptr<SteppedSimulation> sim;
  std::string plan_name;
  SimResultPtr result;  // set when the flight has ended
};

py::dict info(SteppedHandle& h) {
  const SteppedSimulation& s = *h.sim;
  py::dict d;
  d["reference"] = referenceDict(s.tick().reference);
  if (s.finished()) {
    d["status"] = toString(s.result().status);
    d["message"] = s.result().message;
  } else {
    d["status"] = "flying";
  }
  return d;
}

void afterWait(SteppedHandle& h) {
  if (h.sim->finished() && !h.result) h.result = makeSimResult(h.sim->result(), h.sim->scenario(), h.plan_name);
}

}  // namespace

void bindSteppedSimulator(py::module_& m) {
  py::class_<SteppedHandle>(m, "Simulator",
                            "A flight of a plan stepped one control period at a time: reset(), then step(T, M).")
      .def(py::init([](const Scenario& sc, const PlanHandle& plan) {
             auto h = std::make_unique<SteppedHandle>();
             h->sim = std::make_unique<SteppedSimulation>(sc, plan.plan, plan.source);
             h->plan_name = plan.source;
             return h;
           }),
           py::arg("scenario"), py::arg("plan"), "Prepares flights of `plan` in the scenario's aircraft and wind.")
      .def(
          "reset",
          [](SteppedHandle& h, std::optional<uint64_t> seed) {
            h.result.reset();
            {
              py::gil_scoped_release release;
              h.sim->reset(seed);
            }
            afterWait(h);
            return py::make_tuple(stateDict(h.sim->tick().state), info(h));
          },
          py::arg("seed") = py::none(),
          "Starts a flight at the plan's first state (seed: the turbulence seed); returns (state, info).")
      .def(
          "step",
          [](SteppedHandle& h, double thrust, double torque) {
            {
              py::gil_scoped_release release;
              h.sim->step(thrust, torque);
            }
            afterWait(h);
            const Tick& k = h.sim->tick();
            const double reward = -std::hypot(k.state.x - k.reference.x, k.state.alt - k.reference.alt);
            const bool ended = h.sim->finished();
            const bool ok = ended && h.sim->result().status == SimStatus::Ok;
            return py::make_tuple(stateDict(k.state), reward, ended && !ok, ok, info(h));
          },
          py::arg("thrust"), py::arg("torque"),
          "Holds thrust [N] and torque [N m] for one control period; returns (state, reward, terminated, truncated, "
          "info).")
      .def_property_readonly(
          "state", [](const SteppedHandle& h) { return stateDict(h.sim->tick().state); },
          "The state at the latest control tick (dict: t, x, alt, vx, vz, V, gamma, theta, iw, theta_rate, iw_rate).")
      .def_property_readonly(
          "reference", [](const SteppedHandle& h) { return referenceDict(h.sim->tick().reference); },
          "The plan's reference at the latest tick (dict: x, alt, vx, vz, V, gamma, iw, iw_rate, T, M).")
      .def_property_readonly(
          "time", [](const SteppedHandle& h) { return h.sim->tick().state.t; }, "Time of the latest tick [s].")
      .def_property_readonly(
          "control_period", [](const SteppedHandle& h) { return h.sim->controlPeriod(); },
          "Time one step() advances [s] (1 / controller.rate_hz).")
      .def_property_readonly(
          "done", [](const SteppedHandle& h) { return h.sim->finished(); }, "True once the flight has ended.")
      .def_property_readonly(
          "result", [](const SteppedHandle& h) { return h.result; },
          "The SimResult (log, metrics, status) once the flight has ended, else None.");
}

}  // namespace tiltwing::python
