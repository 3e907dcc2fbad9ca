// Monte Carlo throughput in one run: scenarios/forward_gusts.yaml's samples flown under open_loop and
// tvlqr on 1 and on 2 worker threads, interleaved over rounds (the machine may be shared), keeping
// each case's best. Prints samples per second, the 1 -> 2 thread speed-up, and how much of a
// flight's time is the physics loop (the rest is metrics: tube lookup, cross-track distances).
//   batch_bench [samples_per_round] [rounds] [scenario]   (default 40, 3, scenarios/forward_gusts.yaml)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "eval/batch_runner.h"
#include "eval/batch_stage.h"
#include "eval/scenario.h"
#include "sim/aircraft_loader.h"

namespace tw = tiltwing;

namespace {

// the 1-minute load average, printed with each round: on a shared machine it says which rounds count
double loadAverage() {
  double l = -1;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &l) != 1) l = -1;
    std::fclose(f);
  }
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  const long samples = argc > 1 ? std::atol(argv[1]) : 40;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 3;
  const std::string file = argc > 3 ? argv[3] : std::string(TILTWING_SOURCE_DIR) + "/scenarios/forward_gusts.yaml";
  const tw::Scenario sc = tw::loadScenario(file);
  const tw::UniqueMjModel model = tw::loadModel(sc.aircraft);
  const tw::AircraftParams params = tw::readAircraftParams(model.get(), sc.aircraft);
  const std::optional<tw::NominalPlan> plan = tw::nominalPlan(sc, params, "");
  if (!plan) return 3;
  std::vector<std::unique_ptr<tw::TrackingDesign>> designs;
  tw::FlightJob job;
  for (tw::ControllerType t : {tw::ControllerType{"open_loop"}, tw::ControllerType{"tvlqr"}}) {
    tw::ControllerSettings c = sc.controller;
    c.type = t;
    designs.push_back(tw::designController(model.get(), params, plan->plan, sc, c));
    job.designs.push_back(designs.back().get());
  }
  const std::vector<tw::BatchSample> s = tw::drawSamples(sc, 1, 0, samples);
  job.nominal = model.get();
  job.params = params;
  job.sim = sc.sim;
  job.samples = &s;
  job.trace_hz = sc.batch.trace_hz;
  job.tube_min_speed_mps = sc.batch.tube_min_speed_mps;

  std::printf("batch_bench: %s, %ld samples x 2 controllers per round, %d rounds, %u hardware threads\n",
              sc.name.c_str(), samples, rounds, std::thread::hardware_concurrency());
  double best[3] = {0, 0, 0}, physics_share = 0;
  for (int r = 0; r < rounds; ++r) {
    for (int threads : {1, 2}) {
      job.threads = threads;
      const auto t0 = std::chrono::steady_clock::now();
      const auto runs = tw::flySamples(job);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = samples / wall;
      best[threads] = std::max(best[threads], rate);
      if (threads == 1) {
        double stepping = 0;
        for (const auto& per : runs) {
          for (const tw::SampleRun& run : per) stepping += run.metrics.steps / run.metrics.steps_per_s;
        }
        physics_share = std::max(physics_share, stepping / wall);
      }
      std::printf("  round %d, %d thread%s: %6.2f s, %6.2f samples/s (%6.2f simulations/s), load average %.2f\n", r + 1,
                  threads, threads > 1 ? "s" : " ", wall, rate, 2 * rate, loadAverage());
    }
  }
  std::printf("best: 1 thread %.2f samples/s, 2 threads %.2f samples/s, speed-up %.2fx; physics loop %.0f%% of a "
              "flight's wall time on 1 thread\n",
              best[1], best[2], best[2] / best[1], 100 * physics_share);
  return 0;
}
