#include "tests/support/meshed_scenario.h"

#include <algorithm>
#include <filesystem>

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

bool meshedTubeProgram(MeshedScenario* ms, Guess* guess, InitialGuess* ig, TubeSetUpCache* cache, TubeProblem* tp) {
  if (!meshedInitialGuess(ms, guess, ig)) return false;
  const PlannerContext c = ms->context();
  *tp = tubeProblem(c, ms->p1.ps, ms->p1.p1.tau, meshedReference(*ms), ig->trim);
  *cache = tubeSetUpCache(*ig, tp->delta.size());
  setUpTube(c, *ms->dc, *guess, cache, tp, &ms->res);
  return true;
}

std::vector<std::string> shippedScenarioFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TILTWING_SOURCE_DIR) + "/scenarios/")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace tiltwing
