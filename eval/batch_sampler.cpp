#include "eval/batch_sampler.h"

#include <algorithm>
#include <cmath>

namespace tiltwing {

namespace {

constexpr uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

// one stream per drawn quantity; the numbers are part of the batch's definition: never renumber
enum Stream : uint64_t {
  kGustAmplitude = 1,
  kGustLength = 2,
  kGustStart = 3,
  kGustDirection = 4,
  kTurbulenceW20 = 5,
  kTurbulenceSeed = 6,
  kMass = 7,
  kWingInertia = 8,
  kLift = 9,
  kDrag = 10,
  kThrustLimit = 11,
};

uint64_t streamOf(uint64_t sample_seed, Stream s) { return splitmix64(sample_seed ^ splitmix64(kGolden * s)); }

}  // namespace

uint64_t splitmix64(uint64_t x) {
  uint64_t z = x + kGolden;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

uint64_t sampleSeed(uint64_t batch_seed, uint64_t index) { return splitmix64(splitmix64(batch_seed) + index); }

double unitDraw(uint64_t stream, uint64_t k) {
  return static_cast<double>(splitmix64(stream + kGolden * k) >> 11) * 0x1.0p-53;
}

double drawFrom(const Distribution& d, uint64_t stream) {
  switch (d.kind) {
    case Distribution::Kind::Fixed: return d.a;
    case Distribution::Kind::Uniform: return d.a + (d.b - d.a) * unitDraw(stream, 0);
    case Distribution::Kind::Choice: {
      const size_t n = d.choices.size();
      return d.choices[std::min(n - 1, static_cast<size_t>(unitDraw(stream, 0) * n))];
    }
    case Distribution::Kind::Normal: {
      // Box-Muller, rejecting beyond 3 sigma so the support is the one validated at load time
      double z = 0;
      for (uint64_t k = 0; k < 200; k += 2) {
        const double u1 = unitDraw(stream, k), u2 = unitDraw(stream, k + 1);
        z = std::sqrt(-2 * std::log1p(-u1)) * std::cos(2 * M_PI * u2);
        if (std::fabs(z) <= 3) break;
      }
      return d.a + d.b * std::clamp(z, -3.0, 3.0);
    }
  }
  return d.a;
}

BatchSample drawSample(const BatchSettings& b, const WindSettings& base, uint64_t batch_seed, long index) {
  BatchSample s;
  s.index = index;
  s.seed = sampleSeed(batch_seed, static_cast<uint64_t>(index));
  s.wind = base;
  if (b.gust.enabled) {
    GustSettings& g = s.wind.gust;
    g.enabled = true;
    g.amplitude_mps = drawFrom(b.gust.amplitude_mps, streamOf(s.seed, kGustAmplitude));
    g.gradient_length_m = drawFrom(b.gust.gradient_length_m, streamOf(s.seed, kGustLength));
    g.start_m = drawFrom(b.gust.start_m, streamOf(s.seed, kGustStart));
    g.direction_deg = drawFrom(b.gust.direction_deg, streamOf(s.seed, kGustDirection));
  }
  if (b.turbulence.enabled) {
    DrydenSettings& d = s.wind.dryden;
    d.enabled = true;
    d.w20_mps = drawFrom(b.turbulence.w20_mps, streamOf(s.seed, kTurbulenceW20));
    // 53 bits, so the seed can be written back into a scenario (whole numbers up to 2^53)
    d.seed = b.turbulence.seed_per_sample ? splitmix64(streamOf(s.seed, kTurbulenceSeed)) >> 11 : b.turbulence.seed;
  }
  const PerturbationDistribution& p = b.perturb;
  s.perturbation.mass = drawFrom(p.mass, streamOf(s.seed, kMass));
  s.perturbation.wing_inertia = drawFrom(p.wing_inertia, streamOf(s.seed, kWingInertia));
  s.perturbation.lift = drawFrom(p.lift, streamOf(s.seed, kLift));
  s.perturbation.drag = drawFrom(p.drag, streamOf(s.seed, kDrag));
  s.perturbation.thrust_limit = drawFrom(p.thrust_limit, streamOf(s.seed, kThrustLimit));
  return s;
}

}  // namespace tiltwing
