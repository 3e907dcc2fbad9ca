#include "render/strip_charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace tiltwing {

namespace {

constexpr double kDeg = 180 / M_PI;

// indices of points at least span/budget apart in time (plans are dense in time where the
// speed is high), so a line fits mjvFigure's point budget without sub-pixel segments
std::vector<size_t> thin(const std::vector<double>& t, size_t budget) {
  std::vector<size_t> idx;
  if (t.empty()) return idx;
  const double step = (t.back() - t.front()) / static_cast<double>(budget);
  idx.push_back(0);
  for (size_t i = 1; i + 1 < t.size(); ++i) {
    if (t[i] - t[idx.back()] >= step && idx.size() + 1 < budget) idx.push_back(i);
  }
  if (t.size() > 1) idx.push_back(t.size() - 1);
  return idx;
}

// widens [mn, mx] to multiples of a 1-2-2.5-5 step giving at most max_intervals; returns the grid line count
int niceAxis(double mn, double mx, float* lo, float* hi, double min_span, int max_intervals) {
  if (mx - mn < min_span) {
    const double c = 0.5 * (mn + mx);
    mn = c - 0.5 * min_span;
    mx = c + 0.5 * min_span;
  }
  const double raw = (mx - mn) / max_intervals;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = f * mag;
    if ((std::ceil(mx / step - 1e-9) - std::floor(mn / step + 1e-9)) <= max_intervals) break;
  }
  const double a = std::floor(mn / step + 1e-9) * step, b = std::ceil(mx / step - 1e-9) * step;
  *lo = static_cast<float>(a);
  *hi = static_cast<float>(b);
  const double n = std::round((b - a) / step);  // checked before the conversion (NaN or huge on bad data)
  return std::isfinite(n) && n >= 0 && n < 1000 ? static_cast<int>(n) + 1 : 2;
}

void valueRange(const std::vector<float>& a, const std::vector<float>& b, double* mn, double* mx) {
  *mn = a.empty() ? 0 : a[0], *mx = *mn;
  for (const auto* v : {&a, &b}) {
    for (float x : *v) *mn = std::min<double>(*mn, x), *mx = std::max<double>(*mx, x);
  }
}

}  // namespace

