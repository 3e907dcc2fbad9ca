// Path discretisation (24)-(25) against analytic paths.
#include <cmath>

#include <gtest/gtest.h>

#include "planner/path.h"

namespace tiltwing {
namespace {

std::vector<double> uniform(double len, int n) {
  std::vector<double> m(n + 1);
  for (int k = 0; k <= n; ++k) m[k] = len * k / n;
  return m;
}

TEST(Path, LevelPathHasZeroAngles) {
  PathSpec spec;
  spec.length_m = 500;
  Path path(spec);
  EXPECT_DOUBLE_EQ(path.length(), 500);
  const PathSamples ps = discretisePath(path, uniform(500, 1000));
  ASSERT_EQ(ps.gamma.size(), 1000u);
  for (size_t k = 0; k < ps.gamma.size(); ++k) {
    EXPECT_EQ(ps.gamma[k], 0);
    EXPECT_EQ(ps.gamma_rate[k], 0);
    EXPECT_NEAR(ps.delta[k], 0.5, 1e-12);
  }
  EXPECT_NEAR(ps.x.back(), 500, 1e-9);
}

TEST(Path, ConstantClimbHasItsAngleAndArcLength) {
  PathSpec spec;
  spec.type = PathSpec::Type::Segments;
  spec.segments = {{400, 10}};
  Path path(spec);
  const double g = 10 * M_PI / 180;
  EXPECT_NEAR(path.length(), 400 / std::cos(g), 1e-6);
  const PathSamples ps = discretisePath(path, uniform(path.length(), 200));
  for (double gk : ps.gamma) EXPECT_NEAR(gk, g, 1e-9);
  EXPECT_NEAR(ps.alt.back(), 400 * std::tan(g), 1e-6);
}

TEST(Path, CosineClimbMatchesAnalyticSlopeAndCurvature) {
  // h(x) = H (1 - cos(pi x / 2X)): slope angle atan(H k sin(kx)), k = pi / 2X
  PathSpec spec;
  spec.type = PathSpec::Type::CosineClimb;
  spec.climb_height_m = 200;
  spec.climb_length_m = 500;
  Path path(spec);
  // arc length by an independent fine Simpson rule
  const double k = M_PI / 1000;
  auto ds = [&](double x) { const double sl = 200 * k * std::sin(k * x); return std::sqrt(1 + sl * sl); };
  double s_ref = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double a = 500.0 * i / n, b = 500.0 * (i + 1) / n;
    s_ref += (b - a) / 6 * (ds(a) + 4 * ds(0.5 * (a + b)) + ds(b));
  }
  EXPECT_NEAR(path.length(), s_ref, 1e-6 * s_ref);
  const int N = 2000;
  const PathSamples ps = discretisePath(path, uniform(path.length(), N));
  for (int i = 1; i < N - 1; i += 97) {
    const double xm = 0.5 * (ps.x[i] + ps.x[i + 1]);
    EXPECT_NEAR(ps.gamma[i], std::atan(200 * k * std::sin(k * xm)), 2e-6);
    // gamma' = d gamma / ds = h'' / (1 + h'^2)^(3/2)
    const double xe = ps.x[i + 1];
    const double h1 = 200 * k * std::sin(k * xe), h2 = 200 * k * k * std::cos(k * xe);
    EXPECT_NEAR(ps.gamma_rate[i], h2 / std::pow(1 + h1 * h1, 1.5), 2e-5);
  }
  EXPECT_NEAR(ps.alt.back(), 200, 1e-9);
  EXPECT_EQ(ps.gamma_rate[N - 1], ps.gamma_rate[N - 2]);  // (25), last step
}

TEST(Path, EasedClimbMatchesAnalyticSlopeAndCurvature) {
  // h(x) = H (u - sin(pi u) / pi), u = x / X: slope (H/X)(1 - cos(pi u)), curvature zero at both ends
  PathSpec spec;
  spec.type = PathSpec::Type::EasedClimb;
  spec.climb_height_m = 180;
  spec.climb_length_m = 600;
  Path path(spec);
  const double H = 180, X = 600;
  auto slope = [&](double x) { return H / X * (1 - std::cos(M_PI * x / X)); };
  auto curv = [&](double x) { return H * M_PI / (X * X) * std::sin(M_PI * x / X); };
  auto ds = [&](double x) { return std::sqrt(1 + slope(x) * slope(x)); };
  double s_ref = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double a = X * i / n, b = X * (i + 1) / n;
    s_ref += (b - a) / 6 * (ds(a) + 4 * ds(0.5 * (a + b)) + ds(b));
  }
  EXPECT_NEAR(path.length(), s_ref, 1e-6 * s_ref);
  EXPECT_NEAR(path.altitude(X), H, 1e-9);
  EXPECT_NEAR(path.altitude(X / 2), H * (0.5 - 1 / M_PI), 1e-9);
  EXPECT_NEAR(path.slopeAngle(0), 0, 1e-12);
  EXPECT_NEAR(path.slopeAngle(X), std::atan(2 * H / X), 1e-9);
  const int N = 2000;
  const PathSamples ps = discretisePath(path, uniform(path.length(), N));
  for (int i = 1; i < N - 1; i += 97) {
    const double xm = 0.5 * (ps.x[i] + ps.x[i + 1]);
    EXPECT_NEAR(ps.gamma[i], std::atan(slope(xm)), 2e-6);
    const double xe = ps.x[i + 1];
    EXPECT_NEAR(ps.gamma_rate[i], curv(xe) / std::pow(1 + slope(xe) * slope(xe), 1.5), 2e-5);
  }
  EXPECT_NEAR(ps.gamma_rate[0], 0, 1e-4);  // no curvature at the start: the climb is eased in
}

TEST(Path, EasedClimbTooSteepIsRejected) {
  PathSpec spec;
  spec.type = PathSpec::Type::EasedClimb;
  spec.climb_height_m = 6000;  // final slope 2H/X = 24: 87.6 deg, beyond the 85 deg the path accepts
  spec.climb_length_m = 500;
  EXPECT_THROW(Path{spec}, PathError);
}

TEST(Path, PolylineThatDoublesBackIsRejected) {
  PathSpec spec;
  spec.type = PathSpec::Type::Polyline;
  spec.way_x = {0, 100, 80};
  spec.way_alt = {0, 0, 10};
  EXPECT_THROW(Path{spec}, PathError);
}

TEST(Path, CrossTrackIsSignedDistance) {
  PathSpec spec;
  spec.type = PathSpec::Type::Segments;
  spec.segments = {{100, 0}, {100, 45}};
  Path path(spec);
  double s = 0;
  EXPECT_NEAR(path.crossTrack(50, 3, &s), 3, 1e-9);
  EXPECT_NEAR(s, 50, 1e-6);
  EXPECT_NEAR(path.crossTrack(50, -2), -2, 1e-9);
  // a point above the 45-degree leg
  EXPECT_NEAR(path.crossTrack(150, 50 + std::sqrt(2.0)), 1.0, 1e-6);
}

TEST(Path, SmoothPolylineIsMonotoneBetweenWaypoints) {
  PathSpec spec;
  spec.type = PathSpec::Type::Polyline;
  spec.way_x = {0, 100, 200, 300};
  spec.way_alt = {0, 0, 50, 50};
  spec.smooth = true;
  Path path(spec);
  double prev = path.altitude(0);
  for (double x = 0; x <= 300; x += 0.5) {
    const double a = path.altitude(x);
    EXPECT_GE(a, prev - 1e-12);
    EXPECT_LE(a, 50 + 1e-12);
    prev = a;
  }
}

}  // namespace
}  // namespace tiltwing
