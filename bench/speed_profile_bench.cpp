// P1 backends' wall and CPU time on the level forward problem (0.5 -> 40 m/s over 500 m) for
// N = 1000, 8000 and 10000 steps: CLP and IPOPT at w_t = 0, IPOPT and the cutting plane at w_t = 0.05.
// Usage: speed_profile_bench [N ...]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "planner/speed_profile.h"

namespace {

using namespace tiltwing;
using Solver = SpeedProfileSettings::Solver;

void timeSolve(const char* label, const SpeedProfileProblem& prob, Solver solver, double time_weight) {
  SpeedProfileSettings s;
  s.solver = solver;
  s.time_weight = time_weight;
  s.v_min = 0.5;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  const SpeedProfileResult r = solveSpeedProfile(AircraftParams{}, prob, s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf("  %-22s %-9s objective %.9f, %.3f s (cpu %.3f), %d iterations\n", label, toString(r.status),
              r.objective, wall, cpu, r.iterations);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes = {1000, 8000, 10000};
  if (argc > 1) sizes.clear();
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  for (int n : sizes) {
    SpeedProfileProblem prob;
    prob.delta.assign(n, 500.0 / n);
    prob.gamma.assign(n, 0.0);
    prob.gamma_rate.assign(n, 0.0);
    prob.e0 = 0.25;
    prob.ef = 1600;
    std::printf("N = %d\n", n);
    timeSolve("CLP, w_t = 0", prob, Solver::Clp, 0);
    timeSolve("IPOPT, w_t = 0", prob, Solver::Ipopt, 0);
    timeSolve("IPOPT, w_t = 0.05", prob, Solver::Ipopt, 0.05);
    timeSolve("cutting plane, 0.05", prob, Solver::CuttingPlane, 0.05);
  }
  return 0;
}
