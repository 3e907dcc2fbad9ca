#include "render/batch_figures.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

#include "common/atomic_file.h"
#include "render/figure_canvas.h"
#include "render/figure_style.h"

namespace tiltwing {

namespace {

// colour-blind-safe (Okabe-Ito) line colours on white, one per controller
constexpr Rgb kPalette[] = {kOrange, kBlue, kGreen, kRed, kPurple};
// thresholds: a deeper red than the palette's, which the controllers use
constexpr Rgb kThresholdRed{0.80f, 0.10f, 0.10f};

Rgb colourOf(size_t i) { return kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))]; }
// a trace colour: the controller's, paled towards white so that 200 overlapping traces stay readable
Rgb pale(Rgb c) { return {0.45f * c.r + 0.55f, 0.45f * c.g + 0.55f, 0.45f * c.b + 0.55f}; }

void setAxes(mjvFigure* f, double x0, double x1, double y0, double y1) {
  f->gridsize[0] = niceAxis(x0, x1, &f->range[0][0], &f->range[0][1], 1e-9, 8);
  f->gridsize[1] = niceAxis(y0, y1, &f->range[1][0], &f->range[1][1], 1e-9, 5);
  tickFormat(f->xformat, sizeof(f->xformat), f->range[0][0], f->range[0][1], f->gridsize[0]);
  tickFormat(f->yformat, sizeof(f->yformat), f->range[1][0], f->range[1][1], f->gridsize[1]);
}

// appends a polyline as line n (up to mjMAXLINEPNT points); returns the next free line
int addLine(mjvFigure* f, int n, const std::vector<double>& x, const std::vector<double>& y, Rgb c,
            const std::string& name) {
  if (n >= mjMAXLINE) return n;
  const size_t m = std::min({x.size(), y.size(), static_cast<size_t>(mjMAXLINEPNT)});
  for (size_t i = 0; i < m; ++i) {
    f->linedata[n][2 * i] = static_cast<float>(x[i]);
    f->linedata[n][2 * i + 1] = static_cast<float>(y[i]);
  }
  f->linepnt[n] = static_cast<int>(m);
  f->linergb[n][0] = c.r, f->linergb[n][1] = c.g, f->linergb[n][2] = c.b;
  std::snprintf(f->linename[n], sizeof(f->linename[n]), "%s", name.c_str());
  return n + 1;
}


void gridShape(size_t n, int* cols, int* rows) {
  *cols = n <= 1 ? 1 : n <= 4 ? 2 : n <= 9 ? 3 : 4;
  *rows = static_cast<int>((n + static_cast<size_t>(*cols) - 1) / static_cast<size_t>(*cols));
  *rows = std::max(*rows, 1);
}

// the threshold lines of a panel up to height h: one polyline, down the axis between the two signs
int addThreshold(mjvFigure* f, int line, const BatchPanel& p, double h) {
  if (!std::isfinite(p.threshold)) return line;
  const double t = p.threshold;
  if (p.threshold_both_signs) return addLine(f, line, {-t, -t, -t, t, t}, {h, 0, 0, 0, h}, kThresholdRed, "threshold (+-)");
  return addLine(f, line, {t, t}, {0, h}, kThresholdRed, "threshold");
}

// the span of every finite value of a panel (and its threshold)
bool panelSpan(const BatchPanel& p, double* lo, double* hi) {
  *lo = 1e300, *hi = -1e300;
  for (const BatchSeries& s : p.series) {
    for (double v : s.values) {
      if (std::isfinite(v)) *lo = std::min(*lo, v), *hi = std::max(*hi, v);
    }
  }
  if (std::isfinite(p.threshold)) {
    *lo = std::min(*lo, p.threshold), *hi = std::max(*hi, p.threshold);
    if (p.threshold_both_signs) *lo = std::min(*lo, -p.threshold), *hi = std::max(*hi, -p.threshold);
  }
  if (*lo > *hi) return false;
  if (*hi - *lo < 1e-9 * std::max(1.0, std::fabs(*hi))) {
    const double pad = std::max(1e-6, 0.05 * std::fabs(*hi));
    *lo -= pad, *hi += pad;
  }
  return true;
}

std::string seriesName(const BatchSeries& s, const std::string& extra) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%s (%zu)%s", s.controller.c_str(), s.values.size(), extra.c_str());
  return buf;
}

