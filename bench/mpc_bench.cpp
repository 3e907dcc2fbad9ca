// The mpc controller's cost next to tvlqr's, in one run: a full simulation of a plan (calm air) under
// tvlqr and under the mpc with each of its two horizon solvers, interleaved over rounds, with the mpc's solve times (mean, p99, max per update), its iteration
// and fallback counts, and each run's real-time factor.
//   mpc_bench PLAN.csv [rounds] [horizon_s] [update_hz]   (defaults: 3 rounds, sim/mpc_settings.h)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "planner/plan_csv.h"
#include "sim/aircraft_loader.h"
#include "sim/mujoco_messages.h"
#include "sim/simulator.h"

namespace tw = tiltwing;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mpc_bench PLAN.csv [rounds] [horizon_s] [update_hz]\n");
    return 2;
  }
  const tw::Plan plan = tw::readPlanCsv(argv[1]);
  const int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const std::string path = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";
  tw::MujocoMessageGuard messages;
  const tw::UniqueMjModel m = tw::loadModel(path);
  const tw::AircraftParams p = tw::readAircraftParams(m.get(), path);
  tw::SimSettings s;
  tw::ControllerSettings lqr, structured, riccati;
  structured.type.name = riccati.type.name = "mpc";
  riccati.mpc.solver = tw::MpcSolver::Riccati;
  for (tw::ControllerSettings* c : {&structured, &riccati}) {
    if (argc > 3) c->mpc.horizon_s = std::atof(argv[3]);
    if (argc > 4) c->mpc.update_hz = std::atof(argv[4]);
  }

  // the machine may be shared: alternate the three and keep each one's best round
  struct Entry {
    const char* name;
    const tw::ControllerSettings* settings;
    tw::TrackingMetrics best;
  };
  Entry entries[] = {{"tvlqr", &lqr, {}}, {"mpc", &structured, {}}, {"mpc/riccati", &riccati, {}}};
  for (int r = 0; r < rounds; ++r) {
    for (Entry& e : entries) {
      const tw::SimResult a = tw::simulate(m.get(), p, plan, s, {}, *e.settings);
      if (a.status != tw::SimStatus::Ok) {
        std::fprintf(stderr, "mpc_bench: simulation under %s failed: %s\n", e.name, a.message.c_str());
        return 1;
      }
      if (a.metrics.real_time_factor > e.best.real_time_factor) e.best = a.metrics;
    }
  }
  std::printf("tiltwing mpc bench: %s, %.1f s simulated, calm air (best of %d alternating rounds)\n", argv[1],
              entries[0].best.duration_s, rounds);
  std::printf("  mpc: horizon %.2f s, %.0f Hz updates; solver structured (planner's IPM) or riccati (its own)\n",
              structured.mpc.horizon_s, structured.mpc.update_hz);
  for (const Entry& e : entries) {
    const tw::TrackingMetrics& q = e.best;
    std::printf("  %-12s %7.1fx real time  wall time vs tvlqr %5.2f  max alt dev %.3f mm  max V err %.4f m/s",
                e.name, q.real_time_factor, entries[0].best.real_time_factor / q.real_time_factor,
                1e3 * q.max_alt_dev_m, q.max_speed_err_mps);
    if (q.mpc_solves > 0) {
      std::printf("\n  %-12s %ld solves: mean %.3f ms, p99 %.3f ms, max %.3f ms, %.1f iterations, %ld fallbacks, "
                  "limits active in %.1f%%",
                  "", q.mpc_solves, q.mpc_solve_mean_ms, q.mpc_solve_p99_ms, q.mpc_solve_max_ms, q.mpc_iterations_mean,
                  q.mpc_fallbacks, 100 * q.mpc_active_fraction);
    }
    std::printf("\n");
  }
  std::printf("  targets: mean <= 10 ms, p99 <= 25 ms, mpc >= 2x real time\n");
  return messages.warningCount() > 0 ? 1 : 0;
}
