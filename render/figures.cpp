#include "render/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "common/atomic_file.h"
#include "render/figure_canvas.h"
#include "render/figure_style.h"

namespace tiltwing {

namespace {

constexpr double kDeg = 180 / M_PI;

struct Line {
  std::vector<double> x, y;
  Rgb color;
  std::string name;
};

// copies lines into the figure (thinned to mjvFigure's budget) and fixes nice ranges
void setLines(mjvFigure* f, const std::vector<Line>& lines, double min_yspan, int y_intervals = 5,
              const float* xrange = nullptr) {
  double xmn = 1e300, xmx = -1e300, ymn = 1e300, ymx = -1e300;
  for (size_t n = 0; n < lines.size() && n < static_cast<size_t>(mjMAXLINE); ++n) {
    const Line& l = lines[n];
    const size_t cnt = std::min(l.x.size(), l.y.size());
    // long lines: points at least 1/600 of the x span apart (sub-pixel segments of a wide line
    // break into dots under llvmpipe's multisampling); short ones (markers, arrows) as given
    std::vector<size_t> keep;
    if (cnt > 700) {
      const double step = (l.x[cnt - 1] - l.x[0]) / 600;
      keep.push_back(0);
      for (size_t i = 1; i + 1 < cnt; ++i) {
        if (std::fabs(l.x[i] - l.x[keep.back()]) >= std::fabs(step) && keep.size() < 900) keep.push_back(i);
      }
      keep.push_back(cnt - 1);
    } else {
      for (size_t i = 0; i < std::min(cnt, static_cast<size_t>(mjMAXLINEPNT)); ++i) keep.push_back(i);
    }
    const size_t m = keep.size();
    for (size_t i = 0; i < m; ++i) {
      const size_t j = keep[i];
      f->linedata[n][2 * i] = static_cast<float>(l.x[j]);
      f->linedata[n][2 * i + 1] = static_cast<float>(l.y[j]);
      if (std::isfinite(l.x[j]) && std::isfinite(l.y[j])) {
        xmn = std::min(xmn, l.x[j]), xmx = std::max(xmx, l.x[j]);
        ymn = std::min(ymn, l.y[j]), ymx = std::max(ymx, l.y[j]);
      }
    }
    f->linepnt[n] = static_cast<int>(m);
    f->linergb[n][0] = l.color.r, f->linergb[n][1] = l.color.g, f->linergb[n][2] = l.color.b;
    std::snprintf(f->linename[n], sizeof(f->linename[n]), "%s", l.name.c_str());
  }
  if (xmn > xmx) xmn = 0, xmx = 1, ymn = 0, ymx = 1;
  if (xrange) {
    f->gridsize[0] = niceAxis(xrange[0], xrange[1], &f->range[0][0], &f->range[0][1], 1e-6, 8);
  } else {
    f->gridsize[0] = niceAxis(xmn, xmx, &f->range[0][0], &f->range[0][1], 1e-6, 8);
  }
  // head room above the data for the legend
  const double pad = 0.22 * std::max(ymx - ymn, min_yspan);
  f->gridsize[1] = niceAxis(ymn, ymx + pad, &f->range[1][0], &f->range[1][1], min_yspan, y_intervals);
  tickFormat(f->xformat, sizeof(f->xformat), f->range[0][0], f->range[0][1], f->gridsize[0]);
  tickFormat(f->yformat, sizeof(f->yformat), f->range[1][0], f->range[1][1], f->gridsize[1]);
}

std::vector<double> degrees(const std::vector<double>& r) {
  std::vector<double> d(r.size());
  for (size_t i = 0; i < r.size(); ++i) d[i] = r[i] * kDeg;
  return d;
}


// markers: a closed '+' at each point, drawn as part of one line strip through the points
Line withMarkers(const Line& l, double dx, double dy) {
  Line out{{}, {}, l.color, l.name};
  for (size_t i = 0; i < l.x.size(); ++i) {
    const double x = l.x[i], y = l.y[i];
    const double px[] = {x, x + dx, x - dx, x, x, x, x};
    const double py[] = {y, y, y, y, y + dy, y - dy, y};
    for (int k = 0; k < 7; ++k) out.x.push_back(px[k]), out.y.push_back(py[k]);
  }
  return out;
}

// iterations 1..n on x, one grid line per iteration (mjr_figure spaces ticks evenly)
void iterationAxis(mjvFigure* f, size_t n) {
  const int cnt = static_cast<int>(std::max<size_t>(n, 1));
  f->range[0][0] = 0;
  f->range[0][1] = static_cast<float>(cnt + 1);
  f->gridsize[0] = cnt + 2 <= 20 ? cnt + 2 : 2;
  std::snprintf(f->xformat, sizeof(f->xformat), "%s", "%.0f");
}

void figure3(FigureCanvas& c, const Plan& p, const std::string& path) {
  Sheet sheet(c, "Fig. 3  planned transition against time", 2, 2);
  auto v = makeFigure("airspeed V [m/s]", "time t [s]", 3);
  setLines(v.get(), {{p.t, p.v, kBlue, "V"}}, 1);
  c.draw(sheet.cell(0, 0), v.get());
  auto t = makeFigure("thrust T [N]", "time t [s]", 3);
  setLines(t.get(), {{p.t, p.thrust, kRed, "T"}}, 100);
  c.draw(sheet.cell(1, 0), t.get());
  auto a = makeFigure("tiltwing angle i_w, flight path angle gamma and gamma* [deg]", "time t [s]", 3);
  setLines(a.get(), {{p.t, degrees(p.iw), kBlue, "i_w"},
                     {p.t, degrees(p.gamma), kOrange, "gamma"},
                     {p.t, degrees(p.gamma_ref), kGrey, "gamma* (path)"}}, 5);
  c.draw(sheet.cell(0, 1), a.get());
  auto b = makeFigure("angle of attack alpha and effective alpha_e [deg]", "time t [s]", 3);
  setLines(b.get(), {{p.t, degrees(p.alpha), kGreen, "alpha"}, {p.t, degrees(p.alpha_e), kPurple, "alpha_e"}}, 5);
  c.draw(sheet.cell(1, 1), b.get());
  c.savePng(path);
}

void figure4(FigureCanvas& c, const Plan& p, const std::string& path) {
  Sheet sheet(c, "Fig. 4  planned path with thrust vectors", 1, 1);
  auto f = makeFigure("altitude [m];  arrows: thrust, length proportional to T, at angle theta + i_w", "horizontal distance x [m]", 3);
  const mjrRect cell = sheet.cell(0, 0);
  Line pathLine{p.x, p.alt, kBlue, "path"};
  // first pass fixes the axes so the vectors can be aimed in screen space
  setLines(f.get(), {pathLine, {{}, {}, kRed, "thrust T"}}, 10, 5);
  c.draw(cell, f.get());
  const double xpp = (f->xaxisdata[1] - f->xaxisdata[0]) / std::max(1, f->xaxispixel[1] - f->xaxispixel[0]);
  const double ypp = (f->yaxisdata[1] - f->yaxisdata[0]) / std::max(1, f->yaxispixel[1] - f->yaxispixel[0]);
  const double tmax = std::max(1.0, *std::max_element(p.thrust.begin(), p.thrust.end()));
  const double len_px = 0.22 * (f->yaxispixel[1] - f->yaxispixel[0]);
  Line vec{{}, {}, kRed, "thrust T"};
  const int nvec = 24;
  for (int k = 0; k <= nvec; ++k) {
    // evenly spaced in time, so the spacing also shows the speed
    const double tk = p.t.front() + (p.t.back() - p.t.front()) * k / nvec;
    const size_t i = std::min(p.size() - 1, static_cast<size_t>(std::lower_bound(p.t.begin(), p.t.end(), tk) -
                                                                  p.t.begin()));
    const double phi = p.gamma[i] + p.alpha[i] + p.iw[i];  // thrust direction: pitch theta = gamma + alpha, plus i_w
    const double L = len_px * p.thrust[i] / tmax;
    const double ux = std::cos(phi), uy = std::sin(phi);
    const double bx = p.x[i], by = p.alt[i];
    const double tx = bx + L * ux * xpp, ty = by + L * uy * ypp;
    // arrow head: two barbs at +-25 deg, 12 px long
    const double h = std::min(12.0, 0.4 * L);
    const double c1 = std::cos(M_PI - 0.45), s1 = std::sin(M_PI - 0.45);
    const double b1x = tx + h * (ux * c1 - uy * s1) * xpp, b1y = ty + h * (ux * s1 + uy * c1) * ypp;
    const double b2x = tx + h * (ux * c1 + uy * s1) * xpp, b2y = ty + h * (-ux * s1 + uy * c1) * ypp;
    const double xs[] = {bx, tx, b1x, tx, b2x, tx, bx}, ys[] = {by, ty, b1y, ty, b2y, ty, by};
    for (int j = 0; j < 7; ++j) vec.x.push_back(xs[j]), vec.y.push_back(ys[j]);
  }
  const float xr[2] = {f->range[0][0], f->range[0][1]};
  const float yr[2] = {f->range[1][0], f->range[1][1]};
  const int ygrid = f->gridsize[1];
  char yfmt[20];
  std::memcpy(yfmt, f->yformat, sizeof(yfmt));
  // line 0 (the path) is drawn last, over the strip's returns between vector bases; the axes stay
  // as in the first pass, which the vectors were aimed for (tips may leave the pane slightly)
  setLines(f.get(), {pathLine, vec}, 10, 5, xr);
  f->range[1][0] = yr[0], f->range[1][1] = yr[1];
  f->gridsize[1] = ygrid;
  std::memcpy(f->yformat, yfmt, sizeof(yfmt));
  c.clear(1, 1, 1);
  Sheet again(c, "Fig. 4  planned path with thrust vectors", 1, 1);
  c.draw(cell, f.get());
  c.savePng(path);
}

void figure5(FigureCanvas& c, const Plan& p, const std::vector<IterationPoint>& it, const std::string& path) {
  Sheet sheet(c, "Fig. 5  gamma tube: bounds along the plan, and its widest point against iteration", 2, 1);
  auto b = makeFigure("tube bounds gamma_lo, gamma_hi and gamma* [deg]", "time t [s]", 3);
  setLines(b.get(), {{p.t, degrees(p.gamma_hi), kRed, "gamma_hi"},
                     {p.t, degrees(p.gamma_ref), kGrey, "gamma*"},
                     {p.t, degrees(p.gamma_lo), kBlue, "gamma_lo"}}, 1);
  c.draw(sheet.cell(0, 0), b.get());
  Line w{{}, {}, kPurple, "max tube width"};
  double wmin = 1e300, wmax = 0;
  for (size_t i = 0; i < it.size(); ++i) wmin = std::min(wmin, it[i].tube_width_max_deg), wmax = std::max(wmax, it[i].tube_width_max_deg);
  // widths shrink by orders of magnitude: plot log10 when they span more than 100x
  const bool logy = !it.empty() && wmin > 0 && wmax / wmin > 100;
  for (size_t i = 0; i < it.size(); ++i) {
    w.x.push_back(static_cast<double>(i + 1));
    w.y.push_back(logy ? std::log10(it[i].tube_width_max_deg) : it[i].tube_width_max_deg);
  }
  std::string order;
  for (size_t i = 0; i < it.size() && it.size() <= 12; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%s%zu=%d.%d", i ? "  " : "", i + 1, it[i].outer, it[i].inner);
    order += buf;
  }
  auto f = makeFigure(logy ? "log10 of the widest tube [log10 deg]" : "widest tube [deg]",
                      order.empty() ? "tube program solve" : "solve: " + order + "  (outer.inner)", 3);
  const double span = w.y.empty() ? 1 : *std::max_element(w.y.begin(), w.y.end()) - *std::min_element(w.y.begin(), w.y.end());
  setLines(f.get(), {withMarkers(w, 0.06 * std::max<size_t>(1, it.size()) / 4.0, 0.03 * std::max(span, 0.1))},
           std::max(0.1, 0.1 * span), 5);
  iterationAxis(f.get(), it.size());
  if (it.empty()) std::snprintf(f->linename[0], sizeof(f->linename[0]), "%s", "no iterations recorded");
  c.draw(sheet.cell(1, 0), f.get());
  c.savePng(path);
}

void figure6(FigureCanvas& c, const std::vector<IterationPoint>& it, const std::string& path) {
  Sheet sheet(c, "Fig. 6  objective of the tube program against iteration", 1, 1);
  Line o{{}, {}, kBlue, "objective"};
  std::string ticks;
  for (size_t i = 0; i < it.size(); ++i) {
    o.x.push_back(static_cast<double>(i + 1));
    o.y.push_back(it[i].objective);
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%s%zu=%d.%d", i ? "  " : "", i + 1, it[i].outer, it[i].inner);
    if (it.size() <= 12) ticks += buf;
  }
  auto f = makeFigure("objective  sum_k theta_k^2 delta_k / sqrt(E_k)  [rad^2 s]", ticks.empty() ? "tube program solve" : "solve: " + ticks + "  (outer.inner)", 3);
  const double span = o.y.empty() ? 1 : *std::max_element(o.y.begin(), o.y.end()) - *std::min_element(o.y.begin(), o.y.end());
  const double mag = o.y.empty() ? 1 : std::max(std::fabs(o.y.back()), 1e-12);
  setLines(f.get(), {withMarkers(o, 0.04 * std::max<size_t>(1, it.size()) / 4.0, 0.03 * std::max(span, 0.05 * mag))},
           std::max(span * 0.1, 0.05 * mag), 5);
  iterationAxis(f.get(), it.size());
  if (it.empty()) std::snprintf(f->linename[0], sizeof(f->linename[0]), "%s", "no iterations recorded");
  c.draw(sheet.cell(0, 0), f.get());
  c.savePng(path);
}

void simVsPlan(FigureCanvas& c, const Plan& p, const FlightLog& l, const std::string& path) {
  Sheet sheet(c, "Simulated (MuJoCo) against planned", 2, 2);
  auto a = makeFigure("altitude [m]", "horizontal distance x [m]", 3);
  setLines(a.get(), {{l.x, l.alt, kOrange, "simulated"}, {p.x, p.alt, kBlue, "planned"}}, 2);
  c.draw(sheet.cell(0, 0), a.get());
  auto v = makeFigure("airspeed V [m/s]", "time t [s]", 3);
  setLines(v.get(), {{l.t, l.v, kOrange, "simulated"}, {p.t, p.v, kBlue, "planned"}}, 1);
  c.draw(sheet.cell(1, 0), v.get());
  auto w = makeFigure("tiltwing angle i_w [deg]", "time t [s]", 3);
  setLines(w.get(), {{l.t, degrees(l.iw), kOrange, "simulated"}, {p.t, degrees(p.iw), kBlue, "planned"}}, 5);
  c.draw(sheet.cell(0, 1), w.get());
  auto t = makeFigure("thrust T [N]", "time t [s]", 3);
  setLines(t.get(), {{l.t, l.thrust, kOrange, "simulated"}, {p.t, p.thrust, kBlue, "planned"}}, 100);
  c.draw(sheet.cell(1, 1), t.get());
  c.savePng(path);
}

}  // namespace

std::vector<std::string> writeFigures(const Plan& plan, const std::vector<IterationPoint>& iterations,
                                      const FlightLog& log, const std::string& dir, const FigureSettings& s) {
  if (plan.size() < 2) throw OutputError(dir + ": cannot draw figures of a plan with fewer than 2 points");
  ensureOutputDir(dir);
  GlContext gl;
  FigureCanvas canvas(gl, s.width, s.height, s.height >= 1400 ? mjFONTSCALE_200 : mjFONTSCALE_150);
  std::vector<std::string> out;
  const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  figure3(canvas, plan, out.emplace_back(base + "fig3_time_histories.png"));
  figure4(canvas, plan, out.emplace_back(base + "fig4_path_thrust.png"));
  figure5(canvas, plan, iterations, out.emplace_back(base + "fig5_tube.png"));
  figure6(canvas, iterations, out.emplace_back(base + "fig6_objective.png"));
  if (log.size() >= 2) simVsPlan(canvas, plan, log, out.emplace_back(base + "sim_vs_plan.png"));
  return out;
}

}  // namespace tiltwing
