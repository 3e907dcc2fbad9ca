// Wind models: the 1 - cosine gust shape, the MIL-F-8785C low-altitude Dryden scales (hand values),
// the turbulence's variances and correlations, and determinism for a seed.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim/wind.h"

namespace tiltwing {
namespace {

TEST(Wind, OneMinusCosineShape) {
  EXPECT_EQ(oneMinusCosineGust(-1, 5, 30), 0);
  EXPECT_NEAR(oneMinusCosineGust(0, 5, 30), 0, 1e-15);
  EXPECT_NEAR(oneMinusCosineGust(15, 5, 30), 2.5, 1e-12);
  EXPECT_NEAR(oneMinusCosineGust(30, 5, 30), 5, 1e-12);  // peak at the gradient length
  EXPECT_NEAR(oneMinusCosineGust(45, 5, 30), 2.5, 1e-12);
  EXPECT_NEAR(oneMinusCosineGust(60, 5, 30), 0, 1e-12);
  EXPECT_EQ(oneMinusCosineGust(60.1, 5, 30), 0);
}

TEST(Wind, DrydenLowAltitudeScales) {
  // h = 30 m = 98.43 ft: L_w = h, L_u = h / (0.177 + 0.000823 h)^1.2, sigma_u = sigma_w / (...)^0.4
  const DrydenScales s = drydenLowAltitude(30, 15.4);
  EXPECT_NEAR(s.length_w, 30, 1e-9);
  EXPECT_NEAR(s.length_u, 152.464823369, 1e-6);
  EXPECT_NEAR(s.sigma_w, 1.54, 1e-12);
  EXPECT_NEAR(s.sigma_u, 1.54 * 1.71929130473, 1e-9);
  // below 10 ft the form is held at 10 ft
  const DrydenScales low = drydenLowAltitude(0, 15.4);
  EXPECT_NEAR(low.length_w, 3.048, 1e-9);
  EXPECT_NEAR(low.length_u, 23.0548006116, 1e-6);
}

// sample variance and lag correlation of a unit-variance output
void moments(const std::vector<double>& x, size_t lag, double* var, double* corr) {
  double s = 0, s2 = 0, c = 0;
  for (double v : x) {
    s += v;
    s2 += v * v;
  }
  const double mean = s / x.size();
  *var = s2 / x.size() - mean * mean;
  for (size_t i = 0; i + lag < x.size(); ++i) c += (x[i] - mean) * (x[i + lag] - mean);
  *corr = c / (x.size() - lag) / *var;
}

TEST(Wind, DrydenVariancesAndCorrelations) {
  // tau = 1 s sampled at 100 Hz for 20000 s: the stationary variance is 1 for both filters, and the
  // correlations at one scale length are exp(-1) for u and (1 - 1/2) exp(-1) for w (MIL-F-8785C)
  DrydenTurbulence d(42);
  const size_t n = 2000000;
  std::vector<double> u(n), w(n);
  for (size_t i = 0; i < n; ++i) {
    d.step(0.01, 1.0, 1.0);
    u[i] = d.u();
    w[i] = d.w();
  }
  double vu, cu, vw, cw;
  moments(u, 100, &vu, &cu);
  moments(w, 100, &vw, &cw);
  EXPECT_NEAR(vu, 1, 0.05);
  EXPECT_NEAR(vw, 1, 0.05);
  EXPECT_NEAR(cu, std::exp(-1.0), 0.03);
  EXPECT_NEAR(cw, 0.5 * std::exp(-1.0), 0.03);
}

TEST(Wind, DrydenIsDeterministicForASeed) {
  DrydenTurbulence a(7), b(7), c(8);
  for (int i = 0; i < 1000; ++i) {
    a.step(0.01, 2, 0.5);
    b.step(0.01, 2, 0.5);
    c.step(0.01, 2, 0.5);
  }
  EXPECT_EQ(a.u(), b.u());
  EXPECT_EQ(a.w(), b.w());
  EXPECT_NE(a.w(), c.w());
  a.reset();
  DrydenTurbulence fresh(7);
  EXPECT_EQ(a.u(), fresh.u());
}

TEST(Wind, FieldAddsItsComponents) {
  WindSettings s;
  s.constant_mps[0] = -3;
  s.gust.enabled = true;
  s.gust.amplitude_mps = 4;
  s.gust.start_m = 100;
  s.gust.gradient_length_m = 20;
  s.gust.direction_deg = 90;
  WindField f(s);
  f.reset(0, 10, 0);
  double w[2];
  f.velocity(3, 50, 0, w);
  EXPECT_NEAR(w[0], -3, 1e-12);
  EXPECT_NEAR(w[1], 0, 1e-12);
  f.velocity(3, 120, 0, w);
  EXPECT_NEAR(w[0], -3, 1e-12);
  EXPECT_NEAR(w[1], 4, 1e-12);
  EXPECT_FALSE(f.calm());
  EXPECT_TRUE(WindField(WindSettings{}).calm());
  EXPECT_EQ(describeWind(WindSettings{}), "calm");
}

TEST(Wind, TurbulenceIsLinearBetweenSamples) {
  WindSettings s;
  s.dryden.enabled = true;
  s.dryden.w20_mps = 15.4;
  WindField f(s);
  f.reset(0, 20, 0);
  std::vector<double> at_sample, at_mid;
  for (int i = 0; i <= 5000; ++i) {
    const double t = i * 0.002;
    f.update(t, 20, 0);
    double w[2];
    f.velocity(t, 0, 0, w);
    if (i % 5 == 0) at_sample.push_back(w[1]);
    if (i % 5 == 2) at_mid.push_back(w[1]);  // 4 ms into each 10 ms sample interval
  }
  double rms = 0;
  for (size_t k = 0; k + 1 < at_sample.size(); ++k) {
    EXPECT_NEAR(at_mid[k], 0.6 * at_sample[k] + 0.4 * at_sample[k + 1], 1e-9);
    rms += at_sample[k] * at_sample[k];
  }
  // and it is there: sigma_w = 0.1 W20
  EXPECT_GT(std::sqrt(rms / at_sample.size()), 0.3);
}

}  // namespace
}  // namespace tiltwing
