// The samples of a Monte Carlo batch: each sample's wind and model error drawn from the scenario's
// distributions with a seed derived from the batch seed and the sample's index alone, so a sample is
// the same whichever thread, job or sample range flies it.
#pragma once

#include <cstdint>

#include "eval/batch_settings.h"
#include "sim/model_perturbation.h"
#include "sim/wind.h"

namespace tiltwing {

/// splitmix64 (Steele, Lea and Flood 2014): the increment and the output mix of state `x`, a
/// bijection of 64-bit words whose outputs for consecutive inputs look independent.
uint64_t splitmix64(uint64_t x);

/// Seed of sample `index` of a batch seeded with `batch_seed`.
uint64_t sampleSeed(uint64_t batch_seed, uint64_t index);

/// Draw `k` of the uniform stream `stream` in [0, 1), with 53 random bits.
double unitDraw(uint64_t stream, uint64_t k);

/// A draw of `d` from stream `stream` (a fixed distribution uses no draw).
double drawFrom(const Distribution& d, uint64_t stream);

/// One sample: its index, its seed and what it flies in.
struct BatchSample {
  long index = 0;
  uint64_t seed = 0;
  WindSettings wind;               // the scenario's wind with this sample's gust and turbulence
  ModelPerturbation perturbation;  // this sample's model error
};

/// Sample `index` of a batch: `base` is the scenario's wind. Each drawn quantity has its own stream
/// (seeded from the sample's seed and the quantity), so changing one distribution in a scenario
/// leaves every other quantity's draws as they were.
BatchSample drawSample(const BatchSettings& b, const WindSettings& base, uint64_t batch_seed, long index);

}  // namespace tiltwing
