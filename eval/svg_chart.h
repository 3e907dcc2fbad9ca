// Line charts as inline SVG for the self-contained report pages (report.html of `tiltwing run` and of
// `tiltwing batch`): the markup of one chart, and the one script that gives every chart of a page its
// hover readout and its zoom (their style is eval/html_page.h's).
#pragma once

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

namespace tiltwing {

/// One line of a chart: samples (x, y), x increasing.
struct ChartLine {
  std::string name, color;
  bool dashed = false;
  // a step function (an ECDF): y holds from its x up to the next one; before the first x it is `before`
  bool step = false;
  double before = 0;
  std::vector<double> x, y;
};

/// A chart: its title, units and lines, drawn over a shared x range.
struct LineChart {
  std::string id, title, unit;            // unit: of y
  std::string x_name = "t", x_unit = "s"; // the x axis's label and the readout's
  std::string zoom_group = "t";           // the charts of one group zoom together
  std::vector<ChartLine> lines;
  std::vector<double> marks;              // x positions of vertical reference lines (thresholds)
  std::string marks_label;                // their key in the caption (empty: none)
  double y_lo = NAN, y_hi = NAN;          // fixed y range; NaN: the data's, padded by 5%
};

/// Writes `c` as a <figure class="chart"> of inline SVG over x in [x0, x1] (x0 < x1), with its samples
/// as JSON for the script.
void writeLineChart(std::ostream& o, const LineChart& c, double x0, double x1);

/// The x range [x0, x1] of every line of `charts` (0, 1 when there is none or it is a point).
void chartsXRange(const std::vector<LineChart>& charts, double* x0, double* x1);

/// [lo, hi] widened by 5% each side (a point first widened to +-1; an empty range becomes [0, 1]).
void padRange(double* lo, double* hi);

/// The script giving each chart of the page its hover readout and drag-to-zoom (by zoom group).
const char* chartScript();

/// `v` with 6 significant digits, as the pages print numbers.
std::string chartNumber(double v);

}  // namespace tiltwing
