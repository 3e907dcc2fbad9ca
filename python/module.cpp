// The extension module behind the `tiltwing` package (python/tiltwing/__init__.py re-exports it).
#include "python/bindings.h"

PYBIND11_MODULE(_tiltwing, m) {
  m.doc() = "tiltwing: plan, simulate and evaluate tiltwing VTOL transitions (C++ core)";
  tiltwing::python::bindErrors(m);
  tiltwing::python::bindScenario(m);
  tiltwing::python::bindPlan(m);
  tiltwing::python::bindSim(m);
  tiltwing::python::bindSteppedSimulator(m);
  tiltwing::python::bindRender(m);
  tiltwing::python::bindBatch(m);
}
