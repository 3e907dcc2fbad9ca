#include "planner/planner.h"

#include <chrono>

#include "common/format.h"
#include "planner/planner_steps.h"

namespace tiltwing {

namespace {
constexpr double kDeg = 180.0 / M_PI;
}

PlanResult planTransition(const AircraftParams& p, const Path& path, const BoundaryConditions& bc,
                          const PlannerSettings& s, const PlanLog& log) {
  using Clock = std::chrono::steady_clock;
  const auto t_start = Clock::now();
  const auto finish = [&](PlanResult& r) -> PlanResult& {
    r.time_total = std::chrono::duration<double>(Clock::now() - t_start).count();
    return r;
  };
  const PlannerContext c{p, bc, s, log};
  PlanResult res;

  // inputs check, then the DC split of f (Algorithm 1, first line)
  const long steps = checkPlannerInputs(c, path);
  const std::unique_ptr<DcDecomposition> dc = buildDcSplit(c, &res);

  // P1 on the graded mesh (see docs/paper-notes.md, 'Low-speed stiffness')
  MeshedP1 m;
  if (!solveP1OnGradedMesh(c, path, *dc, steps, &m, &res)) return finish(res);
  const PathSamples& ps = m.ps;

  // outer loop: gamma* <- gamma
  Reference ref{ps.gamma, ps.gamma_rate};
  Guess guess;
  Tube tube;
  bool converged = false;
  for (int outer = 1; outer <= s.loop.outer_max_iter && !converged; ++outer) {
    res.outer_iterations = outer;
    if (outer > 1 && !resolveP1(c, ref, outer, &m, &res)) return finish(res);

    // initial feasible guess: trim, tracking torque, one rollout of (29)-(31)
    guess.energy = m.p1.energy;
    InitialGuess ig;
    if (!initialGuess(c, *dc, ps, m.p1.tau, ref, &guess, &ig, &res)) return finish(res);

    // tube set-up and the inner loop of sequential tube programs
    TubeProblem tp = tubeProblem(c, ps, m.p1.tau, ref, ig.trim);
    if (!innerLoop(c, *dc, ps, ref, ig, outer, &tp, &guess, &tube, &res)) return finish(res);

    // outer test
    converged = outerConverged(c, ref, guess, &res);
    if (!converged && outer < s.loop.outer_max_iter) updateReference(ps, guess, &ref);
  }
  c.note(strprintf("outer loop: max |gamma* - gamma| = %.3g deg after %d iteration(s) (epsilon %.3g deg)%s",
                   res.max_gamma_dev * kDeg, res.outer_iterations, s.loop.eps_outer * kDeg,
                   converged ? "" : ", limit reached"));

  // reconstruction of thrust, speed and time (26)-(27)
  reconstructPlan(c, ps, m.p1.tau, ref, guess, tube, &res);

  finalStatus(c, &res);
  finish(res);
  c.note(strprintf("done: %s, t_f %.2f s, altitude %+.2f / -%.2f m, max alpha_e %.2f deg, max T %.0f N, "
                   "final V %.3f m/s, gamma outside tube by <= %.3g deg, %.3f s total",
                   toString(res.status), res.duration, res.alt_gain, res.alt_drop, res.max_alpha_e * kDeg,
                   res.max_thrust, res.plan.v.back(), res.tube_excursion * kDeg, res.time_total));

  // the refinement step: the full dynamics from Algorithm 1's plan, when refine.enabled
  refineStep(p, path, bc, s, &res, log);
  return res;
}

}  // namespace tiltwing
