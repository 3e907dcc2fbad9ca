#include "python/errors.h"

#include "common/atomic_file.h"
#include "common/cancellation.h"
#include "eval/yaml_reader.h"
#include "planner/path.h"
#include "planner/plan_csv.h"
#include "planner/planner.h"
#include "python/bindings.h"
#include "render/gl_context.h"
#include "render/video_settings.h"
#include "sim/aircraft_loader.h"
#include "sim/plugin_controller.h"
#include "sim/sim_log.h"
#include "sim/simulator.h"

namespace tiltwing::python {

namespace py = pybind11;

namespace {

// the exception types, created once with the module and never freed (they live as long as Python)
PyObject* g_scenario_error = nullptr;
PyObject* g_plan_file_error = nullptr;
PyObject* g_model_error = nullptr;
PyObject* g_planning_error = nullptr;
PyObject* g_simulation_error = nullptr;
PyObject* g_plugin_error = nullptr;
PyObject* g_output_error = nullptr;
PyObject* g_render_error = nullptr;

PyObject* newType(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string full = std::string("tiltwing.") + name;  // shown as tiltwing.ScenarioError
  PyObject* t = PyErr_NewExceptionWithDoc(full.c_str(), doc, base, nullptr);
  if (!t) throw py::error_already_set();
  m.add_object(name, py::reinterpret_borrow<py::object>(t));
  return t;
}

void translate(std::exception_ptr p) {
  try {
    std::rethrow_exception(p);
  } catch (const Cancelled& e) {
    PyErr_SetString(PyExc_KeyboardInterrupt, ("interrupted: " + e.where()).c_str());
  } catch (const ScenarioError& e) {
    PyErr_SetString(g_scenario_error, e.what());
  } catch (const PlannerInputError& e) {
    PyErr_SetString(g_scenario_error, e.what());
  } catch (const PathError& e) {
    PyErr_SetString(g_scenario_error, e.what());
  } catch (const SimInputError& e) {
    PyErr_SetString(g_scenario_error, e.what());
  } catch (const RenderSettingsError& e) {
    PyErr_SetString(g_scenario_error, e.what());
  } catch (const PlanFileError& e) {
    PyErr_SetString(g_plan_file_error, e.what());
  } catch (const SimLogError& e) {
    PyErr_SetString(g_plan_file_error, e.what());
  } catch (const ModelError& e) {
    PyErr_SetString(g_model_error, e.what());
  } catch (const PlanningError& e) {
    PyErr_SetString(g_planning_error, e.what());
  } catch (const SimulationError& e) {
    PyErr_SetString(g_simulation_error, e.what());
  } catch (const PluginError& e) {
    PyErr_SetString(g_plugin_error, e.what());
  } catch (const OutputError& e) {
    PyErr_SetString(g_output_error, e.what());
  } catch (const GlError& e) {
    PyErr_SetString(g_render_error, (std::string(e.what()) +
                                     " (the video and figures need Mesa's off-screen renderer, libosmesa6)")
                                        .c_str());
  }
  // anything else falls through to pybind11's own translators (RuntimeError, ValueError, ...)
}

}  // namespace

void bindErrors(py::module_& m) {
  g_scenario_error = newType(m, "ScenarioError", PyExc_ValueError,
                             "Invalid scenario or settings; the message names the file, the line and the key.");
  g_plan_file_error = newType(m, "PlanFileError", PyExc_ValueError,
                              "A plan that is malformed or does not belong to the scenario.");
  g_model_error = newType(m, "ModelError", PyExc_ValueError, "An aircraft model that cannot be loaded or used.");
  g_planning_error = newType(m, "PlanningError", PyExc_RuntimeError,
                             "Planning ended without a usable plan (infeasible or not converged).");
  g_simulation_error = newType(m, "SimulationError", PyExc_RuntimeError, "A simulation that did not run to the end.");
  g_plugin_error = newType(m, "PluginError", PyExc_RuntimeError, "A controller plugin that failed to load or to run.");
  g_output_error = newType(m, "OutputError", PyExc_OSError, "An output file that could not be written.");
  g_render_error = newType(m, "RenderError", PyExc_RuntimeError, "The off-screen OpenGL renderer failed.");
  py::register_exception_translator(&translate);
}

}  // namespace tiltwing::python
