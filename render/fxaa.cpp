#include "render/fxaa.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace tiltwing {

namespace {
inline int lumaOf(const std::uint8_t* p) { return (77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8; }
}  // namespace

Fxaa::Fxaa(int width, int height, const FxaaSettings& s) : w_(width), h_(height), s_(s) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("Fxaa: the frame size must be positive");
  luma_.resize(static_cast<size_t>(w_) * h_);
}

void Fxaa::apply(std::uint8_t* rgb, const PixelRect& region) {
  const int x0 = std::max(0, region.left), y0 = std::max(0, region.bottom);
  const int x1 = std::min(w_, region.left + region.width), y1 = std::min(h_, region.bottom + region.height);
  edges_ = 0;
  if (x1 <= x0 || y1 <= y0) return;
  // luma as far as the edge walk can reach from the region (clamped to the frame)
  const int lx0 = std::max(0, x0 - kReach), lx1 = std::min(w_, x1 + kReach);
  const int ly0 = std::max(0, y0 - kReach), ly1 = std::min(h_, y1 + kReach);
  for (int y = ly0; y < ly1; ++y) {
    const std::uint8_t* row = rgb + (static_cast<size_t>(y) * w_) * 3;
    std::uint8_t* l = &luma_[static_cast<size_t>(y) * w_];
    for (int x = lx0; x < lx1; ++x) l[x] = static_cast<std::uint8_t>(lumaOf(row + 3 * x));
  }
  // edge pixels are written after the pass, which must read the unfiltered frame
  edge_at_.clear();
  edge_rgb_.clear();
  const std::uint8_t* lu = luma_.data();
  static constexpr int kSteps[] = {1, 1, 1, 1, 2, 2, 2, 2, 4, 8};  // 24 px at most: within kReach
  // the flat test in 8-bit fixed point: range < max(min threshold, threshold * lmax)
  const int thr_min256 = static_cast<int>(std::lround(s_.edge_threshold_min * 255 * 256));
  const int thr256 = static_cast<int>(std::lround(s_.edge_threshold * 256));
  for (int y = y0; y < y1; ++y) {
    // rows above and below, clamped: interior pixels then need no clamping in the flat test
    const std::uint8_t* rm = lu + static_cast<size_t>(y) * w_;
    const std::uint8_t* rn = lu + static_cast<size_t>(std::min(y + 1, ly1 - 1)) * w_;
    const std::uint8_t* rs = lu + static_cast<size_t>(std::max(y - 1, ly0)) * w_;
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* in = rgb + (static_cast<size_t>(y) * w_ + x) * 3;
      const int xe = std::min(x + 1, lx1 - 1), xw = std::max(x - 1, lx0);
      const int lm = rm[x], ln = rn[x], ls = rs[x], le = rm[xe], lw = rm[xw];
      const int lmax = std::max(std::max(std::max(lm, ln), std::max(ls, le)), lw);
      const int lmin = std::min(std::min(std::min(lm, ln), std::min(ls, le)), lw);
      const int range = lmax - lmin;
      // flat neighbourhoods (most of a frame) stay as they are: the early exit keeps the filter cheap
      if (256 * range < std::max(thr_min256, thr256 * lmax)) {
        continue;
      }
      const int lnw = rn[xw], lne = rn[xe], lsw = rs[xw], lse = rs[xe];
      // a horizontal edge (luma changes along y) or a vertical one, from second differences
      const int edge_h = 2 * std::abs(ln + ls - 2 * lm) + std::abs(lne + lse - 2 * le) + std::abs(lnw + lsw - 2 * lw);
      const int edge_v = 2 * std::abs(le + lw - 2 * lm) + std::abs(lne + lnw - 2 * ln) + std::abs(lse + lsw - 2 * ls);
      const bool horizontal = edge_h >= edge_v;
      // the edge lies between this pixel and its neighbour across it with the larger step
      const int l_pos = horizontal ? ln : le, l_neg = horizontal ? ls : lw;
      const int grad_pos = std::abs(l_pos - lm), grad_neg = std::abs(l_neg - lm);
      const int side = grad_pos >= grad_neg ? 1 : -1;
      const int sx = horizontal ? 0 : side, sy = horizontal ? side : 0;  // towards the other side
      // in integers: twice the luma halfway across the edge, and the step that ends the edge (a
      // quarter of the larger gradient, doubled twice)
      const int local2 = lm + (side > 0 ? l_pos : l_neg);
      const int grad = std::max(grad_pos, grad_neg);
      // the two rows (or columns) either side of the edge, walked along with a stride and clamped
      const int ox = std::clamp(x + sx, lx0, lx1 - 1), oy = std::clamp(y + sy, ly0, ly1 - 1);
      const std::uint8_t* a0 = lu + static_cast<size_t>(y) * w_ + x;
      const std::uint8_t* a1 = lu + static_cast<size_t>(oy) * w_ + ox;
      const long stride = horizontal ? 1 : w_;
      const int lo = horizontal ? lx0 - x : ly0 - y, hi = horizontal ? lx1 - 1 - x : ly1 - 1 - y;
      auto across2 = [&](int d) {
        d = std::clamp(d, lo, hi);
        return a0[d * stride] + a1[d * stride];
      };
      // walk along the edge both ways until the luma across it leaves the edge's
      int end_neg = local2, end_pos = local2, d_neg = 0, d_pos = 0;
      bool done_neg = false, done_pos = false;
      for (int step : kSteps) {
        if (!done_neg) {
          d_neg += step;
          end_neg = across2(-d_neg);
          done_neg = 2 * std::abs(end_neg - local2) >= grad;
        }
        if (!done_pos) {
          d_pos += step;
          end_pos = across2(d_pos);
          done_pos = 2 * std::abs(end_pos - local2) >= grad;
        }
        if (done_neg && done_pos) break;
      }
      // the nearer end sets how far this pixel is from the staircase step: blend by the share of it
      // that the ideal edge line covers; only if that end turns the right way for this pixel
      const int end = d_neg < d_pos ? end_neg : end_pos;
      const bool centre_darker = 2 * lm < local2;
      double offset = 0.5 - std::min(d_neg, d_pos) / double(d_neg + d_pos);
      if ((end < local2) == centre_darker) offset = 0;
      // sub-pixel aliasing (thin features): blend by how much the 3x3 average differs from the centre
      const double avg = (2.0 * (ln + ls + le + lw) + (lnw + lne + lsw + lse)) / 12;
      const double sub = std::clamp(std::fabs(avg - lm) / range, 0.0, 1.0);
      const double sub_f = (-2 * sub + 3) * sub * sub;
      offset = std::max(offset, s_.subpixel * sub_f * sub_f);
      const std::uint8_t* other = rgb + (static_cast<size_t>(oy) * w_ + ox) * 3;
      edge_at_.push_back(static_cast<size_t>(y) * w_ + x);
      for (int c = 0; c < 3; ++c) {
        // a convex blend of two bytes stays in [0, 255]: rounding by +0.5 is enough
        edge_rgb_.push_back(static_cast<std::uint8_t>((1 - offset) * in[c] + offset * other[c] + 0.5));
      }
    }
  }
  for (size_t i = 0; i < edge_at_.size(); ++i) std::memcpy(rgb + 3 * edge_at_[i], &edge_rgb_[3 * i], 3);
  edges_ = static_cast<long>(edge_at_.size());
}

}  // namespace tiltwing
