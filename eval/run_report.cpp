#include "eval/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "common/atomic_file.h"
#include "common/xml_escape.h"
#include "eval/versions.h"

namespace tiltwing {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// chart geometry in CSS pixels: the plot area sits inside margins for the axis labels
constexpr int kWidth = 560, kHeight = 230;
constexpr int kLeft = 62, kRight = 12, kTop = 26, kBottom = 34;
constexpr int kPlotW = kWidth - kLeft - kRight, kPlotH = kHeight - kTop - kBottom;

// shortest round-trippable-enough text of a finite number (the charts need no more than 6 digits)
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

/// One line of a chart: samples (t, y) of one source.
struct Series {
  std::string name, color;
  bool dashed = false;
  std::vector<double> t, y;
};

/// A chart: its title, unit and lines, all on the flight's time axis.
struct Chart {
  std::string id, title, unit;
  std::vector<Series> series;
};

// every k-th sample so that at most max_points remain, the last one always kept
Series decimated(std::string name, std::string color, bool dashed, const std::vector<double>& t,
                 const std::vector<double>& y, double scale, int max_points) {
  Series s{std::move(name), std::move(color), dashed, {}, {}};
  const size_t n = std::min(t.size(), y.size());
  if (n == 0) return s;
  const size_t step = std::max<size_t>(1, (n + static_cast<size_t>(max_points) - 1) / static_cast<size_t>(max_points));
  for (size_t i = 0; i < n; i += step) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i])) continue;
    s.t.push_back(t[i]);
    s.y.push_back(y[i] * scale);
  }
  if ((n - 1) % step != 0 && std::isfinite(t[n - 1]) && std::isfinite(y[n - 1])) {
    s.t.push_back(t[n - 1]);
    s.y.push_back(y[n - 1] * scale);
  }
  return s;
}

