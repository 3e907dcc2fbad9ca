#include "sim/wind.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tiltwing {

namespace {
constexpr double kFt = 0.3048;
}

std::string describeWind(const WindSettings& w) {
  std::string d;
  char buf[160];
  if (w.constant_mps[0] != 0 || w.constant_mps[1] != 0) {
    std::snprintf(buf, sizeof(buf), "constant (%g, %g) m/s", w.constant_mps[0], w.constant_mps[1]);
    d += buf;
  }
  if (w.gust.enabled) {
    std::snprintf(buf, sizeof(buf), "%s1-cosine gust %g m/s at %g deg, H = %g m, from x = %g m", d.empty() ? "" : " + ",
                  w.gust.amplitude_mps, w.gust.direction_deg, w.gust.gradient_length_m, w.gust.start_m);
    d += buf;
  }
  if (w.dryden.enabled) {
    std::snprintf(buf, sizeof(buf), "%sDryden W20 = %g m/s, seed %llu", d.empty() ? "" : " + ", w.dryden.w20_mps,
                  static_cast<unsigned long long>(w.dryden.seed));
    d += buf;
  }
  return d.empty() ? "calm" : d;
}

double oneMinusCosineGust(double p, double a, double h) {
  if (p < 0 || p > 2 * h) return 0;
  return 0.5 * a * (1 - std::cos(M_PI * p / h));
}

DrydenScales drydenLowAltitude(double height_m, double w20_mps) {
  // the form is defined in feet for 10 ft < h < 1000 ft
  const double h = std::clamp(height_m / kFt, 10.0, 1000.0);
  const double k = 0.177 + 0.000823 * h;
  DrydenScales s;
  s.length_w = h * kFt;
  s.length_u = h / std::pow(k, 1.2) * kFt;
  s.sigma_w = 0.1 * w20_mps;
  s.sigma_u = s.sigma_w / std::pow(k, 0.4);
  return s;
}

DrydenTurbulence::DrydenTurbulence(uint64_t seed) : seed_(seed), rng_(seed) { reset(); }

