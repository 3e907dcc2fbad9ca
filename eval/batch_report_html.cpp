#include "eval/batch_report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/xml_escape.h"
#include "eval/html_page.h"
#include "eval/svg_chart.h"

namespace tiltwing {
namespace {

// one colour per controller, in --controllers order (the first two are the run report's)
const char* const kColors[] = {"#1f5fa8", "#d9541e", "#2e7d32", "#7b1fa2", "#00838f", "#5d4037"};

std::string color(size_t i) { return kColors[i % (sizeof kColors / sizeof kColors[0])]; }

std::string pct(double f) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f%%", 100 * f);
  return b;
}

// "k / n (x%)" in a cell coloured by whether any sample failed
std::string rateCell(long k, long n) {
  const double f = n > 0 ? static_cast<double>(k) / static_cast<double>(n) : 0;
  return std::string("<td class=\"") + (k > 0 ? "fail" : "pass") + "\" data-count=\"" + std::to_string(k) + "\">" +
         std::to_string(k) + " / " + std::to_string(n) + " (" + pct(f) + ")</td>";
}

// the finished flights' values of `m` in display units, sorted: an unfinished flight's metrics cover
// part of the transition only (as in summary.json's statistics)
std::vector<double> finishedValues(const ControllerOutcome& o, const BatchMetric& m) {
  std::vector<double> v;
  for (const SampleRun& run : o.runs) {
    if (run.status != SimStatus::Ok) continue;
    const double x = m.value(run) * m.display_scale;
    if (std::isfinite(x)) v.push_back(x);
  }
  std::sort(v.begin(), v.end());
  return v;
}

// the ECDF chart of one metric, controllers overlaid, the thresholds of the checks on it marked
LineChart ecdfChart(const BatchReport& r, const BatchMetric& m) {
  LineChart c;
  c.id = std::string("ecdf_") + m.name;
  c.title = m.name;
  c.unit = "";
  c.x_name = m.label;
  c.x_unit = "";
  c.zoom_group = c.id;  // each metric has its own axis
  c.y_lo = -0.04, c.y_hi = 1.04;
  for (size_t k = 0; k < r.outcomes.size(); ++k) {
    ChartLine s;
    s.name = r.outcomes[k].controller;
    s.color = color(k);
    s.step = true;
    s.before = 0;
    s.x = finishedValues(r.outcomes[k], m);
    for (size_t i = 0; i < s.x.size(); ++i) s.y.push_back(static_cast<double>(i + 1) / static_cast<double>(s.x.size()));
    c.lines.push_back(std::move(s));
  }
  for (const Check& chk : r.criteria.checks) {
    if (chk.metric != std::string("tracking.") + m.name) continue;
    c.marks.push_back(chk.threshold * m.display_scale);
    if (chk.absolute) c.marks.push_back(-chk.threshold * m.display_scale);
    c.marks_label += (c.marks_label.empty() ? "check " : ", ") + chk.text;
  }
  return c;
}

// the chart's x range: its values and its marks, padded
void ecdfRange(const LineChart& c, double* x0, double* x1) {
  *x0 = INFINITY, *x1 = -INFINITY;
  for (const ChartLine& s : c.lines) {
    if (s.x.empty()) continue;
    *x0 = std::min(*x0, s.x.front());
    *x1 = std::max(*x1, s.x.back());
  }
  // a threshold far outside the values would squash them: marks widen the range only when near
  if (std::isfinite(*x0)) {
    const double w = std::max(*x1 - *x0, 1e-9 * std::max(1.0, std::abs(*x1)));
    for (double m : c.marks) {
      if (m >= *x0 - 2 * w && m <= *x1 + 2 * w) *x0 = std::min(*x0, m), *x1 = std::max(*x1, m);
    }
  }
  padRange(x0, x1);
}

void writeFailures(std::ostream& o, const BatchReport& r, const nlohmann::json& per) {
  o << "<section id=\"failures\"><h2>Failures</h2>\n<p class=\"sub\">Failure criteria: "
    << escapeXml(r.criteria.source) << ". A flight that does not finish fails every check, and a sample can fail "
       "several checks, so the rows below the first need not add up to it.</p>\n";
  o << "<table class=\"failures\"><tr><th></th>";
  for (const ControllerOutcome& c : r.outcomes) o << "<th>" << escapeXml(c.controller) << "</th>";
  o << "</tr>\n<tr class=\"rate\"><th>failure rate</th>";
  for (const ControllerOutcome& c : r.outcomes) {
    const nlohmann::json& pc = per.at(c.controller);
    o << rateCell(pc.at("failures").get<long>(), pc.at("samples").get<long>());
  }
  o << "</tr>\n<tr class=\"unfinished\"><th>&#8230; did not finish</th>";
  for (const ControllerOutcome& c : r.outcomes) {
    const nlohmann::json& pc = per.at(c.controller);
    o << rateCell(pc.at("samples").get<long>() - pc.at("completed").get<long>(), pc.at("samples").get<long>());
  }
  o << "</tr>\n";
  for (size_t k = 0; k < r.criteria.checks.size(); ++k) {
    o << "<tr class=\"check\"><th>&#8230; fails <code>" << escapeXml(r.criteria.checks[k].text) << "</code></th>";
    for (const ControllerOutcome& c : r.outcomes) {
      const nlohmann::json& pc = per.at(c.controller);
      o << rateCell(pc.at("checks").at(k).at("failures").get<long>(), pc.at("samples").get<long>());
    }
    o << "</tr>\n";
  }
  o << "</table></section>\n";
}

void writeStatistics(std::ostream& o, const BatchReport& r, const nlohmann::json& per) {
  o << "<section id=\"statistics\"><h2>Statistics</h2>\n<p class=\"sub\">Over the finished flights: mean / 95th "
       "percentile / max (n).</p>\n<table class=\"statistics\"><tr><th>metric</th>";
  for (const ControllerOutcome& c : r.outcomes) o << "<th>" << escapeXml(c.controller) << "</th>";
  o << "</tr>\n";
  for (const BatchMetric* m : batchReportMetrics()) {
    o << "<tr><th>" << escapeXml(m->label) << "</th>";
    for (const ControllerOutcome& c : r.outcomes) {
      const nlohmann::json& s = per.at(c.controller).at("metrics").at(m->name);
      const long n = s.at("n").get<long>();
      auto v = [&](const char* k) { return s.at(k).is_number() ? chartNumber(s.at(k).get<double>() * m->display_scale) : "-"; };
      o << "<td>" << (n > 0 ? v("mean") + " / " + v("p95") + " / " + v("max") : std::string("n/a")) << " (" << n
        << ")</td>";
    }
    o << "</tr>\n";
  }
  o << "</table></section>\n";
}

void writeDistributionsOfSamples(std::ostream& o, const nlohmann::json& d) {
  o << "<table class=\"metrics\"><caption>sampled</caption>\n";
  for (auto it = d.begin(); it != d.end(); ++it) {
    for (auto f = it.value().begin(); f != it.value().end(); ++f) {
      o << "<tr><th>" << escapeXml(it.key() + "." + f.key()) << "</th><td>"
        << escapeXml(f.value().is_string() ? f.value().get<std::string>() : f.value().dump()) << "</td></tr>\n";
    }
  }
  o << "</table>\n";
}

}  // namespace

