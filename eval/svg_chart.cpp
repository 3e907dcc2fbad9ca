#include "eval/svg_chart.h"

#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "common/xml_escape.h"

namespace tiltwing {
namespace {

// chart geometry in CSS pixels: the plot area sits inside margins for the axis labels
constexpr int kWidth = 560, kHeight = 230;
constexpr int kLeft = 62, kRight = 12, kTop = 26, kBottom = 34;
constexpr int kPlotW = kWidth - kLeft - kRight, kPlotH = kHeight - kTop - kBottom;

// "nice" tick spacing (1, 2 or 5 times a power of ten) giving about `target` ticks over [lo, hi]
double tickStep(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  if (!(raw > 0)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}

// y range of all lines, padded (the step lines' `before` values included)
void valueRange(const LineChart& c, double* lo, double* hi) {
  if (std::isfinite(c.y_lo) && std::isfinite(c.y_hi) && c.y_lo < c.y_hi) {
    *lo = c.y_lo;
    *hi = c.y_hi;
    return;
  }
  *lo = INFINITY;
  *hi = -INFINITY;
  for (const ChartLine& s : c.lines) {
    for (double y : s.y) {
      *lo = std::min(*lo, y);
      *hi = std::max(*hi, y);
    }
    if (s.step && !s.y.empty()) *lo = std::min(*lo, s.before), *hi = std::max(*hi, s.before);
  }
  padRange(lo, hi);
}

// the polyline's points in the plot's data units (y negated, since SVG's y grows downwards); a step
// line runs from x0 at `before` through a riser at each sample to x1
void writePoints(std::ostream& o, const ChartLine& s, double x0, double x1) {
  if (!s.step) {
    for (size_t i = 0; i < s.x.size(); ++i) o << (i ? " " : "") << chartNumber(s.x[i]) << ',' << chartNumber(-s.y[i]);
    return;
  }
  if (s.x.empty()) return;
  double prev = s.before;
  o << chartNumber(std::min(x0, s.x.front())) << ',' << chartNumber(-prev);
  for (size_t i = 0; i < s.x.size(); ++i) {
    o << ' ' << chartNumber(s.x[i]) << ',' << chartNumber(-prev) << ' ' << chartNumber(s.x[i]) << ','
      << chartNumber(-s.y[i]);
    prev = s.y[i];
  }
  o << ' ' << chartNumber(std::max(x1, s.x.back())) << ',' << chartNumber(-prev);
}

}  // namespace

std::string chartNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void padRange(double* lo, double* hi) {
  if (!(*lo <= *hi)) *lo = 0, *hi = 1;
  if (*hi - *lo < 1e-9 * std::max(1.0, std::abs(*hi))) *lo -= 1, *hi += 1;
  const double pad = 0.05 * (*hi - *lo);
  *lo -= pad;
  *hi += pad;
}

void chartsXRange(const std::vector<LineChart>& charts, double* x0, double* x1) {
  *x0 = INFINITY;
  *x1 = -INFINITY;
  for (const LineChart& c : charts) {
    for (const ChartLine& s : c.lines) {
      if (s.x.empty()) continue;
      *x0 = std::min(*x0, s.x.front());
      *x1 = std::max(*x1, s.x.back());
    }
  }
  if (!(*x0 < *x1)) *x0 = 0, *x1 = 1;
}

// The plot area is a nested <svg> whose viewBox is in data units (x across, y negated down), so that
// zooming in x is a change of its viewBox; the lines keep their width through vector-effect. Ticks on
// the y axis are fixed; the script redraws the x ticks after a zoom.
void writeLineChart(std::ostream& o, const LineChart& c, double x0, double x1) {
  double lo, hi;
  valueRange(c, &lo, &hi);
  const std::string x_label = c.x_name + (c.x_unit.empty() ? "" : " [" + c.x_unit + "]");
  o << "<figure class=\"chart\" id=\"" << escapeXml(c.id) << "\" data-zoom=\"" << escapeXml(c.zoom_group)
    << "\" data-x-name=\"" << escapeXml(c.x_name) << "\" data-x-unit=\"" << escapeXml(c.x_unit)
    << "\">\n<figcaption>" << escapeXml(c.title) << (c.unit.empty() ? "" : " [" + escapeXml(c.unit) + "]");
  for (const ChartLine& s : c.lines) {
    o << " <span class=\"key\" style=\"color:" << s.color << "\">" << (s.dashed ? "- - " : "&#9472;&#9472; ")
      << escapeXml(s.name) << "</span>";
  }
  if (!c.marks.empty() && !c.marks_label.empty()) o << " <span class=\"key mark\">| " << escapeXml(c.marks_label) << "</span>";
  o << "</figcaption>\n";
  o << "<svg class=\"frame\" width=\"" << kWidth << "\" height=\"" << kHeight << "\" viewBox=\"0 0 " << kWidth << ' '
    << kHeight << "\" xmlns=\"http://www.w3.org/2000/svg\">\n";
  o << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kPlotW << "\" height=\"" << kPlotH
    << "\" class=\"area\"/>\n";
  const double dy = tickStep(lo, hi, 5);
  for (double v = std::ceil(lo / dy) * dy; v <= hi + 1e-9 * dy; v += dy) {
    const double py = kTop + (hi - v) / (hi - lo) * kPlotH;
    o << "<line class=\"grid\" x1=\"" << kLeft << "\" x2=\"" << kLeft + kPlotW << "\" y1=\"" << chartNumber(py)
      << "\" y2=\"" << chartNumber(py) << "\"/><text class=\"ytick\" x=\"" << kLeft - 6 << "\" y=\""
      << chartNumber(py + 4) << "\">" << chartNumber(std::abs(v) < 1e-12 * dy ? 0.0 : v) << "</text>\n";
  }
  // x ticks: a group the script rebuilds
  o << "<g class=\"xticks\">";
  const double dx = tickStep(x0, x1, 8);
  for (double v = std::ceil(x0 / dx) * dx; v <= x1 + 1e-9 * dx; v += dx) {
    const double px = kLeft + (v - x0) / (x1 - x0) * kPlotW;
    o << "<text class=\"xtick\" x=\"" << chartNumber(px) << "\" y=\"" << kTop + kPlotH + 16 << "\">"
      << chartNumber(std::abs(v) < 1e-12 * dx ? 0.0 : v) << "</text>";
  }
  o << "</g>\n<text class=\"xlabel\" x=\"" << kLeft + kPlotW / 2 << "\" y=\"" << kHeight - 3 << "\">"
    << escapeXml(x_label) << "</text>\n";
  o << "<svg class=\"plot\" x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kPlotW << "\" height=\"" << kPlotH
    << "\" viewBox=\"" << chartNumber(x0) << ' ' << chartNumber(-hi) << ' ' << chartNumber(x1 - x0) << ' '
    << chartNumber(hi - lo) << "\" preserveAspectRatio=\"none\" data-t0=\"" << chartNumber(x0) << "\" data-t1=\""
    << chartNumber(x1) << "\">\n";
  // a nested svg takes pointer events only where a child is painted, and the lines are thin: this
  // transparent rect over the whole data range gives the hover and the drag somewhere to land
  o << "<rect class=\"hit\" x=\"" << chartNumber(x0) << "\" y=\"" << chartNumber(-hi) << "\" width=\""
    << chartNumber(x1 - x0) << "\" height=\"" << chartNumber(hi - lo) << "\" fill=\"transparent\"/>\n";
  for (double m : c.marks) {
    o << "<line class=\"mark\" x1=\"" << chartNumber(m) << "\" x2=\"" << chartNumber(m) << "\" y1=\"" << chartNumber(-hi)
      << "\" y2=\"" << chartNumber(-lo) << "\"/>\n";
  }
  for (const ChartLine& s : c.lines) {
    o << "<polyline class=\"line\" data-name=\"" << escapeXml(s.name) << "\" stroke=\"" << s.color << "\""
      << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"";
    writePoints(o, s, x0, x1);
    o << "\"/>\n";
  }
  o << "<line class=\"cursor\" x1=\"0\" x2=\"0\" y1=\"" << chartNumber(-hi) << "\" y2=\"" << chartNumber(-lo) << "\"/>\n";
  o << "<rect class=\"selection\" x=\"0\" width=\"0\" y=\"" << chartNumber(-hi) << "\" height=\"" << chartNumber(hi - lo)
    << "\"/>\n";
  o << "</svg>\n</svg>\n<div class=\"readout\">&#160;</div>\n";
  // the same samples for the script's hover readout
  nlohmann::json data = nlohmann::json::array();
  for (const ChartLine& s : c.lines) {
    nlohmann::json j = {{"name", s.name}, {"t", s.x}, {"y", s.y}};
    if (s.step) j["step"] = true, j["before"] = s.before;
    data.push_back(j);
  }
  std::string text = data.dump();
  // "</" cannot close the script element early: JSON allows "\/" for "/"
  for (size_t p = text.find("</"); p != std::string::npos; p = text.find("</", p + 3)) text.replace(p, 2, "<\\/");
  o << "<script type=\"application/json\" class=\"data\">" << text << "</script>\n</figure>\n";
}

// Zoom (drag across a chart; double-click or the button resets) applies to every chart of its zoom
// group at once: the run report's charts share the time axis. Hover shows each line's value at the
// nearest sample, or a step line's value at the cursor.
const char* chartScript() {
  return R"JS(
(function () {
  var charts = Array.prototype.slice.call(document.querySelectorAll('figure.chart'));
  var NS = 'http://www.w3.org/2000/svg';
  function fmt(v) { return Math.abs(v) >= 1e5 || (v !== 0 && Math.abs(v) < 1e-3) ? v.toExponential(3) : (+v.toPrecision(5)).toString(); }
  function step(lo, hi, n) {
    var raw = (hi - lo) / n, p = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / p;
    return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
  }
  charts.forEach(function (fig) {
    var plot = fig.querySelector('svg.plot');
    fig.data = JSON.parse(fig.querySelector('script.data').textContent);
    fig.plot = plot;
    fig.vb = plot.getAttribute('viewBox').split(' ').map(Number);
  });
  function setRange(group, a, b) {
    charts.forEach(function (fig) {
      if (group !== null && fig.getAttribute('data-zoom') !== group) return;
      var lo = group === null ? fig.vb[0] : a, hi = group === null ? fig.vb[0] + fig.vb[2] : b;
      var vb = fig.vb.slice(); vb[0] = lo; vb[2] = hi - lo;
      fig.plot.setAttribute('viewBox', vb.join(' '));
      var g = fig.querySelector('g.xticks'); while (g.firstChild) g.removeChild(g.firstChild);
      var x0 = +fig.plot.getAttribute('x'), w = +fig.plot.getAttribute('width');
      var y = +fig.plot.getAttribute('y') + +fig.plot.getAttribute('height') + 16;
      var d = step(lo, hi, 8);
      for (var v = Math.ceil(lo / d) * d; v <= hi + 1e-9 * d; v += d) {
        var t = document.createElementNS(NS, 'text');
        t.setAttribute('class', 'xtick'); t.setAttribute('x', x0 + (v - lo) / (hi - lo) * w); t.setAttribute('y', y);
        t.textContent = fmt(Math.abs(v) < 1e-12 * d ? 0 : v); g.appendChild(t);
      }
    });
  }
  function timeAt(fig, ev) {
    var r = fig.plot.getBoundingClientRect(), vb = fig.plot.getAttribute('viewBox').split(' ').map(Number);
    return vb[0] + (ev.clientX - r.left) / r.width * vb[2];
  }
  function nearest(ts, t) {
    var lo = 0, hi = ts.length - 1;
    while (hi - lo > 1) { var m = (lo + hi) >> 1; if (ts[m] < t) lo = m; else hi = m; }
    return Math.abs(ts[lo] - t) <= Math.abs(ts[hi] - t) ? lo : hi;
  }
  // index of the last sample at or before t, or -1
  function lastAtOrBefore(ts, t) {
    var lo = -1, hi = ts.length;
    while (hi - lo > 1) { var m = (lo + hi) >> 1; if (ts[m] <= t) lo = m; else hi = m; }
    return lo;
  }
  function valueAt(s, t) {
    if (!s.step) return s.y[nearest(s.t, t)];
    var i = lastAtOrBefore(s.t, t);
    return i < 0 ? s.before : s.y[i];
  }
  var drag = null;
  charts.forEach(function (fig) {
    var cursor = fig.querySelector('line.cursor'), sel = fig.querySelector('rect.selection');
    var out = fig.querySelector('div.readout');
    var xname = fig.getAttribute('data-x-name') || 't', xunit = fig.getAttribute('data-x-unit') || '';
    fig.plot.addEventListener('mousemove', function (ev) {
      var t = timeAt(fig, ev);
      cursor.setAttribute('x1', t); cursor.setAttribute('x2', t); cursor.style.display = 'inline';
      var parts = [xname + ' = ' + fmt(t) + (xunit ? ' ' + xunit : '')];
      fig.data.forEach(function (s) { if (s.t.length) parts.push(s.name + ' ' + fmt(valueAt(s, t))); });
      out.textContent = parts.join('   ');
      if (drag && drag.fig === fig) {
        sel.setAttribute('x', Math.min(drag.t, t)); sel.setAttribute('width', Math.abs(t - drag.t)); sel.style.display = 'inline';
      }
    });
    fig.plot.addEventListener('mouseleave', function () { cursor.style.display = 'none'; });
    fig.plot.addEventListener('mousedown', function (ev) { drag = {fig: fig, t: timeAt(fig, ev)}; ev.preventDefault(); });
    fig.plot.addEventListener('mouseup', function (ev) {
      if (!drag || drag.fig !== fig) return;
      var a = Math.min(drag.t, timeAt(fig, ev)), b = Math.max(drag.t, timeAt(fig, ev));
      sel.style.display = 'none'; drag = null;
      if (b - a > 1e-3 * fig.vb[2]) setRange(fig.getAttribute('data-zoom'), a, b);
    });
    fig.plot.addEventListener('dblclick', function () { setRange(fig.getAttribute('data-zoom'), fig.vb[0], fig.vb[0] + fig.vb[2]); });
  });
  var reset = document.getElementById('reset-zoom');
  if (reset && charts.length) reset.addEventListener('click', function () { setRange(null, 0, 0); });
  document.body.setAttribute('data-charts-ready', String(charts.length));
})();
)JS";
}

}  // namespace tiltwing
