// The steps of Algorithm 1, each callable (and tested) alone; planTransition (planner.cpp) chains them.
// A step that meets a solver outcome it cannot continue from fills PlanResult's status and diagnosis
// and returns false; inconsistent input throws PlannerInputError.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/initial_guess.h"
#include "planner/planner.h"

namespace tiltwing {

/// What every step reads: the aircraft, the boundary conditions, the settings and the progress sink.
struct PlannerContext {
  const AircraftParams& p;
  const BoundaryConditions& bc;
  const PlannerSettings& s;
  PlanLog log;  // may be empty

  /// Sends one progress line to the sink, if there is one.
  void note(const std::string& line) const {
    if (log) log(line);
  }
};

/// The guess P2 is solved around: states on the mesh and the torque sequence.
struct Guess {
  std::vector<double> iw, zeta, gamma, energy;  // (N+1)
  std::vector<double> torque;                   // (N)
};

/// The reference path gamma*, gamma*' (N each); the outer loop replaces it with the flown gamma.
struct Reference {
  std::vector<double> gamma, gamma_rate;
};

/// The tight tube around gamma (N+1 each) after the last P2 solve.
struct Tube {
  std::vector<double> lo, hi;
};

/// Checks the boundary conditions and the mesh size; returns the uniform mesh's step count.
long checkPlannerInputs(const PlannerContext& c, const Path& path);

/// Builds the DC split of f (the table, or per-step splits) and records its report and time.
std::unique_ptr<DcDecomposition> buildDcSplit(const PlannerContext& c, PlanResult* res);

/// tau that trims f(alpha, E, tau) = target with T <= T_bar (f grows with tau); NaN if none does.
double trimTau(const AircraftParams& p, double alpha, double energy, double target);

/// The feasible alpha interval of |alpha_e| <= alpha_e_max, the fit range and Table I that contains
/// (or is nearest to) alpha_ref; false if there is none.
bool alphaBounds(const AircraftParams& p, const DcDecomposition& dc, double alpha_e_max, double energy, double tau,
                 double alpha_ref, double* lo, double* hi);

/// P1 along gamma*, with tau_0, tau_1 fixed to the initial trim and the tilt-aware start ramp when set.
SpeedProfileResult solveP1(const PlannerContext& c, const PathSamples& ps, const Reference& ref);

/// The path, its mesh and the P1 profile on it.
struct MeshedP1 {
  std::vector<double> mesh;
  PathSamples ps;
  SpeedProfileResult p1;
};

/// The largest step the graded mesh allows at arc length s, sized from P1's profile on `coarse`:
/// min(uniform step, c m E / |f'|, c_E E / a_max) at the coarse trim (see docs/paper-notes.md,
/// 'Low-speed stiffness').
std::function<double(double)> gradedStepBound(const PlannerContext& c, const DcDecomposition& dc,
                                              const MeshedP1& coarse, double uniform_step);

/// P1 on the uniform mesh of `steps` steps, then on the mesh graded from that profile; records the
/// mesh and P1 in res. Returns false (res filled) when P1 is not usable.
bool solveP1OnGradedMesh(const PlannerContext& c, const Path& path, const DcDecomposition& dc, long steps,
                         MeshedP1* out, PlanResult* res);

/// P1 again on the updated reference of outer iteration `outer` > 1; false (res filled) if not usable.
bool resolveP1(const PlannerContext& c, const Reference& ref, int outer, MeshedP1* m, PlanResult* res);

/// max over k < n of |a_k - b_k|, n the shorter length: the gamma deviation of the loops' tests.
double maxDeviation(const std::vector<double>& a, const std::vector<double>& b);

/// Steps the guess through (29)-(31) from the boundary conditions, with torque(k, iw_k, zeta_k) on
/// step k; with loop.update_energy, E follows (39) too.
void rolloutGuess(const PlannerContext& c, const PathSamples& ps, const std::vector<double>& tau,
                  const std::function<double(size_t, double, double)>& torque, bool update_energy, Guess* g);

/// The initial guess's trim, and the untrimmed stretch named for diagnoses (empty if every step trims).
struct InitialGuess {
  TrimResult trim;
  std::string trim_note;
  std::vector<double> energy;  // (N + 1) and
  std::vector<double> tau;     // (N): the E_k and tau_k the trim's alpha intervals were found at
};

/// The initial feasible guess: the trim alpha of each step, a tilt tracker on the trim's i_w, and one
/// rollout with it (see docs/paper-notes.md, 'Initial guess'). `guess->energy` must hold P1's E.
/// False (res filled) if a step has no alpha within the bounds.
bool initialGuess(const PlannerContext& c, const DcDecomposition& dc, const PathSamples& ps,
                  const std::vector<double>& tau, const Reference& ref, Guess* guess, InitialGuess* out,
                  PlanResult* res);

/// What setUpTube keeps between the inner iterations of one outer iteration, where tau stays fixed and E
/// too unless loop.update_energy: each step's DC pair, remade only when its E_k changes, and the alpha
/// interval of the alpha_e bound, found again only when E_k or tau_k changes or the guess's alpha leaves it.
struct TubeSetUpCache {
  std::vector<DcPair> pairs;   // (N)
  std::vector<double> energy;  // (N) the E_k each pair was made for; -1: none yet
  // (N each) the interval alphaBounds found, and the E_k and tau_k it was found at (-1: none). Walking it
  // out again from another alpha inside it (~100 evaluations a step) ends at the same edges, up to the
  // bisection's rounding and to structure finer than the walk's 0.25 deg step, which it resolves neither way
  std::vector<double> alpha_lo, alpha_hi, alpha_energy, alpha_tau;
};

/// A cache for the first set-up of an outer iteration, holding the trim's alpha intervals and the E and tau
/// they were found at (empty if `ig` has no n steps).
TubeSetUpCache tubeSetUpCache(const InitialGuess& ig, size_t n);

/// The parts of P2 that stay fixed over one outer iteration, with the trim's alpha bounds.
TubeProblem tubeProblem(const PlannerContext& c, const PathSamples& ps, const std::vector<double>& tau,
                        const Reference& ref, const TrimResult& trim);

/// Sets P2 up around `guess`: its states, the alpha interval each step flies in, and the DC refits.
void setUpTube(const PlannerContext& c, const DcDecomposition& dc, const Guess& guess, TubeSetUpCache* cache,
               TubeProblem* tp, PlanResult* res);

/// The inner loop of outer iteration `outer`: P2 solves, each followed by the tight tube and a rollout
/// of its torque, until the tube is narrower than loop.eps_tube. False (res filled) if a solve fails.
bool innerLoop(const PlannerContext& c, const DcDecomposition& dc, const PathSamples& ps, const Reference& ref,
               const InitialGuess& ig, int outer, TubeProblem* tp, Guess* guess, Tube* tube, PlanResult* res);

/// The outer test: records max|gamma* - gamma| and returns true when it is within loop.eps_outer.
bool outerConverged(const PlannerContext& c, const Reference& ref, const Guess& guess, PlanResult* res);

/// gamma* <- gamma and gamma*' from its differences (Algorithm 1's outer update).
void updateReference(const PathSamples& ps, const Guess& guess, Reference* ref);

/// Thrust, speed and time from the guess (26)-(27): the plan and its extremes in res.
void reconstructPlan(const PlannerContext& c, const PathSamples& ps, const std::vector<double>& tau,
                     const Reference& ref, const Guess& guess, const Tube& tube, PlanResult* res);

/// The plan's status from the iterations and the final tube width.
void finalStatus(const PlannerContext& c, PlanResult* res);

/// The plan's extremes in res: altitude drop and gain from the start, max |alpha_e|, max T, and t_f.
void planExtremes(PlanResult* res);

}  // namespace tiltwing
