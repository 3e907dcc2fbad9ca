// Settings of `tiltwing batch` and `tiltwing tune` (scenario sections `batch` and `tune`,
// eval/scenario_batch.cpp): the distributions a Monte Carlo campaign draws its samples from.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/tracking_controller.h"

namespace tiltwing {

/// A scalar distribution. Written in a scenario as a plain number (fixed), {uniform: [lo, hi]},
/// {normal: [mean, sigma]} (truncated at 3 sigma), {choice: [a, b, ...]} (equally likely), and for
/// factors also {uniform_pct: P} (1 +- P%) and {normal_pct: P} (mean 1, sigma P%).
struct Distribution {
  enum class Kind { Fixed, Uniform, Normal, Choice };
  Kind kind = Kind::Fixed;
  double a = 0;                  // fixed value; uniform lower bound; normal mean
  double b = 0;                  // uniform upper bound; normal sigma
  std::vector<double> choices;   // choice: the values

  static Distribution fixed(double v) { return {Kind::Fixed, v, v, {}}; }
  /// Smallest and largest value a draw can take.
  double lowest() const;
  double highest() const;
  /// "uniform [2, 8]", "normal 1 sigma 0.05", "choice {-90, 90}" or "3".
  std::string describe() const;
};

/// The 1 - cosine gust of each sample (wind model one_minus_cosine), replacing the scenario's.
struct GustDistribution {
  bool enabled = false;           // batch.gust given
  Distribution amplitude_mps;     // peak speed A [m/s] (required)
  Distribution gradient_length_m; // H [m]; default: the scenario's gust, else 30 m
  Distribution start_m;           // x of the gust edge [m]; default: the scenario's gust, else 100 m
  Distribution direction_deg;     // from +x, positive up; default: the scenario's gust, else 90 (updraft)
};

/// Dryden turbulence of each sample, replacing the scenario's intensity and seed (its other
/// settings, e.g. height_agl_m, are kept).
struct TurbulenceDistribution {
  bool enabled = false;           // batch.turbulence given
  Distribution w20_mps;           // wind speed at 20 ft [m/s] (or intensity: light | moderate | severe)
  bool seed_per_sample = true;    // seed: per_sample (derived from the sample's seed) or a fixed number
  uint64_t seed = 1;              // the fixed seed when not per sample
};

/// Model error of each sample: factors on the nominal aircraft (sim/model_perturbation.h).
struct PerturbationDistribution {
  Distribution mass = Distribution::fixed(1);
  Distribution wing_inertia = Distribution::fixed(1);
  Distribution lift = Distribution::fixed(1);          // C_L (b0, b1)
  Distribution drag = Distribution::fixed(1);          // C_D (a0, a1, a2)
  Distribution thrust_limit = Distribution::fixed(1);  // T_bar (the thrust actuator's ctrlrange)
};

/// Section `batch`.
struct BatchSettings {
  bool present = false;                       // the scenario has a batch section
  long samples = 100;                         // default of --samples
  uint64_t seed = 1;                          // default of --seed
  std::vector<ControllerType> controllers;    // default of --controllers; empty: the scenario's controller
  GustDistribution gust;
  TurbulenceDistribution turbulence;
  PerturbationDistribution perturb;
  double tube_band_deg = 5;                   // containment band: planned tube widened by +- this [deg]
  double tube_min_speed_mps = 5;              // the band is judged where the planned speed is at least this
  double trace_hz = 10;                       // altitude traces kept for the overlay figure [Hz]
};

/// Section `tune`: tuning the tvlqr weights (eval/controller_tuner.h).
struct TuneSettings {
  long samples = 16;                          // gust samples of the objective (common random numbers);
                                              // 8 over-fitted forward_gusts (docs/evaluation.md)
  uint64_t seed = 1;                          // their batch seed (samples 0..samples-1 of the batch)
  long validation_samples = 32;               // fresh samples (after the tuning ones) to check the result
  std::string algorithm = "bobyqa";           // bobyqa (LN_BOBYQA) | cobyla (LN_COBYLA)
  int max_evaluations = 60;                   // objective evaluations (each designs and flies all samples)
  double range_factor = 4;                    // each weight searched within [w / f, w f], in log space
  std::vector<std::string> weights = {"along_m", "cross_m", "speed_mps", "normal_speed_mps",
                                      "iw_deg", "iw_rate_dps", "thrust_N", "torque_Nm"};  // tuned ones
  std::map<std::string, double> cost = {      // cost = mean over samples of sum (metric / scale)^2,
                                              // metrics of eval/batch_metrics.h (magnitudes)
      {"max_alt_dev_m", 2}, {"rms_path_dev_m", 1}, {"max_speed_err_mps", 1}, {"final_speed_err_mps", 0.5}};
  double failure_cost = 100;                  // added for a sample whose simulation does not finish
};

/// Names of the TrackingWeights fields, in their declaration order.
const std::vector<std::string>& trackingWeightNames();

/// The TrackingWeights field called `name`, or null if there is none.
double* trackingWeight(TrackingWeights* w, const std::string& name);

}  // namespace tiltwing
