// An off-screen canvas for 2D figures drawn with MuJoCo's mjr_figure, saved as PNG.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/gl_context.h"
#include "sim/aircraft_loader.h"

namespace tiltwing {

/// An mjrContext on an empty model, sized for one figure. Needs a current GlContext.
class FigureCanvas {
 public:
  /// Creates a width x height canvas (4x MSAA) with text at `font_scale` (mjtFontScale).
  FigureCanvas(const GlContext& gl, int width, int height, int font_scale = mjFONTSCALE_150);
  ~FigureCanvas();
  FigureCanvas(const FigureCanvas&) = delete;
  FigureCanvas& operator=(const FigureCanvas&) = delete;

  /// Fills the canvas with one colour.
  void clear(float r, float g, float b);
  /// Draws `fig` into `rect` (pixels, origin bottom left); fills fig's axis outputs.
  void draw(const mjrRect& rect, mjvFigure* fig);
  /// Writes `text` centred in `rect` in the normal or big font, in colour (r, g, b).
  void label(const mjrRect& rect, const std::string& text, bool big, float r, float g, float b);
  /// Width of `text` in pixels in the normal font.
  int textWidth(const std::string& text) const;
  /// Saves the canvas as PNG atomically.
  void savePng(const std::string& path);

  int width() const { return width_; }
  int height() const { return height_; }
  const mjrContext& context() const { return con_; }

 private:
  int width_, height_;
  UniqueMjModel model_;
  mjrContext con_;
  bool made_ = false;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace tiltwing
