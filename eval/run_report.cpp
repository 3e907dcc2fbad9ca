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
#include "eval/html_page.h"
#include "eval/svg_chart.h"

namespace tiltwing {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// every k-th sample so that at most max_points remain, the last one always kept
ChartLine decimated(std::string name, std::string color, bool dashed, const std::vector<double>& t,
                    const std::vector<double>& y, double scale, int max_points) {
  ChartLine s;
  s.name = std::move(name);
  s.color = std::move(color);
  s.dashed = dashed;
  const size_t n = std::min(t.size(), y.size());
  if (n == 0) return s;
  const size_t step = std::max<size_t>(1, (n + static_cast<size_t>(max_points) - 1) / static_cast<size_t>(max_points));
  for (size_t i = 0; i < n; i += step) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i])) continue;
    s.x.push_back(t[i]);
    s.y.push_back(y[i] * scale);
  }
  if ((n - 1) % step != 0 && std::isfinite(t[n - 1]) && std::isfinite(y[n - 1])) {
    s.x.push_back(t[n - 1]);
    s.y.push_back(y[n - 1] * scale);
  }
  return s;
}

std::vector<LineChart> makeCharts(const Plan& p, const SimLog& s, int max_points) {
  const char* kPlan = "#1f5fa8";  // the figures' plan blue
  const char* kSim = "#d9541e";   // and simulation orange
  auto pair = [&](const char* id, const char* title, const char* unit, const std::vector<double>& py,
                  const std::vector<double>& sy, double scale) {
    LineChart c;
    c.id = id, c.title = title, c.unit = unit;
    c.lines.push_back(decimated("plan", kPlan, true, p.t, py, scale, max_points));
    c.lines.push_back(decimated("simulation", kSim, false, s.t, sy, scale, max_points));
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
  if (v.is_number_float()) return chartNumber(v.get<double>());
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
  o << htmlPageStart(name);
  const nlohmann::json checks = sm.value("checks", kEmpty);
  const bool pass = !checks.is_object() || checks.value("failed", 0) == 0;
  o << "<h1>" << escapeXml(name) << " <span class=\"verdict " << (pass ? "pass" : "fail") << "\">"
    << (pass ? "PASS" : "FAIL") << "</span></h1>\n";
  o << "<p class=\"sub\">scenario <code>" << escapeXml(sm.value("scenario_file", std::string("?"))) << "</code>";
  const nlohmann::json tracking = sm.value("tracking", kEmpty);
  if (tracking.contains("controller")) o << " &#183; controller <code>" << escapeXml(cellText(tracking["controller"])) << "</code>";
  if (tracking.contains("wind")) o << " &#183; wind <code>" << escapeXml(cellText(tracking["wind"])) << "</code>";
  o << " &#183; " << escapeXml(versionsLine()) << "</p>\n";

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
    const std::vector<LineChart> charts = makeCharts(*in.plan, *in.log, std::max(2, in.max_points));
    double t0, t1;
    chartsXRange(charts, &t0, &t1);
    o << "<section id=\"plots\"><h2>Plan against simulation <button id=\"reset-zoom\" type=\"button\">reset "
         "zoom</button></h2>\n<p class=\"sub\">Drag across a chart to zoom in time (all charts follow), double-click "
         "to zoom out; hover for values.</p>\n<div class=\"charts\">\n";
    for (const LineChart& c : charts) writeLineChart(o, c, t0, t1);
    o << "</div></section>\n";
  }

  o << "<section id=\"metrics\"><h2>Metrics</h2>\n";
  writeScalarTable(o, "tracking", tracking);
  writeScalarTable(o, "planner", sm.value("planner", kEmpty));
  o << "</section>\n" << htmlPageEnd();
  return o.str();
}

void writeRunReport(const std::string& path, const RunReportInput& in) { writeFileAtomic(path, runReportHtml(in)); }

}  // namespace tiltwing
