#include "python/python_controller.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "eval/sim_stage.h"
#include "python/observation.h"
#include "sim/aircraft_loader.h"
#include "sim/controller_registry.h"

namespace tiltwing::python {

namespace py = pybind11;

namespace {

// the callable of the design being made on this thread: the registry's make functions are plain
// function pointers, so the one argument they lack travels here
thread_local PyObject* t_callable = nullptr;

std::string at(double t) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "t = %.3f s", t);
  return buf;
}

double finiteNumber(py::handle v, const char* what, double t) {
  double x = 0;
  try {
    x = py::cast<double>(v);
  } catch (const py::cast_error&) {
    throw py::type_error(std::string("the Python controller's ") + what + " is not a number (" +
                         std::string(py::repr(v)) + ") at " + at(t));
  }
  if (!std::isfinite(x)) {
    throw py::value_error(std::string("the Python controller returned a non-finite ") + what + " (" +
                          std::to_string(x) + ") at " + at(t));
  }
  return x;
}

class PythonController : public Controller {
 public:
  PythonController(const ControllerContext& c, PyObject* fn) : Controller(c), fn_(fn) {}

  bool design(const mjModel*, double, std::string*) override { return true; }

  ControlInputs compute(double t, const mjData* d) const override {
    const Observation o = observe(t, d, ix_);
    const ReferenceSample r = ref_.at(t);
    py::gil_scoped_acquire gil;
    const py::object out = py::reinterpret_borrow<py::object>(fn_)(t, stateDict(o), referenceDict(r));
    if (!py::isinstance<py::sequence>(out) || py::isinstance<py::str>(out) || py::len(out) != 2) {
      throw py::type_error("the Python controller must return (T, M), two numbers; it returned " +
                           std::string(py::repr(out)) + " at " + at(t));
    }
    const py::sequence seq = out.cast<py::sequence>();
    return {finiteNumber(seq[0], "T", t), finiteNumber(seq[1], "M", t)};
  }

 private:
  PyObject* fn_;  // borrowed: the caller of simulateWithCallable keeps it alive
};

// t_callable for the lifetime of one design's construction
class CallableScope {
 public:
  explicit CallableScope(PyObject* fn) { t_callable = fn; }
  ~CallableScope() { t_callable = nullptr; }
  CallableScope(const CallableScope&) = delete;
  CallableScope& operator=(const CallableScope&) = delete;
};

std::unique_ptr<Controller> makePythonController(const ControllerContext& c) {
  return std::make_unique<PythonController>(c, t_callable);
}

}  // namespace

SimResult simulateWithCallable(const Scenario& sc, const Plan& plan, py::handle fn) {
  ControllerSettings cs = sc.controller;
  cs.type.name = kPythonControllerName;
  const UniqueMjModel model = loadModel(sc.aircraft);
  checkSimulationSize(sc, plan, cs, model->opt.timestep);
  const AircraftParams params = readAircraftParams(model.get(), sc.aircraft);
  const ControllerRegistry registry = {{kPythonControllerName, &makePythonController}};
  SimResult r;
  try {
    std::unique_ptr<TrackingDesign> design;
    {
      const CallableScope scope(fn.ptr());
      design = std::make_unique<TrackingDesign>(model.get(), params, plan, sc.sim, cs, registry);
    }
    Simulator sim(model.get(), sc.sim);
    // one Python thread state for this thread for the whole flight, the GIL released again at once: the
    // controller's gil_scoped_acquire then only takes the GIL, where without it every call would create
    // and destroy a thread state (most of a callable's cost per call, bench/python_speed.py)
    py::gil_scoped_acquire thread_state;
    py::gil_scoped_release unlocked;
    sim.run(*design, params, sc.wind, &r);
  } catch (const SimInputError& e) {
    throw ScenarioError(sc.file + ": simulator settings: " + e.what());
  }
  return r;
}

}  // namespace tiltwing::python