void histogramSheet(FigureCanvas& c, const BatchFigureData& d, const std::string& path) {
  int cols = 1, rows = 1;
  gridShape(d.panels.size(), &cols, &rows);
  Sheet sheet(c, d.title + ": histograms of the key metrics", cols, rows);
  for (size_t p = 0; p < d.panels.size(); ++p) {
    const BatchPanel& panel = d.panels[p];
    auto f = makeFigure(panel.title, panel.name + " (count per bin)", 2);
    double lo = 0, hi = 1;
    size_t n_max = 0;
    for (const BatchSeries& s : panel.series) n_max = std::max(n_max, s.values.size());
    const bool any = panelSpan(panel, &lo, &hi);
    // Sturges-like bin count, common to every controller of the panel
    const int bins = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n_max)))), 5, 30);
    int line = 0;
    long peak = 1;
    for (size_t k = 0; k < panel.series.size() && any; ++k) {
      const std::vector<long> h = histogramCounts(panel.series[k].values, lo, hi, bins);
      std::vector<double> x, y;
      x.push_back(lo), y.push_back(0);
      for (int b = 0; b < bins; ++b) {
        const double e0 = lo + (hi - lo) * b / bins, e1 = lo + (hi - lo) * (b + 1) / bins;
        x.push_back(e0), y.push_back(static_cast<double>(h[static_cast<size_t>(b)]));
        x.push_back(e1), y.push_back(static_cast<double>(h[static_cast<size_t>(b)]));
        peak = std::max(peak, h[static_cast<size_t>(b)]);
      }
      x.push_back(hi), y.push_back(0);
      line = addLine(f.get(), line, x, y, colourOf(k), seriesName(panel.series[k], ""));
    }
    line = addThreshold(f.get(), line, panel, 1.25 * static_cast<double>(peak));
    setAxes(f.get(), lo, hi, 0, 1.3 * static_cast<double>(peak));
    c.draw(sheet.cell(static_cast<int>(p) % cols, static_cast<int>(p) / cols), f.get());
  }
  c.savePng(path);
}

// the traces as separate segments (flg_barplot draws point pairs), packed into the figure's lines
void overlaySheet(FigureCanvas& c, const BatchFigureData& d, const std::string& path) {
  const size_t nc = std::max<size_t>(d.controllers.size(), 1);
  Sheet sheet(c, d.title + ": altitude of every sample against the plan", static_cast<int>(nc), 1);
  double tlo = 1e300, thi = -1e300, alo = 1e300, ahi = -1e300;
  const Plan& plan = *d.plan;
  for (size_t i = 0; i < plan.size(); ++i) {
    tlo = std::min(tlo, plan.t[i]), thi = std::max(thi, plan.t[i]);
    alo = std::min(alo, plan.alt[i]), ahi = std::max(ahi, plan.alt[i]);
  }
  for (const auto& per : d.traces) {
    for (const AltitudeTrace& tr : per) {
      for (size_t i = 0; i < tr.t.size(); ++i) {
        if (!std::isfinite(tr.alt[i])) continue;
        tlo = std::min(tlo, double(tr.t[i])), thi = std::max(thi, double(tr.t[i]));
        alo = std::min(alo, double(tr.alt[i])), ahi = std::max(ahi, double(tr.alt[i]));
      }
    }
  }
  for (size_t k = 0; k < nc; ++k) {
    const std::vector<AltitudeTrace> none;
    const std::vector<AltitudeTrace>& traces = k < d.traces.size() ? d.traces[k] : none;
    const std::string name = k < d.controllers.size() ? d.controllers[k] : "";
    auto f = makeFigure(name + ": altitude [m]", "time t [s]", 2);
    f->flg_barplot = 1;
    f->linewidth = 1;
    // line 0 is drawn last (on top): the plan; the samples fill lines 1..
    std::vector<double> px, py;
    // at most mjMAXLINEPNT / 2 segments: a long plan is thinned evenly
    const size_t stride = plan.size() / (mjMAXLINEPNT / 2) + 1;
    for (size_t i = 0; i + 1 < plan.size(); i += stride) {
      const size_t j = std::min(plan.size() - 1, i + stride);
      px.push_back(plan.t[i]), py.push_back(plan.alt[i]);
      px.push_back(plan.t[j]), py.push_back(plan.alt[j]);
    }
    addLine(f.get(), 0, px, py, kBlack, "plan");
    int line = 1;
    std::vector<double> x, y;
    const Rgb col = pale(colourOf(k));
    auto flush = [&](bool named) {
      if (x.empty()) return;
      char label[64];
      std::snprintf(label, sizeof(label), "%zu samples", traces.size());
      line = addLine(f.get(), line, x, y, col, named ? label : "");
      x.clear(), y.clear();
    };
    bool first = true;
    for (const AltitudeTrace& tr : traces) {
      for (size_t i = 0; i + 1 < tr.t.size(); ++i) {
        if (!std::isfinite(tr.alt[i]) || !std::isfinite(tr.alt[i + 1])) continue;
        if (x.size() + 2 > static_cast<size_t>(mjMAXLINEPNT)) {
          flush(first);
          first = false;
        }
        x.push_back(tr.t[i]), y.push_back(tr.alt[i]);
        x.push_back(tr.t[i + 1]), y.push_back(tr.alt[i + 1]);
      }
    }
    flush(first);
    setAxes(f.get(), tlo, thi, alo, ahi + 0.15 * std::max(1.0, ahi - alo));
    c.draw(sheet.cell(static_cast<int>(k), 0), f.get());
  }
  c.savePng(path);
}

