// The FXAA filter against an analytic reference: a frame split by a straight edge, whose exact
// anti-aliased value at each pixel is the area of the pixel on either side (computed by 32 x 32
// supersampling). Point sampling gives the aliased staircase; the filter must bring it closer to the
// exact coverage, leave flat areas and everything outside its region untouched.
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "render/fxaa.h"

namespace tiltwing {
namespace {

constexpr int kW = 160, kH = 90;
constexpr std::uint8_t kLight[3] = {230, 225, 215}, kDark[3] = {20, 40, 120};

// which side of the line through (px, py) with direction angle `deg` the point (x, y) lies on
bool below(double x, double y, double deg) {
  const double a = deg * M_PI / 180, px = 80.3, py = 44.6;
  return -(x - px) * std::sin(a) + (y - py) * std::cos(a) < 0;
}

// pixel (x, y) covers [x - 0.5, x + 0.5] x [y - 0.5, y + 0.5]
std::vector<std::uint8_t> frame(double deg, bool exact) {
  std::vector<std::uint8_t> rgb(kW * kH * 3);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      double f = below(x, y, deg) ? 1 : 0;
      if (exact) {
        int n = 0;
        for (int i = 0; i < 32; ++i) {
          for (int j = 0; j < 32; ++j) n += below(x - 0.5 + (i + 0.5) / 32, y - 0.5 + (j + 0.5) / 32, deg);
        }
        f = n / 1024.0;
      }
      for (int c = 0; c < 3; ++c) {
        rgb[(y * kW + x) * 3 + c] = static_cast<std::uint8_t>(std::lround(f * kLight[c] + (1 - f) * kDark[c]));
      }
    }
  }
  return rgb;
}

double rmsError(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  return std::sqrt(s / a.size());
}

class FxaaEdges : public ::testing::TestWithParam<double> {};

TEST_P(FxaaEdges, BringsAnAliasedEdgeCloserToItsExactCoverage) {
  const double deg = GetParam();
  const std::vector<std::uint8_t> exact = frame(deg, true), aliased = frame(deg, false);
  std::vector<std::uint8_t> filtered = aliased;
  Fxaa fxaa(kW, kH);
  fxaa.apply(filtered.data(), {0, 0, kW, kH});
  const double before = rmsError(aliased, exact), after = rmsError(filtered, exact);
  std::printf("edge at %.0f deg: RMS error to the exact coverage %.3f aliased, %.3f filtered (%ld edge pixels)\n",
              deg, before, after, fxaa.lastEdgePixels());
  // what anti-aliasing is for; FXAA typically removes a third to a half of the staircase's error
  EXPECT_LT(after, 0.8 * before);
  EXPECT_GT(fxaa.lastEdgePixels(), 0);
  // pixels two or more away from the edge are flat: copied exactly
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      bool near = false;
      for (int dy = -2; dy <= 2 && !near; ++dy) {
        for (int dx = -2; dx <= 2 && !near; ++dx) near = below(x + dx, y + dy, deg) != below(x, y, deg);
      }
      if (near) continue;
      for (int c = 0; c < 3; ++c) ASSERT_EQ(filtered[(y * kW + x) * 3 + c], aliased[(y * kW + x) * 3 + c]);
    }
  }
}

// shallow, diagonal and steep edges: the staircases FXAA is built for
INSTANTIATE_TEST_SUITE_P(Angles, FxaaEdges, ::testing::Values(8.0, 23.0, 45.0, 67.0, 81.0));

TEST(Fxaa, TouchesOnlyItsRegion) {
  const std::vector<std::uint8_t> aliased = frame(23, false);
  std::vector<std::uint8_t> filtered = aliased;
  Fxaa fxaa(kW, kH);
  const PixelRect r{40, 20, 60, 30};
  fxaa.apply(filtered.data(), r);
  int changed = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const bool inside = x >= r.left && x < r.left + r.width && y >= r.bottom && y < r.bottom + r.height;
      for (int c = 0; c < 3; ++c) {
        const bool diff = filtered[(y * kW + x) * 3 + c] != aliased[(y * kW + x) * 3 + c];
        if (!inside) {
          ASSERT_FALSE(diff) << x << "," << y;
        }
        changed += diff;
      }
    }
  }
  EXPECT_GT(changed, 0);
}

TEST(Fxaa, LeavesAFlatFrameAlone) {
  std::vector<std::uint8_t> rgb(kW * kH * 3, 77), copy = rgb;
  Fxaa fxaa(kW, kH);
  fxaa.apply(rgb.data(), {0, 0, kW, kH});
  EXPECT_EQ(rgb, copy);
  EXPECT_EQ(fxaa.lastEdgePixels(), 0);
}

}  // namespace
}  // namespace tiltwing
