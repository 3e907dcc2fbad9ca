// Fast approximate anti-aliasing (FXAA-style) of an RGB24 frame on the CPU: a post-process that finds
// aliased geometry edges by their luma contrast, walks along each to the ends of its staircase step,
// and blends each edge pixel with its neighbour across the edge by the area the ideal line would cover. On llvmpipe it costs a fraction of
// what multisampling costs (measured in bench/render_bench.cpp), so a 720p video keeps real time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tiltwing {

/// Settings of the filter; the defaults are FXAA 3.11's default preset (its high-quality one: 1/8, 1/16).
struct FxaaSettings {
  double edge_threshold = 1.0 / 6;       // local contrast below this share of the brightest luma is not an edge
  double edge_threshold_min = 1.0 / 12;  // nor is contrast below this (share of 255): keeps dark noise
  double subpixel = 0.75;                // strength of the blend of one-pixel features (0 off .. 1)
};

/// A pixel rectangle: left, bottom, width, height (OpenGL's convention, rows bottom-up).
struct PixelRect {
  int left = 0, bottom = 0, width = 0, height = 0;
};

/// The filter for frames of one size; allocates its scratch once.
class Fxaa {
 public:
  /// For width x height RGB24 frames.
  Fxaa(int width, int height, const FxaaSettings& s = {});
  /// Anti-aliases the pixels of `region` in place (rows of `rgb` bottom-up or top-down alike);
  /// reads one pixel around the region, clamped at the frame's border.
  void apply(std::uint8_t* rgb, const PixelRect& region);
  /// Number of pixels the last apply() treated as edge pixels (blended with a neighbour).
  long lastEdgePixels() const { return edges_; }

 private:
  static constexpr int kReach = 28;  // farthest luma the edge walk reads from a pixel [px]
  int w_, h_;
  FxaaSettings s_;
  std::vector<std::uint8_t> luma_;  // (w x h) luma of the input
  std::vector<size_t> edge_at_;           // (edges) pixel index of each changed pixel
  std::vector<std::uint8_t> edge_rgb_;    // (edges x 3) its new colour
  long edges_ = 0;
};

}  // namespace tiltwing
