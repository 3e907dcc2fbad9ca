// tiltwing.Plan, tiltwing.plan and tiltwing.read_plan: the planning stage of `tiltwing plan`
// (eval/plan_stage.h) and plan.csv (planner/plan_csv.h), with the plan's columns as NumPy views.
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "eval/plan_stage.h"
#include "eval/summary.h"
#include "planner/plan_csv.h"
#include "python/arrays.h"
#include "python/bindings.h"
#include "python/errors.h"
#include "python/handles.h"
#include "python/interruptible.h"
#include "python/json_to_python.h"
#include "sim/aircraft_loader.h"

namespace tiltwing::python {

namespace py = pybind11;

namespace {

struct PlanColumn {
  const char* name;
  std::vector<double> Plan::*member;
  const char* doc;
};

// planner/plan.h's columns, SI units and radians (plan.csv writes degrees)
const PlanColumn kPlanColumns[] = {
    {"s", &Plan::s, "Arc length along the path [m], shape (N+1,)."},
    {"t", &Plan::t, "Time [s], increasing, shape (N+1,)."},
    {"x", &Plan::x, "Horizontal position [m], forward positive."},
    {"alt", &Plan::alt, "Altitude [m], up positive."},
    {"v", &Plan::v, "Airspeed along the path V [m/s]."},
    {"gamma", &Plan::gamma, "Flight-path angle [rad], climb positive."},
    {"gamma_ref", &Plan::gamma_ref, "Prescribed flight-path angle gamma* [rad]."},
    {"gamma_lo", &Plan::gamma_lo, "Lower tube bound on gamma [rad]."},
    {"gamma_hi", &Plan::gamma_hi, "Upper tube bound on gamma [rad]."},
    {"iw", &Plan::iw, "Tiltwing angle i_w [rad]."},
    {"alpha", &Plan::alpha, "Angle of attack [rad]."},
    {"alpha_e", &Plan::alpha_e, "Effective angle of attack of the wing [rad]."},
    {"thrust", &Plan::thrust, "Thrust T [N]; the last point repeats the previous one."},
    {"torque", &Plan::torque, "Tilt torque M [N m], held from t[k] to t[k+1]; the last repeats."},
    {"tau", &Plan::tau, "Virtual input tau [N]."},
};

// the layout of a pickled Plan; raised when the tuple changes, so an old pickle is refused with a message
constexpr int kPlanStateVersion = 1;

// the plan's own objective: the refinement's when it made the plan, else P1's
double finalObjective(const PlanResult& r) { return r.refined ? r.refinement.objective : r.p1_objective; }

}  // namespace

void bindPlan(py::module_& m) {
  py::class_<PlanHandle, PlanPtr> cls(m, "Plan",
                                      "A planned transition: one entry per mesh point, the columns of plan.csv.");
  for (const PlanColumn& c : kPlanColumns) {
    const auto member = c.member;
    cls.def_property_readonly(
        c.name, [member](py::object self) { return columnView(self.cast<PlanHandle&>().plan.*member, self); }, c.doc);
  }
  cls.def_property_readonly_static(
         "columns",
         [](py::object) {
           py::list names;
           for (const PlanColumn& c : kPlanColumns) names.append(c.name);
           return names;
         },
         "Names of the column attributes, in plan.csv's order.")
      .def("__len__", [](const PlanHandle& p) { return p.plan.size(); }, "Number of mesh points, N+1.")
      .def_readonly("source", &PlanHandle::source, "Where the plan came from (named in error messages).")
      .def_property_readonly(
          "summary", [](const PlanHandle& p) { return toPython(p.summary); },
          "The planner object of summary.json as a dict (status, objective, residuals, stages, ...); None for a "
          "plan read from a file.")
      .def(
          "write_csv", [](const PlanHandle& p, const std::string& path) { writePlanCsv(p.plan, path); },
          py::arg("path"), "Writes plan.csv (angles in degrees), atomically.")
      // pickling, so that a plan can travel to the workers of a Dask cluster (tiltwing/cluster.py): every
      // column to the bit (plan.csv rounds to 10 digits), the summary as JSON text, the iterations
      .def(py::pickle(
          [](const PlanHandle& p) {
            py::list columns;
            for (const PlanColumn& c : kPlanColumns) columns.append(py::cast(p.plan.*c.member));
            py::list iterations;
            for (const IterationPoint& it : p.iterations) {
              iterations.append(py::make_tuple(it.outer, it.inner, it.objective, it.tube_width_max_deg));
            }
            return py::make_tuple(kPlanStateVersion, p.source, p.summary.dump(), columns, iterations);
          },
          [](const py::tuple& state) {
            if (state.size() != 5 || state[0].cast<int>() != kPlanStateVersion) {
              throw py::value_error("not the pickled state of this version's tiltwing.Plan");
            }
            auto h = std::make_shared<PlanHandle>();
            h->source = state[1].cast<std::string>();
            h->summary = nlohmann::json::parse(state[2].cast<std::string>());
            const py::list columns = state[3].cast<py::list>();
            if (columns.size() != std::size(kPlanColumns)) throw py::value_error("a pickled Plan with the wrong columns");
            size_t i = 0;
            for (const PlanColumn& c : kPlanColumns) h->plan.*c.member = columns[i++].cast<std::vector<double>>();
            for (const PlanColumn& c : kPlanColumns) {
              if ((h->plan.*c.member).size() != h->plan.s.size()) throw py::value_error("a pickled Plan with ragged columns");
            }
            for (const py::handle it : state[4].cast<py::list>()) {
              const py::tuple t = it.cast<py::tuple>();
              h->iterations.push_back({t[0].cast<int>(), t[1].cast<int>(), t[2].cast<double>(), t[3].cast<double>()});
            }
            return h;
          }))
      .def("__repr__", [](const PlanHandle& p) {
        return "<tiltwing.Plan " + std::to_string(p.plan.size()) + " points, " + p.source + ">";
      });

  m.def(
      "plan",
      [](const Scenario& sc) {
        auto h = std::make_shared<PlanHandle>();
        runInterruptible([&] {
          const AircraftParams params = loadAircraftParams(sc.aircraft);
          PlanResult r = runPlanStage(sc, params);
          if (!usable(r.status)) throw PlanningError(planFailureMessage(r, sc));
          h->summary = plannerSummary(r, sc);
          h->summary["objective"] = jsonNumber(finalObjective(r));
          for (const IterationRecord& it : r.iterations) {
            h->iterations.push_back({it.outer, it.inner, it.objective, it.tube_width_max_deg});
          }
          h->plan = std::move(r.plan);
        });
        h->source = "the plan of " + sc.file;
        return h;
      },
      py::arg("scenario"),
      "Plans the scenario's transition (Algorithm 1 and its refinement); raises PlanningError if no usable plan.");
  m.def(
      "read_plan",
      [](const std::string& path) {
        auto h = std::make_shared<PlanHandle>();
        h->plan = readPlanCsv(path);
        h->source = path;
        return h;
      },
      py::arg("path"), "Reads and validates a plan.csv file; raises PlanFileError naming the line and column.");
}

}  // namespace tiltwing::python
