// Flies the samples of a batch on a pool of worker threads: each worker owns one Simulator (a model
// copy and an mjData, allocated once), perturbs its plant for each sample and flies it under every
// controller design. Results depend on the samples only, never on the thread count or the order.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "eval/batch_sampler.h"
#include "planner/aircraft_params.h"
#include "sim/simulator.h"
#include "sim/tube_excursion.h"

namespace tiltwing {

/// One sample flown under one controller: what a batch keeps of a SimResult.
struct SampleRun {
  SimStatus status = SimStatus::Ok;
  std::string message;              // why the flight failed, if it did
  TrackingMetrics metrics;
  TubeExcursion tube;
  std::vector<float> trace_t, trace_alt;  // altitude against time at the trace rate (overlay figure)
};

/// What a batch flies.
struct FlightJob {
  const mjModel* nominal = nullptr;             // nominal model, not modified (each worker copies it)
  AircraftParams params;                        // nominal parameters (perturbed per sample)
  SimSettings sim;                              // the physics step of the designs
  std::vector<const TrackingDesign*> designs;   // one per controller, designed on the nominal model
  const std::vector<BatchSample>* samples = nullptr;
  int threads = 0;                              // worker threads; 0: all cores
  double trace_hz = 10;                         // rate of the kept altitude traces; 0: none
  double tube_min_speed_mps = 5;                // tube excursions over rows with V_ref at least this
};

/// Worker threads for `requested` (0: the machine's cores) and `work` items: at least 1, at most work.
int workerCount(int requested, size_t work);

/// Flies every sample under every design; returns runs[design][sample]. `progress(done, total)`
/// is called on the calling thread as samples finish (total = samples). An exception in a worker
/// stops the others and is rethrown here.
std::vector<std::vector<SampleRun>> flySamples(const FlightJob& job,
                                               const std::function<void(long, long)>& progress = {});

}  // namespace tiltwing