// "nice" tick spacing (1, 2 or 5 times a power of ten) giving about `target` ticks over [lo, hi]
double tickStep(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  if (!(raw > 0)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}

// y range of all lines, padded by 5% (a flat line gets +-1)
void valueRange(const Chart& c, double* lo, double* hi) {
  *lo = INFINITY;
  *hi = -INFINITY;
  for (const Series& s : c.series) {
    for (double y : s.y) {
      *lo = std::min(*lo, y);
      *hi = std::max(*hi, y);
    }
  }
  if (!(*lo <= *hi)) *lo = 0, *hi = 1;
  if (*hi - *lo < 1e-9 * std::max(1.0, std::abs(*hi))) *lo -= 1, *hi += 1;
  const double pad = 0.05 * (*hi - *lo);
  *lo -= pad;
  *hi += pad;
}

void timeRange(const std::vector<Chart>& charts, double* t0, double* t1) {
  *t0 = INFINITY;
  *t1 = -INFINITY;
  for (const Chart& c : charts) {
    for (const Series& s : c.series) {
      if (s.t.empty()) continue;
      *t0 = std::min(*t0, s.t.front());
      *t1 = std::max(*t1, s.t.back());
    }
  }
  if (!(*t0 < *t1)) *t0 = 0, *t1 = 1;
}

// The chart as inline SVG. The plot area is a nested <svg> whose viewBox is in data units (seconds
// across, the value negated down, since SVG's y grows downwards), so that zooming in time is a change of
// its viewBox; the lines keep their width through vector-effect. Ticks on the y axis are fixed; the
// script redraws the time ticks after a zoom.
void writeChartSvg(std::ostream& o, const Chart& c, double t0, double t1) {
  double lo, hi;
  valueRange(c, &lo, &hi);
  o << "<figure class=\"chart\" id=\"" << c.id << "\">\n<figcaption>" << escapeXml(c.title) << " ["
    << escapeXml(c.unit) << "]";
  for (const Series& s : c.series) {
    o << " <span class=\"key\" style=\"color:" << s.color << "\">" << (s.dashed ? "- - " : "&#9472;&#9472; ")
      << escapeXml(s.name) << "</span>";
  }
  o << "</figcaption>\n";
  o << "<svg class=\"frame\" width=\"" << kWidth << "\" height=\"" << kHeight << "\" viewBox=\"0 0 " << kWidth << ' '
    << kHeight << "\" xmlns=\"http://www.w3.org/2000/svg\">\n";
  o << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kPlotW << "\" height=\"" << kPlotH
    << "\" class=\"area\"/>\n";
  // y ticks, fixed
  const double dy = tickStep(lo, hi, 5);
  for (double v = std::ceil(lo / dy) * dy; v <= hi + 1e-9 * dy; v += dy) {
    const double py = kTop + (hi - v) / (hi - lo) * kPlotH;
    o << "<line class=\"grid\" x1=\"" << kLeft << "\" x2=\"" << kLeft + kPlotW << "\" y1=\"" << num(py)
      << "\" y2=\"" << num(py) << "\"/><text class=\"ytick\" x=\"" << kLeft - 6 << "\" y=\"" << num(py + 4) << "\">"
      << num(std::abs(v) < 1e-12 * dy ? 0.0 : v) << "</text>\n";
  }
  // time ticks: a group the script rebuilds
  o << "<g class=\"xticks\">";
  const double dt = tickStep(t0, t1, 8);
  for (double v = std::ceil(t0 / dt) * dt; v <= t1 + 1e-9 * dt; v += dt) {
    const double px = kLeft + (v - t0) / (t1 - t0) * kPlotW;
    o << "<text class=\"xtick\" x=\"" << num(px) << "\" y=\"" << kTop + kPlotH + 16 << "\">"
      << num(std::abs(v) < 1e-12 * dt ? 0.0 : v) << "</text>";
  }
  o << "</g>\n<text class=\"xlabel\" x=\"" << kLeft + kPlotW / 2 << "\" y=\"" << kHeight - 3 << "\">t [s]</text>\n";
  o << "<svg class=\"plot\" x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kPlotW << "\" height=\"" << kPlotH
    << "\" viewBox=\"" << num(t0) << ' ' << num(-hi) << ' ' << num(t1 - t0) << ' ' << num(hi - lo)
    << "\" preserveAspectRatio=\"none\" data-t0=\"" << num(t0) << "\" data-t1=\"" << num(t1) << "\">\n";
  for (const Series& s : c.series) {
    o << "<polyline class=\"line\" data-name=\"" << escapeXml(s.name) << "\" stroke=\"" << s.color << "\""
      << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"";
    for (size_t i = 0; i < s.t.size(); ++i) o << (i ? " " : "") << num(s.t[i]) << ',' << num(-s.y[i]);
    o << "\"/>\n";
  }
  o << "<line class=\"cursor\" x1=\"0\" x2=\"0\" y1=\"" << num(-hi) << "\" y2=\"" << num(-lo) << "\"/>\n";
  o << "<rect class=\"selection\" x=\"0\" width=\"0\" y=\"" << num(-hi) << "\" height=\"" << num(hi - lo) << "\"/>\n";
  o << "</svg>\n</svg>\n<div class=\"readout\">&#160;</div>\n";
  // the same samples for the script's hover readout
  nlohmann::json data = nlohmann::json::array();
  for (const Series& s : c.series) data.push_back({{"name", s.name}, {"t", s.t}, {"y", s.y}});
  std::string text = data.dump();
  // "</" cannot close the script element early: JSON allows "\/" for "/"
  for (size_t p = text.find("</"); p != std::string::npos; p = text.find("</", p + 3)) text.replace(p, 2, "<\\/");
  o << "<script type=\"application/json\" class=\"data\">" << text << "</script>\n</figure>\n";
}

std::vector<Chart> makeCharts(const Plan& p, const SimLog& s, int max_points) {
  const char* kPlan = "#1f5fa8";  // the figures' plan blue
  const char* kSim = "#d9541e";   // and simulation orange
  auto pair = [&](const char* id, const char* title, const char* unit, const std::vector<double>& py,
                  const std::vector<double>& sy, double scale) {
    Chart c{id, title, unit, {}};
    c.series.push_back(decimated("plan", kPlan, true, p.t, py, scale, max_points));
    c.series.push_back(decimated("simulation", kSim, false, s.t, sy, scale, max_points));
    return c;
  };
  return {pair("altitude", "Altitude", "m", p.alt, s.alt, 1),
          pair("speed", "Airspeed V", "m/s", p.v, s.v, 1),
          pair("gamma", "Flight-path angle \xce\xb3", "deg", p.gamma, s.gamma, kDeg),
          pair("iw", "Tiltwing angle i_w", "deg", p.iw, s.iw, kDeg),
          pair("alpha_e", "Effective angle of attack \xce\xb1_e", "deg", p.alpha_e, s.alpha_e, kDeg),
          pair("thrust", "Thrust T", "N", p.thrust, s.thrust, 1),
          pair("torque", "Tilt torque M", "N m", p.torque, s.torque, 1)};
}

std::string cellText(const nlohmann::json& v) {
  if (v.is_number_float()) return num(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "-";
  return v.dump();
}

// the scalar entries of a summary section, as table rows
void writeScalarTable(std::ostream& o, const char* title, const nlohmann::json& section) {
  if (!section.is_object()) return;
  o << "<table class=\"metrics\"><caption>" << title << "</caption>\n";
  for (auto it = section.begin(); it != section.end(); ++it) {
    if (it.value().is_object() || it.value().is_array()) continue;
    o << "<tr><th>" << escapeXml(it.key()) << "</th><td>" << escapeXml(cellText(it.value())) << "</td></tr>\n";
  }
  o << "</table>\n";
}

void writeChecks(std::ostream& o, const nlohmann::json& checks) {
  const nlohmann::json results = checks.is_object() ? checks.value("results", nlohmann::json::array())
                                                    : nlohmann::json::array();
  const int failed = checks.is_object() ? checks.value("failed", 0) : 0;
  const bool pass = failed == 0;
  o << "<section id=\"checks\"><h2>Checks <span class=\"verdict " << (pass ? "pass" : "fail") << "\">"
    << (pass ? "PASS" : "FAIL") << "</span></h2>\n";
  if (results.empty()) {
    o << "<p>The scenario has no <code>checks:</code>.</p></section>\n";
    return;
  }
  o << "<table class=\"checks\"><tr><th>result</th><th>check</th><th>value</th><th>where</th></tr>\n";
  for (const nlohmann::json& r : results) {
    const std::string res = r.value("result", "");
    o << "<tr class=\"" << (res == "pass" ? "pass" : "fail") << "\"><td>" << escapeXml(res) << "</td><td>"
      << escapeXml(r.value("check", "")) << "</td><td>" << escapeXml(r.value("message", "")) << "</td><td>"
      << escapeXml(r.value("source", "")) << "</td></tr>\n";
  }
  o << "</table></section>\n";
}

std::string readBinary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw OutputError(path + ": cannot read the video to embed it in the report");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw OutputError(path + ": read error while embedding the video in the report");
  return bytes;
}

// Zoom (drag across any chart; double-click or the button resets) applies to every chart at once,
// since they share the time axis. Hover shows each line's value at the nearest sample.
const char* kScript = R"JS(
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
  function setRange(a, b) {
    charts.forEach(function (fig) {
      var vb = fig.vb.slice(); vb[0] = a; vb[2] = b - a;
      fig.plot.setAttribute('viewBox', vb.join(' '));
      var g = fig.querySelector('g.xticks'); while (g.firstChild) g.removeChild(g.firstChild);
      var x0 = +fig.plot.getAttribute('x'), w = +fig.plot.getAttribute('width');
      var y = +fig.plot.getAttribute('y') + +fig.plot.getAttribute('height') + 16;
      var d = step(a, b, 8);
      for (var v = Math.ceil(a / d) * d; v <= b + 1e-9 * d; v += d) {
        var t = document.createElementNS(NS, 'text');
        t.setAttribute('class', 'xtick'); t.setAttribute('x', x0 + (v - a) / (b - a) * w); t.setAttribute('y', y);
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
  var drag = null;
  charts.forEach(function (fig) {
    var cursor = fig.querySelector('line.cursor'), sel = fig.querySelector('rect.selection');
    var out = fig.querySelector('div.readout');
    fig.plot.addEventListener('mousemove', function (ev) {
      var t = timeAt(fig, ev);
      cursor.setAttribute('x1', t); cursor.setAttribute('x2', t); cursor.style.display = 'inline';
      var parts = ['t = ' + fmt(t) + ' s'];
      fig.data.forEach(function (s) { if (s.t.length) { var i = nearest(s.t, t); parts.push(s.name + ' ' + fmt(s.y[i])); } });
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
      if (b - a > 1e-3 * fig.vb[2]) setRange(a, b);
    });
    fig.plot.addEventListener('dblclick', function () { setRange(fig.vb[0], fig.vb[0] + fig.vb[2]); });
  });
  var reset = document.getElementById('reset-zoom');
  if (reset && charts.length) reset.addEventListener('click', function () { setRange(charts[0].vb[0], charts[0].vb[0] + charts[0].vb[2]); });
  document.body.setAttribute('data-charts-ready', String(charts.length));
})();
)JS";

const char* kStyle = R"CSS(
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em auto; max-width: 1200px; color: #222; padding: 0 1em; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; } h2 { font-size: 1.2em; margin-top: 1.4em; }
.sub { color: #666; margin-top: 0; }
.verdict { padding: 0.1em 0.6em; border-radius: 4px; color: #fff; font-size: 0.9em; }
.verdict.pass, tr.pass td:first-child { background: #2e7d32; color: #fff; }
.verdict.fail, tr.fail td:first-child { background: #c62828; color: #fff; }
table { border-collapse: collapse; margin: 0.5em 1.5em 0.5em 0; vertical-align: top; }
td, th { border: 1px solid #ddd; padding: 0.2em 0.5em; text-align: left; font-variant-numeric: tabular-nums; }
th { background: #f4f4f4; font-weight: 600; } caption { text-align: left; font-weight: 600; padding: 0.3em 0; }
table.metrics { display: inline-table; }
video { max-width: 100%; background: #000; }
.charts { display: flex; flex-wrap: wrap; gap: 0.5em 1.5em; }
figure.chart { margin: 0; } figcaption { font-weight: 600; } .key { font-weight: normal; margin-left: 0.8em; }
svg.frame text { font-size: 11px; fill: #444; } .ytick { text-anchor: end; } .xtick, .xlabel { text-anchor: middle; }
.area { fill: #fff; stroke: #bbb; } .grid { stroke: #eee; }
.line { fill: none; stroke-width: 1.6; vector-effect: non-scaling-stroke; }
.cursor { stroke: #888; stroke-width: 1; vector-effect: non-scaling-stroke; display: none; }
.selection { fill: rgba(31, 95, 168, 0.15); display: none; }
svg.plot { cursor: crosshair; }
.readout { font-size: 12px; color: #333; min-height: 1.4em; white-space: pre; }
code { background: #f4f4f4; padding: 0 0.2em; }
)CSS";

}  // namespace

std::string base64Encode(const std::string& bytes) {
  static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    o += kAlphabet[(v >> 18) & 63];
    o += kAlphabet[(v >> 12) & 63];
    o += kAlphabet[(v >> 6) & 63];
    o += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    o += kAlphabet[(v >> 18) & 63];
    o += kAlphabet[(v >> 12) & 63];
    o += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    o += '=';
  }
  return o;
}

std::string runReportHtml(const RunReportInput& in) {
  static const nlohmann::json kEmpty = nlohmann::json::object();
  const nlohmann::json& sm = in.summary ? *in.summary : kEmpty;
  const std::string name = sm.value("scenario", std::string("tiltwing run"));
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>tiltwing: "
    << escapeXml(name) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  const nlohmann::json checks = sm.value("checks", kEmpty);
  const bool pass = !checks.is_object() || checks.value("failed", 0) == 0;
  o << "<h1>" << escapeXml(name) << " <span class=\"verdict " << (pass ? "pass" : "fail") << "\">"
    << (pass ? "PASS" : "FAIL") << "</span></h1>\n";
  o << "<p class=\"sub\">scenario <code>" << escapeXml(sm.value("scenario_file", std::string("?"))) << "</code>";
  const nlohmann::json tracking = sm.value("tracking", kEmpty);
  if (tracking.contains("controller")) o << " &#183; controller <code>" << escapeXml(cellText(tracking["controller"])) << "</code>";
  if (tracking.contains("wind")) o << " &#183; wind <code>" << escapeXml(cellText(tracking["wind"])) << "</code>";
  // the versions as `tiltwing --version` prints them, one line each, joined with commas
  std::istringstream lines(versionText());
  std::string versions, line;
  while (std::getline(lines, line)) versions += (versions.empty() ? "" : ", ") + line;
  o << " &#183; " << escapeXml(versions) << "</p>\n";

  writeChecks(o, checks);

  o << "<section id=\"video\"><h2>Video</h2>\n";
  if (in.video_file.empty()) {
    o << "<p>This run made no video (<code>--no-video</code>).</p>\n";
  } else {
    o << "<video id=\"transition\" controls preload=\"auto\" muted src=\"data:video/mp4;base64,"
      << base64Encode(readBinary(in.video_file)) << "\"></video>\n<p class=\"sub\">"
      << escapeXml(in.video_name) << "</p>\n";
  }
  o << "</section>\n";

  if (in.plan && in.log) {
    const std::vector<Chart> charts = makeCharts(*in.plan, *in.log, std::max(2, in.max_points));
    double t0, t1;
    timeRange(charts, &t0, &t1);
    o << "<section id=\"plots\"><h2>Plan against simulation <button id=\"reset-zoom\" type=\"button\">reset "
         "zoom</button></h2>\n<p class=\"sub\">Drag across a chart to zoom in time (all charts follow), double-click "
         "to zoom out; hover for values.</p>\n<div class=\"charts\">\n";
    for (const Chart& c : charts) writeChartSvg(o, c, t0, t1);
    o << "</div></section>\n";
  }

  o << "<section id=\"metrics\"><h2>Metrics</h2>\n";
  writeScalarTable(o, "tracking", tracking);
  writeScalarTable(o, "planner", sm.value("planner", kEmpty));
  o << "</section>\n<script>" << kScript << "</script>\n</body>\n</html>\n";
  return o.str();
}

void writeRunReport(const std::string& path, const RunReportInput& in) { writeFileAtomic(path, runReportHtml(in)); }

}  // namespace tiltwing