double DrydenTurbulence::normal() {
  // Box-Muller on the raw engine output: std::normal_distribution is not specified bit for bit
  constexpr double k = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = (static_cast<double>(rng_() >> 11) + 0.5) * k;
  const double u2 = static_cast<double>(rng_() >> 11) * k;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

void DrydenTurbulence::reset() {
  rng_.seed(seed_);
  // stationary covariances of the unit-variance filters: u: 1; w cascade: [[1/2, 1/4], [1/4, 1/4]]
  xu_ = normal();
  const double n1 = normal(), n2 = normal();
  xw_[0] = std::sqrt(0.5) * n1;
  xw_[1] = 0.25 / std::sqrt(0.5) * n1 + std::sqrt(0.125) * n2;  // Cholesky: l21 = p12/l11, l22 = sqrt(p22 - l21^2)
}

double DrydenTurbulence::w() const {
  // y = (1 + sqrt3 tau s) x2 with x2 = x1/(1 + tau s): y = sqrt3 x1 + (1 - sqrt3) x2; var(y) = 2 p11 = 1
  return std::sqrt(3.0) * xw_[0] + (1 - std::sqrt(3.0)) * xw_[1];
}

void DrydenTurbulence::step(double dt, double tau_u, double tau_w) {
  // u: exact Ornstein-Uhlenbeck step with unit stationary variance
  const double au = std::exp(-dt / tau_u);
  xu_ = au * xu_ + std::sqrt(std::max(0.0, 1 - au * au)) * normal();
  // w: x1' = (eta - x1)/tau, x2' = (x1 - x2)/tau. Phi = a [[1, 0], [r, 1]], r = dt/tau; the process
  // noise is Qd = P - Phi P Phi^T with the stationary P = [[1/2, 1/4], [1/4, 1/4]], which keeps P exact
  const double a = std::exp(-dt / tau_w), r = dt / tau_w;
  const double p11 = 0.5, p12 = 0.25, p22 = 0.25;
  const double f11 = a, f21 = a * r, f22 = a;
  // Phi P Phi^T
  const double m11 = f11 * f11 * p11;
  const double m12 = f11 * (f21 * p11 + f22 * p12);
  const double m22 = f21 * f21 * p11 + 2 * f21 * f22 * p12 + f22 * f22 * p22;
  const double q11 = p11 - m11, q12 = p12 - m12, q22 = p22 - m22;
  const double l11 = std::sqrt(std::max(q11, 0.0));
  const double l21 = l11 > 0 ? q12 / l11 : 0;
  const double l22 = std::sqrt(std::max(q22 - l21 * l21, 0.0));
  const double n1 = normal(), n2 = normal();
  const double x1 = f11 * xw_[0] + l11 * n1;
  const double x2 = f21 * xw_[0] + f22 * xw_[1] + l21 * n1 + l22 * n2;
  xw_[0] = x1;
  xw_[1] = x2;
}

WindField::WindField(const WindSettings& s) : s_(s), dryden_(s.dryden.seed) {
  const double d = s.gust.direction_deg * M_PI / 180;
  gust_dir_[0] = std::cos(d);
  gust_dir_[1] = std::sin(d);
  dt_sample_ = 1.0 / s.dryden.sample_hz;
}

bool WindField::calm() const {
  return s_.constant_mps[0] == 0 && s_.constant_mps[1] == 0 && !(s_.gust.enabled && s_.gust.amplitude_mps != 0) &&
         !(s_.dryden.enabled && s_.dryden.w20_mps != 0);
}

void WindField::drawSample(double airspeed, double altitude, double out[2]) {
  const DrydenScales sc = drydenLowAltitude(s_.dryden.height_agl_m + altitude, s_.dryden.w20_mps);
  const double v = std::max(airspeed, s_.dryden.min_speed_mps);
  dryden_.step(dt_sample_, sc.length_u / v, sc.length_w / v);
  out[0] = sc.sigma_u * dryden_.u();
  out[1] = sc.sigma_w * dryden_.w();
}

void WindField::reset(double t0, double airspeed, double altitude) {
  t0_ = t_k_ = t0;
  k_ = 0;
  sample_k_[0] = sample_k_[1] = sample_k1_[0] = sample_k1_[1] = 0;
  if (!s_.dryden.enabled) return;
  dryden_.reset();
  const DrydenScales sc = drydenLowAltitude(s_.dryden.height_agl_m + altitude, s_.dryden.w20_mps);
  sample_k_[0] = sc.sigma_u * dryden_.u();
  sample_k_[1] = sc.sigma_w * dryden_.w();
  drawSample(airspeed, altitude, sample_k1_);
}

void WindField::update(double t, double airspeed, double altitude) {
  if (!s_.dryden.enabled) return;
  // sample k+1 is drawn with the state at t_k, so the turbulence never looks ahead of the aircraft
  // sample times from an integer count, so they never drift (1e-9: a tick that lands on a sample)
  while (t >= t0_ + (k_ + 1) * dt_sample_ - 1e-9 * dt_sample_) {
    ++k_;
    t_k_ = t0_ + k_ * dt_sample_;
    sample_k_[0] = sample_k1_[0];
    sample_k_[1] = sample_k1_[1];
    drawSample(airspeed, altitude, sample_k1_);
  }
}

void WindField::velocity(double t, double x, double altitude, double out[2]) const {
  (void)altitude;
  out[0] = s_.constant_mps[0];
  out[1] = s_.constant_mps[1];
  if (s_.gust.enabled) {
    const double g = oneMinusCosineGust(x - s_.gust.start_m, s_.gust.amplitude_mps, s_.gust.gradient_length_m);
    out[0] += g * gust_dir_[0];
    out[1] += g * gust_dir_[1];
  }
  if (s_.dryden.enabled) {
    const double f = std::clamp((t - t_k_) / dt_sample_, 0.0, 1.0);
    out[0] += sample_k_[0] + f * (sample_k1_[0] - sample_k_[0]);
    out[1] += sample_k_[1] + f * (sample_k1_[1] - sample_k_[1]);
  }
}

}  // namespace tiltwing
