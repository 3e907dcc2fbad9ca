// Wind in the vertical plane (world frame: x forward, z up): a constant wind, a discrete
// "1 - cosine" gust and Dryden turbulence (MIL-F-8785C, low-altitude form). Deterministic for a seed.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace tiltwing {

/// Discrete gust fixed to the ground: w = A/2 (1 - cos(pi p / H)) for 0 <= p <= 2H, where the
/// penetration p = x - start is how far the aircraft has flown into it (FAR 25.341 shape).
struct GustSettings {
  bool enabled = false;
  double amplitude_mps = 5;        // A, peak speed [m/s]
  double gradient_length_m = 30;   // H, distance from gust edge to peak [m]
  double start_m = 100;            // x of the gust edge [m]
  double direction_deg = 90;       // direction of the gust velocity from +x, positive up (90: updraft)
};

/// Dryden turbulence, MIL-F-8785C low-altitude form (10 ft < h < 1000 ft): horizontal u and vertical w.
struct DrydenSettings {
  bool enabled = false;
  double w20_mps = 7.7;            // wind speed at 20 ft: 7.7 light (15 kt), 15.4 moderate, 23.2 severe
  uint64_t seed = 1;               // the noise sequence; same seed and trajectory, same turbulence
  double height_agl_m = 30;        // height above ground of altitude 0 (the model's ground is 30 m below)
  double sample_hz = 100;          // rate of the turbulence samples, linearly interpolated in between
  double min_speed_mps = 1;        // airspeed floor for the time scales L/V (the form assumes forward flight)
};

/// Every wind component; they add up.
struct WindSettings {
  double constant_mps[2] = {0, 0};  // steady wind (x, z) [m/s]; -5 0 is a 5 m/s headwind
  GustSettings gust;
  DrydenSettings dryden;
};

/// One-line description for logs and summary.json, e.g. "calm" or "gust 5 m/s up at x = 150 m".
std::string describeWind(const WindSettings& w);

/// 1 - cosine gust speed at penetration p [m] for amplitude a [m/s] and gradient length h [m].
double oneMinusCosineGust(double penetration, double amplitude, double gradient_length);

/// Dryden intensities and scale lengths.
struct DrydenScales {
  double sigma_u = 0, sigma_w = 0;    // intensities [m/s]
  double length_u = 0, length_w = 0;  // scale lengths [m]
};

/// Dryden scales at height h [m] for wind speed w20 [m/s] at 20 ft (MIL-F-8785C low altitude).
DrydenScales drydenLowAltitude(double height_m, double w20_mps);

/// Dryden turbulence generator: u with 1/(1 + tau_u s), w with (1 + sqrt3 tau_w s)/(1 + tau_w s)^2,
/// tau = L/V, discretised exactly so the samples have the stationary variances sigma^2 for any step.
class DrydenTurbulence {
 public:
  explicit DrydenTurbulence(uint64_t seed);
  /// Restarts the noise sequence and draws the filter states from their stationary distribution.
  void reset();
  /// Advances the filters by dt [s] with the current time scales tau_u, tau_w [s].
  void step(double dt, double tau_u, double tau_w);
  /// Unit-variance outputs of the u and w filters (scale by sigma_u, sigma_w).
  double u() const { return xu_; }
  double w() const;

 private:
  double normal();
  uint64_t seed_;
  std::mt19937_64 rng_;
  double xu_ = 0, xw_[2] = {0, 0};   // filter states: u, and the two w cascade stages
};

/// The wind field of a scenario at time t and position (x, altitude).
class WindField {
 public:
  explicit WindField(const WindSettings& s);
  /// Restarts the turbulence at time t0 (airspeed [m/s] and altitude [m] set the first time scales).
  void reset(double t0, double airspeed, double altitude);
  /// Generates turbulence samples up to time t (call before each step; t must not decrease).
  void update(double t, double airspeed, double altitude);
  /// Wind velocity out[2] (x, z) [m/s] at time t (within the updated span) and position (x, altitude).
  void velocity(double t, double x, double altitude, double out[2]) const;
  /// True when every component is zero.
  bool calm() const;
  const WindSettings& settings() const { return s_; }

 private:
  void drawSample(double airspeed, double altitude, double out[2]);
  WindSettings s_;
  DrydenTurbulence dryden_;
  double gust_dir_[2] = {0, 1};
  double dt_sample_ = 0.01;
  double t0_ = 0;                           // time of sample 0
  long k_ = 0;                              // current sample index: t_k = t0 + k dt_sample
  double t_k_ = 0;                          // time of sample k
  double sample_k_[2] = {0, 0}, sample_k1_[2] = {0, 0};  // turbulence at t_k and t_k + dt_sample
};

}  // namespace tiltwing
