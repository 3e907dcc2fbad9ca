// The house style of tiltwing's PNG figures: colours, mjvFigure defaults, nice axes and a grid of
// panes under a heading. Shared by the plan figures (figures.h) and the batch figures (batch_figures.h).
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "render/figure_canvas.h"

namespace tiltwing {

/// A line colour.
struct Rgb {
  float r, g, b;
};

// colour-blind-safe (Okabe-Ito) line colours on white
constexpr Rgb kBlue{0.0f, 0.45f, 0.70f}, kOrange{0.90f, 0.50f, 0.0f}, kGreen{0.0f, 0.62f, 0.45f},
    kRed{0.80f, 0.25f, 0.15f}, kPurple{0.60f, 0.35f, 0.65f}, kGrey{0.45f, 0.45f, 0.45f}, kBlack{0.1f, 0.1f, 0.1f};

/// Widens [mn, mx] (at least `min_span` wide) to a 1-2-2.5-5 grid of at most `max_intervals`
/// intervals, written to lo and hi; returns the number of grid lines.
int niceAxis(double mn, double mx, float* lo, float* hi, double min_span, int max_intervals);

/// Writes to fmt (n chars) a printf format with the fewest decimals that show every tick exactly.
void tickFormat(char* fmt, std::size_t n, float lo, float hi, int grid);

/// An mjvFigure in the house style (white, grey grid, legend, tick labels) with lines `linewidth` wide.
std::unique_ptr<mjvFigure> makeFigure(const std::string& title, const std::string& xlabel, float linewidth);

/// Clears a canvas, writes a heading band on top, and lays out cols x rows panes below it.
class Sheet {
 public:
  /// Clears `c` to white and writes `heading` in the big font.
  Sheet(FigureCanvas& c, const std::string& heading, int cols, int rows);
  /// The pane at (col, row), row 0 at the top.
  mjrRect cell(int col, int row) const;

 private:
  FigureCanvas& c_;
  int cols_, rows_, head_;
};

}  // namespace tiltwing
