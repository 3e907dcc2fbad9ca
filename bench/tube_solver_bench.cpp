// P2-double-dagger's solvers side by side on a scenario's own programs: Algorithm 1's first inner iterations
// (P1, the guess, the tube set-up) on N uniform steps, each P2 solved by IPOPT (the scenario's tol) and by
// the structured interior point (its structured_tol), with their iterations, times and the agreement of
// the optima; then the structured solver's time per iteration split into function evaluation, KKT
// assembly, factorisation and solves (best of R cold solves of the first program).
// Usage: tube_solver_bench [SCENARIO] [--steps N] [--inner K] [--repeat R]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "eval/scenario.h"
#include "planner/planner_steps.h"
#include "planner/structured_ipm.h"
#include "planner/tnlp_stage_program.h"
#include "planner/tube_nlp.h"
#include "planner/tube_program.h"
#include "tests/support/bench_args.h"
#include "tests/support/meshed_scenario.h"

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tiltwing;
  BenchArgs args;
  if (!args.parse(argc, argv, {"steps", "inner", "repeat"}, {},
                  "tube_solver_bench [SCENARIO] [--steps N] [--inner K] [--repeat R]"))
    return 2;
  const int inners = std::max(1L, args.number("inner", 2)), repeat = std::max(1L, args.number("repeat", 3));
  MeshedScenario ms;
  if (!meshScenario(loadScenario(args.scenario()), args.number("steps", 1000), &ms)) {
    std::printf("P1 failed: %s\n", ms.res.diagnosis.c_str());
    return 1;
  }
  const Scenario& sc = ms.scenario;
  const AircraftParams& params = ms.params;
  const PlannerSettings& s = ms.settings;
  const PlannerContext c = ms.context();
  const DcDecomposition* dc = ms.dc.get();
  const MeshedP1& m = ms.p1;
  PlanResult& res = ms.res;
  const Reference ref = meshedReference(ms);
  Guess guess;
  InitialGuess ig;
  if (!meshedInitialGuess(&ms, &guess, &ig)) {
    std::printf("initial guess failed: %s\n", res.diagnosis.c_str());
    return 1;
  }
  TubeProblem tp = tubeProblem(c, m.ps, m.p1.tau, ref, ig.trim);
  TubeSetUpCache cache = tubeSetUpCache(ig, tp.delta.size());
  std::printf("tube_solver_bench: %s, %zu steps; IPOPT tol %g, structured tol %g; warm starts as in the planner\n",
              sc.name.c_str(), tp.delta.size(), s.tube.tol, s.tube.structured_tol);
  std::printf("%5s %10s %5s %10s %10s %5s %10s %8s %10s %12s %12s\n", "inner", "IPOPT [s]", "its", "s/it",
              "struct [s]", "its", "s/it", "ratio", "rel. obj", "max d i_w", "max d width");
  TubeWarmStart warm_a, warm_b;
  TubeProblem first;
  for (int inner = 1; inner <= inners; ++inner) {
    setUpTube(c, *dc, guess, &cache, &tp, &res);
    if (inner == 1) first = tp;
    TubeSettings ta = s.tube, tb = s.tube;
    ta.solver = TubeSolver::Ipopt;
    tb.solver = TubeSolver::Structured;
    auto t0 = std::chrono::steady_clock::now();
    const TubeSolution a = solveTubeProgram(params, tp, ta, &warm_a);
    const double time_a = since(t0);
    t0 = std::chrono::steady_clock::now();
    const TubeSolution b = solveTubeProgram(params, tp, tb, &warm_b);
    const double time_b = since(t0);
    double diw = 0, dw = 0;
    if (usable(a.status) && usable(b.status)) {
      // as in the tests: the tight tube from each i_w; i_w at the last two points and the last tube are
      // outside the objective
      std::vector<double> alo, ahi, blo, bhi;
      tightTube(params, tp, a.iw, &alo, &ahi);
      tightTube(params, tp, b.iw, &blo, &bhi);
      for (size_t k = 0; k + 1 < a.iw.size(); ++k) {
        if (k + 2 < a.iw.size()) diw = std::max(diw, std::fabs(a.iw[k] - b.iw[k]));
        dw = std::max(dw, std::fabs((ahi[k] - alo[k]) - (bhi[k] - blo[k])));
      }
    }
    const double deg = 180 / M_PI;
    std::printf("%5d %10.4f %5d %10.5f %10.4f %5d %10.5f %8.1f %10.2e %8.2e deg %8.2e deg  %s / %s\n", inner, time_a,
                a.iterations, time_a / std::max(1, a.iterations), time_b, b.iterations,
                time_b / std::max(1, b.iterations), time_b > 0 ? time_a / time_b : 0.0,
                std::fabs(a.objective - b.objective) / std::max(1e-300, std::fabs(a.objective)), diw * deg, dw * deg,
                toString(a.status), toString(b.status));
    if (!usable(a.status)) break;
    rolloutGuess(c, m.ps, tp.tau, [&](size_t k, double, double) { return a.torque[k]; }, s.loop.update_energy,
                 &guess);
  }
  // where the structured solver's time goes: the first program, cold, through the same TNLP adapter
  TubeSettings ts = s.tube;
  Ipopt::SmartPtr<TubeNlp> nlp = new TubeNlp(params, first, ts, nullptr);
  TnlpStageProgram prog = tubeStageProgram(*nlp);
  StructuredIpmSettings is;
  is.max_iter = ts.max_iter;
  is.tol = ts.structured_tol;
  StructuredIpm<TubeNlp::kVarsPerStep, 2> ipm(is);
  std::string err;
  const auto t_setup = std::chrono::steady_clock::now();
  if (!ipm.setup(prog, &err)) {
    std::printf("structured set-up failed: %s\n", err.c_str());
    return 1;
  }
  std::printf("\nstructured set-up (structure, KKT targets, buffers), once per solve in the planner: %.2f ms\n",
              1e3 * since(t_setup));
  // with the slack reset (the default) and without it, on the same program
  const double resets[2] = {is.slack_reset, 0.0};
  for (const double reset : resets) {
    ipm.settings().slack_reset = reset;
    double best = 1e300;
    StructuredIpmTiming bt;
    int its = 0;
    for (int r = 0; r < repeat; ++r) {
      IpmPoint pt;
      const auto t0 = std::chrono::steady_clock::now();
      const StructuredIpmResult out = ipm.solve(prog, &pt, false);
      const double wall = since(t0);
      if (wall < best) {
        best = wall;
        bt = ipm.timing();
        its = out.iterations;
      }
    }
    const double per = 1e3 / std::max(1, its);
    std::printf("\nstructured, first program cold, slack reset %g, best of %d: %d iterations, %.4f s, per iteration [ms]: "
                "total %.3f = evaluation %.3f + assembly %.3f + factorisation %.3f (%d) + solves %.3f (%d) + rest %.3f\n",
                reset, repeat, its, best, best * per, bt.eval_s * per, bt.assemble_s * per, bt.factor_s * per,
                bt.factorizations, bt.solve_s * per, bt.solves,
                (best - bt.eval_s - bt.assemble_s - bt.factor_s - bt.solve_s) * per);
  }
  return 0;
}
