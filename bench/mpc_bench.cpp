// The mpc controller's cost next to tvlqr's, in one run: a full simulation of a plan (calm air) under
// each, interleaved over rounds, with the mpc's solve times (mean, p99, max per update), its iteration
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
  tw::ControllerSettings lqr, mpc;
  mpc.type.name = "mpc";
  if (argc > 3) mpc.mpc.horizon_s = std::atof(argv[3]);
  if (argc > 4) mpc.mpc.update_hz = std::atof(argv[4]);

  // the machine may be shared: alternate the two and keep each one's best round
  tw::TrackingMetrics best_lqr, best_mpc;
  for (int r = 0; r < rounds; ++r) {
    const tw::SimResult a = tw::simulate(m.get(), p, plan, s, {}, lqr);
    const tw::SimResult b = tw::simulate(m.get(), p, plan, s, {}, mpc);
    if (a.status != tw::SimStatus::Ok || b.status != tw::SimStatus::Ok) {
      std::fprintf(stderr, "mpc_bench: simulation failed: %s %s\n", a.message.c_str(), b.message.c_str());
      return 1;
    }
    if (a.metrics.real_time_factor > best_lqr.real_time_factor) best_lqr = a.metrics;
    if (b.metrics.real_time_factor > best_mpc.real_time_factor) best_mpc = b.metrics;
  }
  const tw::TrackingMetrics& q = best_mpc;
  std::printf("tiltwing mpc bench: %s, %.1f s simulated, calm air (best of %d alternating rounds)\n", argv[1],
              q.duration_s, rounds);
  std::printf("  mpc: horizon %.2f s, %.0f Hz updates, %ld solves: mean %.3f ms, p99 %.3f ms, max %.3f ms, "
              "%.1f iterations, %ld fallbacks, limits active in %.1f%%\n",
              mpc.mpc.horizon_s, mpc.mpc.update_hz, q.mpc_solves, q.mpc_solve_mean_ms, q.mpc_solve_p99_ms,
              q.mpc_solve_max_ms, q.mpc_iterations_mean, q.mpc_fallbacks, 100 * q.mpc_active_fraction);
  std::printf("  %-8s %8.1fx real time  design %.3f s  max alt dev %.3f m  max V err %.3f m/s\n", "tvlqr",
              best_lqr.real_time_factor, best_lqr.design_s, best_lqr.max_alt_dev_m, best_lqr.max_speed_err_mps);
  std::printf("  %-8s %8.1fx real time  design %.3f s  max alt dev %.3f m  max V err %.3f m/s\n", "mpc",
              q.real_time_factor, q.design_s, q.max_alt_dev_m, q.max_speed_err_mps);
  std::printf("  mpc / tvlqr wall time per simulated second: %.2f; targets: mean <= 10 ms, p99 <= 25 ms, "
              "mpc >= 2x real time\n",
              best_lqr.real_time_factor / q.real_time_factor);
  return messages.warningCount() > 0 ? 1 : 0;
}
