// P2-double-dagger's solvers side by side on a scenario's own programs: Algorithm 1's first inner iterations
// (P1, the guess, the tube set-up) on N uniform steps, each P2 solved by IPOPT (the scenario's tol) and by
// the structured interior point (its structured_tol), with their iterations, times and the agreement of
// the optima; then the structured solver's time per iteration split into function evaluation, KKT
// assembly, factorisation and solves (best of R cold solves of the first program).
// With --sweep, the same inner programs again, each solver at several tolerances with its own warm starts,
// against IPOPT at 1e-10: what accuracy each tolerance buys and at how many iterations.
// Usage: tube_solver_bench [SCENARIO] [--steps N] [--inner K] [--repeat R] [--sweep]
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

// How far two optima of one program lie apart, as the tests measure it: the objective (relative), i_w
// without its last two points and the tight tube's width without the last tube, both outside the objective
struct Distance {
  double obj = 0, iw = 0, width = 0;  // [-], [rad], [rad]
};
Distance distance(const tiltwing::AircraftParams& params, const tiltwing::TubeProblem& tp,
                  const tiltwing::TubeSolution& a, const tiltwing::TubeSolution& b) {
  Distance d;
  std::vector<double> alo, ahi, blo, bhi;
  tiltwing::tightTube(params, tp, a.iw, &alo, &ahi);
  tiltwing::tightTube(params, tp, b.iw, &blo, &bhi);
  for (size_t k = 0; k + 1 < a.iw.size(); ++k) {
    if (k + 2 < a.iw.size()) d.iw = std::max(d.iw, std::fabs(a.iw[k] - b.iw[k]));
    d.width = std::max(d.width, std::fabs((ahi[k] - alo[k]) - (bhi[k] - blo[k])));
  }
  d.obj = std::fabs(a.objective - b.objective) / std::max(1e-300, std::fabs(a.objective));
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tiltwing;
  BenchArgs args;
  if (!args.parse(argc, argv, {"steps", "inner", "repeat"}, {"sweep"},
                  "tube_solver_bench [SCENARIO] [--steps N] [--inner K] [--repeat R] [--sweep]"))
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
  std::vector<TubeProblem> programs;  // the inner iterations' programs, for the accuracy sweep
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
    const Distance d = usable(a.status) && usable(b.status) ? distance(params, tp, a, b) : Distance{};
    programs.push_back(tp);
    const double deg = 180 / M_PI;
    std::printf("%5d %10.4f %5d %10.5f %10.4f %5d %10.5f %8.1f %10.2e %8.2e deg %8.2e deg  %s / %s\n", inner, time_a,
                a.iterations, time_a / std::max(1, a.iterations), time_b, b.iterations,
                time_b / std::max(1, b.iterations), time_b > 0 ? time_a / time_b : 0.0,
                d.obj, d.iw * deg, d.width * deg,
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
  std::printf("\nstructured set-up (structure, KKT targets, buffers), once per mesh in the planner: %.2f ms\n",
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
                "total %.3f = evaluation %.3f + assembly %.3f + factorisation %.3f (%d) + solves with the direction's passes %.3f (%d) + rest %.3f\n",
                reset, repeat, its, best, best * per, bt.eval_s * per, bt.assemble_s * per, bt.factor_s * per,
                bt.factorizations, bt.solve_s * per, bt.solves,
                (best - bt.eval_s - bt.assemble_s - bt.factor_s - bt.solve_s) * per);
  }
  if (args.flag("sweep")) {
    // a reference from IPOPT alone, far tighter than any setting below
    struct Variant {
      TubeSolver solver;
      double tol;
    };
    const std::vector<Variant> variants = {{TubeSolver::Ipopt, 1e-10}, {TubeSolver::Ipopt, s.tube.tol},
                                           {TubeSolver::Ipopt, 1e-6},  {TubeSolver::Structured, 1e-9},
                                           {TubeSolver::Structured, 1e-8}, {TubeSolver::Structured, 1e-7},
                                           {TubeSolver::Structured, 1e-6}, {TubeSolver::Structured, 1e-5}};
    std::vector<TubeSolution> reference;
    const double deg = 180 / M_PI;
    std::printf("\naccuracy sweep: each setting with its own warm starts, against IPOPT at tol 1e-10\n%-22s %5s %8s %9s"
                " %9s %10s %12s\n", "solver, tol", "inner", "its", "time [s]", "s/it", "rel. obj", "max d i_w, width [deg]");
    for (const Variant& v : variants) {
      TubeWarmStart warm;
      TubeSettings t = s.tube;
      t.solver = v.solver;
      (v.solver == TubeSolver::Ipopt ? t.tol : t.structured_tol) = v.tol;
      int its = 0;
      double total = 0;
      for (size_t i = 0; i < programs.size(); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const TubeSolution x = solveTubeProgram(params, programs[i], t, &warm);
        const double wall = since(t0);
        its += x.iterations;
        total += wall;
        if (reference.size() < programs.size()) {
          // a yardstick only if it converged
          std::printf("%-9s %-12g %5zu %8d %9.4f %9.5f %10s %9s %9s  %s (the reference)\n", "IPOPT", v.tol, i + 1,
                      x.iterations, wall, wall / std::max(1, x.iterations), "", "", "", toString(x.status));
          if (x.status != SolveStatus::Solved) {
            std::printf("the reference did not converge: no sweep\n");
            return 1;
          }
          reference.push_back(x);
          continue;
        }
        const Distance d = usable(x.status) ? distance(params, programs[i], reference[i], x) : Distance{};
        std::printf("%-9s %-12g %5zu %8d %9.4f %9.5f %10.2e %9.2e %9.2e  %s\n",
                    v.solver == TubeSolver::Ipopt ? "IPOPT" : "structured", v.tol, i + 1, x.iterations, wall,
                    wall / std::max(1, x.iterations), d.obj, d.iw * deg, d.width * deg, toString(x.status));
      }
      std::printf("%-9s %-12g %5s %8d %9.4f\n", v.solver == TubeSolver::Ipopt ? "IPOPT" : "structured", v.tol, "all",
                  its, total);
    }
  }
  return 0;
}
