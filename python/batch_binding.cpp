// tiltwing.batch and tiltwing.Batch: the Monte Carlo stage of `tiltwing batch` (eval/batch_stage.h,
// eval/batch_runner.h, eval/batch_report.h) on a plan made in Python, with built-in controllers
// (flown on a pool of C++ threads, so a Python callable cannot be one of them).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "eval/batch_metrics.h"
#include "eval/batch_report.h"
#include "eval/batch_report_html.h"
#include "eval/batch_stage.h"
#include "eval/sim_stage.h"
#include "python/bindings.h"
#include "python/errors.h"
#include "python/handles.h"
#include "python/interruptible.h"
#include "python/json_to_python.h"
#include "sim/aircraft_loader.h"
#include "sim/controller_registry.h"

namespace tiltwing::python {

namespace py = pybind11;

namespace {

// a batch's report and the scenario it points to
struct BatchHandle {
  Scenario sc;
  BatchReport report;
};

std::vector<ControllerType> controllerTypes(const std::vector<std::string>& names) {
  std::vector<ControllerType> out;
  for (const std::string& n : names) {
    ControllerType t;
    if (!parseControllerType(n, &t)) {
      throw py::value_error("unknown controller '" + n + "' (expected a list of: " + controllerNames() + ")");
    }
    out.push_back(t);
  }
  return out;
}

// what `tiltwing batch` does between reading its input and writing its files
void flyBatchInto(const PlanHandle& plan, long samples, uint64_t seed, long first, int threads,
              const std::vector<ControllerType>& types, BatchHandle* h) {
  const Scenario& sc = h->sc;
  BatchReport& report = h->report;
  const UniqueMjModel model = loadModel(sc.aircraft);
  const AircraftParams params = readAircraftParams(model.get(), sc.aircraft);
  checkBatchSize(sc, plan.plan, model->opt.timestep, static_cast<double>(samples) * static_cast<double>(types.size()),
                 "samples=" + std::to_string(samples) + " x " + std::to_string(types.size()) + " controller(s)", true);
  BatchFlights flights;
  flights.nominal = model.get();
  flights.params = params;
  flights.plan = &plan.plan;
  flights.planner = plan.summary;
  flights.plan_source = plan.source;
  flights.controllers = types;
  flights.seed = seed;
  flights.first = first;
  flights.samples = samples;
  flights.threads = threads;
  std::string error;
  if (!tiltwing::flyBatch(sc, flights, &report, &error)) throw SimulationError(error);
}

// one controller's samples: each batch metric as an array, the verdicts and statuses
py::dict outcomeDict(const ControllerOutcome& o) {
  py::dict d;
  const size_t n = o.runs.size();
  for (const BatchMetric& m : batchMetrics()) {
    py::array_t<double> a(static_cast<py::ssize_t>(n));
    auto w = a.mutable_unchecked<1>();
    for (size_t i = 0; i < n; ++i) w(static_cast<py::ssize_t>(i)) = m.value(o.runs[i]);
    d[m.name] = a;
  }
  py::array_t<bool> failed(static_cast<py::ssize_t>(n));
  auto f = failed.mutable_unchecked<1>();
  py::list status;
  for (size_t i = 0; i < n; ++i) {
    f(static_cast<py::ssize_t>(i)) = o.failed[i];
    status.append(toString(o.runs[i].status));
  }
  d["failed"] = failed;
  d["status"] = status;
  return d;
}

}  // namespace

void bindBatch(py::module_& m) {
  py::class_<BatchHandle, std::shared_ptr<BatchHandle>>(m, "Batch", "A Monte Carlo batch: samples flown per controller.")
      .def_property_readonly(
          "summary", [](const BatchHandle& h) { return toPython(batchSummary(h.report)); },
          "The batch object of summary.json as a dict (failure rates, statistics per controller, ...).")
      .def_property_readonly(
          "controllers",
          [](const BatchHandle& h) {
            std::vector<std::string> names;
            for (const ControllerOutcome& o : h.report.outcomes) names.push_back(o.controller);
            return names;
          },
          "The controllers flown, in order.")
      .def_property_readonly(
          "samples",
          [](const BatchHandle& h) {
            py::dict d;
            for (const ControllerOutcome& o : h.report.outcomes) d[py::str(o.controller)] = outcomeDict(o);
            return d;
          },
          "Per controller: batch.csv's metrics as arrays of shape (samples,), 'failed' (bool) and 'status'.")
      .def_property_readonly(
          "comparison", [](const BatchHandle& h) { return comparisonTable(h.report); },
          "The controllers side by side (Markdown), as comparison.md.")
      .def(
          "write_csv", [](const BatchHandle& h, const std::string& path) { writeBatchCsv(path, h.report); },
          py::arg("path"), "Writes batch.csv, atomically.")
      .def(
          "write_report", [](const BatchHandle& h, const std::string& path) { writeBatchReport(path, h.report); },
          py::arg("path"),
          "Writes the batch's report.html (failures by check, metric distributions per controller), atomically.");

  m.def(
      "batch",
      [](const Scenario& sc, const PlanHandle& plan, std::optional<long> samples, std::optional<uint64_t> seed,
         std::optional<std::vector<std::string>> controllers, int threads, long first_sample) {
        if (!sc.batch.present) {
          throw ScenarioError(sc.file + ": tiltwing batch needs a 'batch:' section with the distributions to sample "
                              "(docs/evaluation.md)");
        }
        const long n = samples.value_or(sc.batch.samples);
        if (n < 1) throw py::value_error("samples must be at least 1, got " + std::to_string(n));
        if (first_sample < 0) throw py::value_error("first_sample must not be negative");
        if (threads < 0) throw py::value_error("threads must not be negative (0: all cores)");
        checkPlanMatchesScenario(plan.plan, sc, plan.source);
        const std::vector<ControllerType> types =
            batchControllers(sc, controllerTypes(controllers.value_or(std::vector<std::string>{})));
        auto h = std::make_shared<BatchHandle>();
        h->sc = sc;
        runInterruptible([&] { flyBatchInto(plan, n, seed.value_or(sc.batch.seed), first_sample, threads, types, h.get()); });
        return h;
      },
      py::arg("scenario"), py::arg("plan"), py::arg("samples") = py::none(), py::arg("seed") = py::none(),
      py::arg("controllers") = py::none(), py::arg("threads") = 0, py::arg("first_sample") = 0,
      "Flies Monte Carlo samples of the scenario's batch section under built-in controllers; returns a Batch.");
}

}  // namespace tiltwing::python