void comparisonSheet(FigureCanvas& c, const BatchFigureData& d, const std::string& path) {
  int cols = 1, rows = 1;
  gridShape(d.panels.size(), &cols, &rows);
  Sheet sheet(c, d.title + ": controllers compared, CDFs over the same samples", cols, rows);
  for (size_t p = 0; p < d.panels.size(); ++p) {
    const BatchPanel& panel = d.panels[p];
    auto f = makeFigure(panel.title, panel.name + " (CDF)", 2);
    double lo = 0, hi = 1;
    const bool any = panelSpan(panel, &lo, &hi);
    int line = 0;
    for (size_t k = 0; k < panel.series.size() && any; ++k) {
      std::vector<double> v;
      for (double x : panel.series[k].values) {
        if (std::isfinite(x)) v.push_back(x);
      }
      std::sort(v.begin(), v.end());
      std::vector<double> x, y;
      // a staircase, thinned to the figure's point budget
      const size_t stride = std::max<size_t>(1, 2 * v.size() / (mjMAXLINEPNT - 4) + 1);
      x.push_back(lo), y.push_back(0);
      for (size_t i = 0; i < v.size(); i += stride) {
        x.push_back(v[i]), y.push_back(static_cast<double>(i) / v.size());
        x.push_back(v[i]), y.push_back(static_cast<double>(std::min(v.size(), i + stride)) / v.size());
      }
      x.push_back(hi), y.push_back(1);
      // the 95th percentile as summary.json has it: linear between order statistics
      double q = NAN;
      if (!v.empty()) {
        const double h = 0.95 * static_cast<double>(v.size() - 1);
        const size_t i0 = static_cast<size_t>(h), i1 = std::min(i0 + 1, v.size() - 1);
        q = v[i0] + (h - static_cast<double>(i0)) * (v[i1] - v[i0]);
      }
      char p95[48];
      std::snprintf(p95, sizeof(p95), ", p95 %.3g", q);
      line = addLine(f.get(), line, x, y, colourOf(k), seriesName(panel.series[k], p95));
    }
    line = addThreshold(f.get(), line, panel, 1);
    setAxes(f.get(), lo, hi, 0, 1.3);
    c.draw(sheet.cell(static_cast<int>(p) % cols, static_cast<int>(p) / cols), f.get());
  }
  c.savePng(path);
}

}  // namespace

std::vector<long> histogramCounts(const std::vector<double>& values, double lo, double hi, int bins) {
  std::vector<long> h(static_cast<size_t>(std::max(bins, 1)), 0);
  const double w = (hi - lo) / h.size();
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    // clamped as a double: an outlier of 1e300 must not overflow the conversion
    const double x = w > 0 ? std::floor((v - lo) / w) : 0;
    const long b = static_cast<long>(std::clamp(x, 0.0, static_cast<double>(h.size() - 1)));
    ++h[static_cast<size_t>(b)];
  }
  return h;
}

std::vector<std::string> writeBatchFigures(const BatchFigureData& d, const std::string& dir, const FigureSettings& s) {
  if (!d.plan || d.plan->size() < 2) throw OutputError(dir + ": cannot draw batch figures without a plan");
  ensureOutputDir(dir);
  GlContext gl;
  FigureCanvas canvas(gl, s.width, s.height, s.height >= 1400 ? mjFONTSCALE_200 : mjFONTSCALE_150);
  std::vector<std::string> out;
  const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  histogramSheet(canvas, d, out.emplace_back(base + "batch_histograms.png"));
  overlaySheet(canvas, d, out.emplace_back(base + "batch_altitude_overlay.png"));
  if (d.controllers.size() > 1) comparisonSheet(canvas, d, out.emplace_back(base + "batch_comparison.png"));
  return out;
}

}  // namespace tiltwing
