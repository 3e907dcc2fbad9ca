#include "tests/support/meshed_scenario.h"

#include "sim/aircraft_loader.h"

namespace tiltwing {

bool meshScenario(const Scenario& sc, long steps, MeshedScenario* out) {
  out->scenario = sc;
  out->params = loadAircraftParams(sc.aircraft);
  out->path = std::make_unique<Path>(sc.path);
  out->settings = sc.planner;
  out->settings.mesh.steps = steps;
  out->settings.mesh.step_m = 0;
  out->res = PlanResult{};
  const PlannerContext c = out->context();
  const long n = checkPlannerInputs(c, *out->path);
  out->dc = buildDcSplit(c, &out->res);
  return out->dc && solveP1OnGradedMesh(c, *out->path, *out->dc, n, &out->p1, &out->res);
}

bool meshedInitialGuess(MeshedScenario* ms, Guess* guess, InitialGuess* ig) {
  guess->energy = ms->p1.p1.energy;
  return initialGuess(ms->context(), *ms->dc, ms->p1.ps, ms->p1.p1.tau, meshedReference(*ms), guess, ig, &ms->res);
}

}  // namespace tiltwing