std::vector<const BatchMetric*> batchReportMetrics() {
  std::vector<const BatchMetric*> v;
  for (const BatchMetric& m : batchMetrics()) {
    const std::string n = m.name;
    if (m.key || n == "max_alpha_e_deg" || n == "thrust_saturation_fraction" || n == "torque_saturation_fraction") {
      v.push_back(&m);
    }
  }
  return v;
}

std::string batchReportHtml(const BatchReport& r) {
  if (!r.scenario) throw std::invalid_argument("batch report: no scenario given");
  for (const ControllerOutcome& c : r.outcomes) {
    if (c.runs.size() != r.samples.size() || c.failed.size() != r.samples.size()) {
      throw std::invalid_argument("batch report: controller '" + c.controller + "' has " +
                                  std::to_string(c.runs.size()) + " runs for " + std::to_string(r.samples.size()) +
                                  " samples (judge the outcomes first)");
    }
  }
  const Scenario& sc = *r.scenario;
  const nlohmann::json summary = batchSummary(r);
  const nlohmann::json& per = summary.at("per_controller");
  std::ostringstream o;
  o << htmlPageStart(sc.name + ": batch");
  const long n = static_cast<long>(r.samples.size());
  o << "<h1>" << escapeXml(sc.name) << ": Monte Carlo batch</h1>\n<p class=\"sub\">scenario <code>"
    << escapeXml(sc.file) << "</code> &#183; seed <code id=\"seed\">" << r.seed << "</code> &#183; <span id=\"samples\">"
    << n << "</span> samples (" << r.first_sample << " to " << r.first_sample + n - 1 << ") &#183; controllers";
  for (const ControllerOutcome& c : r.outcomes) o << " <code>" << escapeXml(c.controller) << "</code>";
  o << " &#183; plan " << escapeXml(r.plan_source) << " &#183; " << escapeXml(versionsLine()) << "</p>\n";

  writeFailures(o, r, per);
  writeStatistics(o, r, per);

  o << "<section id=\"plots\"><h2>Distributions <button id=\"reset-zoom\" type=\"button\">reset zoom</button></h2>\n"
       "<p class=\"sub\">Empirical CDF of each metric over the finished flights: the share of them at or below a "
       "value. Dashed: the thresholds of the checks on the metric. Drag across a chart to zoom, double-click to zoom "
       "out; hover for values.</p>\n<div class=\"charts\">\n";
  for (const BatchMetric* m : batchReportMetrics()) {
    const LineChart c = ecdfChart(r, *m);
    bool any = false;
    for (const ChartLine& s : c.lines) any = any || !s.x.empty();
    if (!any) {
      o << "<p class=\"sub\"><code>" << escapeXml(m->name) << "</code>: no finished flight.</p>\n";
      continue;
    }
    double x0, x1;
    ecdfRange(c, &x0, &x1);
    writeLineChart(o, c, x0, x1);
  }
  o << "</div></section>\n";

  o << "<section id=\"setup\"><h2>Samples</h2>\n";
  writeDistributionsOfSamples(o, summary.at("distributions"));
  o << "</section>\n" << htmlPageEnd();
  return o.str();
}

void writeBatchReport(const std::string& path, const BatchReport& r) { writeFileAtomic(path, batchReportHtml(r)); }

}  // namespace tiltwing
