#include "render/figure_style.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace tiltwing {

int niceAxis(double mn, double mx, float* lo, float* hi, double min_span, int max_intervals) {
  if (!(mx - mn >= min_span)) {
    const double c = 0.5 * (mn + mx);
    mn = c - 0.5 * min_span;
    mx = c + 0.5 * min_span;
  }
  const double mag = std::pow(10.0, std::floor(std::log10((mx - mn) / max_intervals)));
  double step = mag;
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0, 20.0}) {
    step = f * mag;
    if (std::ceil(mx / step - 1e-9) - std::floor(mn / step + 1e-9) <= max_intervals) break;
  }
  const double a = std::floor(mn / step + 1e-9) * step, b = std::ceil(mx / step - 1e-9) * step;
  *lo = static_cast<float>(a);
  *hi = static_cast<float>(b);
  const double n = std::round((b - a) / step);  // checked before the conversion (NaN or huge on bad data)
  return std::isfinite(n) && n >= 0 && n < 1000 ? static_cast<int>(n) + 1 : 2;
}

void tickFormat(char* fmt, std::size_t n, float lo, float hi, int grid) {
  const double step = (hi - lo) / std::max(1, grid - 1);
  // the fewest decimals that show every tick exactly (2.5 needs one, 0.25 two)
  int dec = 0;
  while (dec < 4 && std::fabs(step * std::pow(10.0, dec) - std::round(step * std::pow(10.0, dec))) >
                        1e-6 * std::pow(10.0, dec)) {
    ++dec;
  }
  std::snprintf(fmt, n, "%%.%df", dec);
}

std::unique_ptr<mjvFigure> makeFigure(const std::string& title, const std::string& xlabel, float linewidth) {
  auto f = std::make_unique<mjvFigure>();
  mjv_defaultFigure(f.get());
  std::snprintf(f->title, sizeof(f->title), "%s", title.c_str());
  std::snprintf(f->xlabel, sizeof(f->xlabel), "%s", xlabel.c_str());
  f->flg_legend = 1;
  f->flg_extend = 0;
  f->flg_ticklabel[0] = f->flg_ticklabel[1] = 1;
  f->linewidth = linewidth;
  f->gridwidth = 1;
  const float white[4] = {1, 1, 1, 1}, pane[4] = {0.985f, 0.985f, 0.985f, 1}, legend[4] = {1, 1, 1, 0.85f};
  std::memcpy(f->figurergba, white, sizeof(white));
  std::memcpy(f->panergba, pane, sizeof(pane));
  std::memcpy(f->legendrgba, legend, sizeof(legend));
  // mjr_figure colours the tick labels with textrgb[0] in all channels: keep the text grey
  const float text[3] = {0.12f, 0.12f, 0.12f}, grid[3] = {0.82f, 0.82f, 0.82f};
  std::memcpy(f->textrgb, text, sizeof(text));
  std::memcpy(f->gridrgb, grid, sizeof(grid));
  std::snprintf(f->minwidth, sizeof(f->minwidth), "%s", "-0000");
  return f;
}

Sheet::Sheet(FigureCanvas& c, const std::string& heading, int cols, int rows) : c_(c), cols_(cols), rows_(rows) {
  c_.clear(1, 1, 1);
  head_ = c_.context().charHeightBig + 24;
  c_.label({0, c_.height() - head_, c_.width(), head_}, heading, true, 0.1f, 0.1f, 0.1f);
}

mjrRect Sheet::cell(int col, int row) const {
  const int m = 12, w = (c_.width() - m) / cols_, h = (c_.height() - head_ - m) / rows_;
  return {m + col * w, c_.height() - head_ - (row + 1) * h, w - m, h - m};
}

}  // namespace tiltwing