StripCharts::StripCharts(const Plan& plan, const FlightLog& log) {
  const char* titles[3] = {"V [m/s]", "altitude [m]", "i_w [deg]"};
  // about 2 px per segment on a ~400 px chart: wide lines made of sub-pixel segments break
  // into dots under llvmpipe's multisampling
  const size_t budget = 240;
  const auto pidx = thin(plan.t, budget);
  const auto sidx = thin(log.t, budget);
  for (int c = 0; c < 3; ++c) {
    Series s;
    for (size_t i : pidx) {
      s.plan_t.push_back(static_cast<float>(plan.t[i]));
      s.plan_y.push_back(static_cast<float>(c == 0 ? plan.v[i] : c == 1 ? plan.alt[i] : plan.iw[i] * kDeg));
    }
    for (size_t i : sidx) {
      s.t.push_back(static_cast<float>(log.t[i]));
      s.sim_y.push_back(static_cast<float>(c == 0 ? log.v[i] : c == 1 ? log.alt[i] : log.iw[i] * kDeg));
    }
    auto fig = std::make_unique<mjvFigure>();
    mjv_defaultFigure(fig.get());
    std::snprintf(fig->title, sizeof(fig->title), "%s", titles[c]);
    fig->flg_legend = 0;  // the frame's legend names the colours (too tall for these panes)
    fig->flg_extend = 0;
    fig->flg_selection = 1;
    fig->flg_ticklabel[0] = 1;
    fig->flg_ticklabel[1] = 1;
    fig->linewidth = 2.5f;
    fig->gridwidth = 1;
    const float grid[3] = {0.35f, 0.35f, 0.4f};
    std::memcpy(fig->gridrgb, grid, sizeof(grid));
    // opaque: the charts sit on their own band below the scene
    const float bg[4] = {0.07f, 0.08f, 0.11f, 1};
    const float pane[4] = {0.11f, 0.12f, 0.16f, 1};
    std::memcpy(fig->figurergba, bg, sizeof(bg));
    std::memcpy(fig->panergba, pane, sizeof(pane));
    const float legend[4] = {0, 0, 0, 0.5f};
    std::memcpy(fig->legendrgba, legend, sizeof(legend));
    const float text[3] = {0.92f, 0.92f, 0.92f};
    std::memcpy(fig->textrgb, text, sizeof(text));
    // line 0 is drawn last (on top): the simulation over the plan
    const float sim[3] = {1.0f, 0.45f, 0.15f}, pl[3] = {1.0f, 0.93f, 0.35f};
    std::memcpy(fig->linergb[0], sim, sizeof(sim));
    std::memcpy(fig->linergb[1], pl, sizeof(pl));
    std::snprintf(fig->linename[0], sizeof(fig->linename[0]), "simulated");
    std::snprintf(fig->linename[1], sizeof(fig->linename[1]), "planned");
    const double t0 = std::min(s.plan_t.front(), s.t.front()), t1 = std::max(s.plan_t.back(), s.t.back());
    fig->gridsize[0] = niceAxis(t0, t1, &fig->range[0][0], &fig->range[0][1], 1.0, 6);
    double mn = 0, mx = 0;
    valueRange(s.plan_y, s.sim_y, &mn, &mx);
    fig->gridsize[1] = niceAxis(mn, mx, &fig->range[1][0], &fig->range[1][1], 1.0, 3);
    const double ystep = (fig->range[1][1] - fig->range[1][0]) / std::max(1, fig->gridsize[1] - 1);
    std::snprintf(fig->xformat, sizeof(fig->xformat), "%s", "%.0f");
    std::snprintf(fig->yformat, sizeof(fig->yformat), "%s",
                  std::fabs(ystep - std::round(ystep)) < 1e-6 ? "%.0f" : std::fabs(10 * ystep - std::round(10 * ystep)) < 1e-5 ? "%.1f" : "%.2f");
    std::snprintf(fig->minwidth, sizeof(fig->minwidth), "%s", "-00.0");
    for (size_t i = 0; i < s.plan_t.size(); ++i) {
      fig->linedata[1][2 * i] = s.plan_t[i];
      fig->linedata[1][2 * i + 1] = s.plan_y[i];
    }
    fig->linepnt[1] = static_cast<int>(s.plan_t.size());
    series_.push_back(std::move(s));
    figs_.push_back(std::move(fig));
  }
}

StripCharts::~StripCharts() = default;

int StripCharts::height(const mjrRect& frame) { return frame.height * 26 / 100; }

void StripCharts::draw(const mjrRect& band, double t, const mjrContext* con) {
  const int h = band.height;
  const int gap = std::max(4, band.width / 160);
  const mjrRect& frame = band;
  const int w = (frame.width - 4 * gap) / 3;
  for (size_t c = 0; c < figs_.size(); ++c) {
    mjvFigure* f = figs_[c].get();
    const Series& s = series_[c];
    // the simulated line grows up to the cursor, ending in a point interpolated at t
    const size_t n = static_cast<size_t>(std::upper_bound(s.t.begin(), s.t.end(), static_cast<float>(t)) - s.t.begin());
    for (size_t i = 0; i < n; ++i) {
      f->linedata[0][2 * i] = s.t[i];
      f->linedata[0][2 * i + 1] = s.sim_y[i];
    }
    int pts = static_cast<int>(n);
    if (n > 0 && n < s.t.size()) {
      const float a = (static_cast<float>(t) - s.t[n - 1]) / (s.t[n] - s.t[n - 1]);
      f->linedata[0][2 * n] = static_cast<float>(t);
      f->linedata[0][2 * n + 1] = s.sim_y[n - 1] + a * (s.sim_y[n] - s.sim_y[n - 1]);
      ++pts;
    }
    f->linepnt[0] = pts;
    f->selection = static_cast<float>(t);
    const mjrRect vp = {frame.left + gap + static_cast<int>(c) * (w + gap), frame.bottom + gap, w, h - 2 * gap};
    mjr_figure(vp, f, con);
  }
}

}  // namespace tiltwing
