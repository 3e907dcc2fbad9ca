// A shipped scenario set up as Algorithm 1 begins: its aircraft, path and settings at N uniform steps,
// the DC split and P1 on the graded mesh. The solver comparisons (tests and benchmarks) start from here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "eval/scenario.h"
#include "planner/planner_steps.h"
#include "planner/tube_program.h"

namespace tiltwing {

/// A scenario with P1 solved on Algorithm 1's graded mesh; `context()` refers into it (do not move it).
struct MeshedScenario {
  Scenario scenario;
  AircraftParams params;
  std::unique_ptr<Path> path;
  PlannerSettings settings;             // the scenario's, with mesh.steps = N and no fixed step length
  std::unique_ptr<DcDecomposition> dc;
  MeshedP1 p1;
  PlanResult res;                       // what the steps recorded; the diagnosis when P1 failed

  /// The planner steps' view of it.
  PlannerContext context() const { return {params, scenario.boundary, settings, {}}; }
};

/// Meshes `sc` at `steps` uniform steps and solves P1 there; false (see out->res.diagnosis) if unusable.
bool meshScenario(const Scenario& sc, long steps, MeshedScenario* out);

/// Algorithm 1's initial guess on `ms` around P1's path angle (its reference); false (see
/// ms->res.diagnosis) if a step has no alpha within the bounds.
bool meshedInitialGuess(MeshedScenario* ms, Guess* guess, InitialGuess* ig);

/// The reference path angle of `ms`: P1's, as Algorithm 1's first outer iteration flies it.
inline Reference meshedReference(const MeshedScenario& ms) { return {ms.p1.ps.gamma, ms.p1.ps.gamma_rate}; }

/// The first P2 program of `ms` as Algorithm 1 sets it up: the initial guess, the program around it and
/// its set-up cache, refits and bounds included; false (see ms->res.diagnosis) if the guess fails.
bool meshedTubeProgram(MeshedScenario* ms, Guess* guess, InitialGuess* ig, TubeSetUpCache* cache, TubeProblem* tp);

/// The shipped scenario files (scenarios/*.yaml), sorted.
std::vector<std::string> shippedScenarioFiles();

}  // namespace tiltwing
