// report.html: the base64 of the embedded video against RFC 4648's vectors and an independent decoder,
// the charts' SVG parsed back with libxml2 and compared with the plan's samples, the verdict colours,
// escaping, and that the page names nothing outside itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "eval/run_report.h"

namespace tiltwing {
namespace {

// a decoder written apart from the encoder: the alphabet searched, padding stripped
std::string decodeBase64(const std::string& s) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned buffer = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    const size_t v = alphabet.find(c);
    if (v == std::string::npos) throw std::runtime_error(std::string("not base64: ") + c);
    buffer = (buffer << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buffer >> bits) & 0xff);
    }
  }
  return out;
}

Plan straightPlan(int n, double t_f) {
  Plan p;
  p.resize(n);
  for (int i = 0; i < n; ++i) {
    const double t = t_f * i / (n - 1);
    p.t[i] = t;
    p.s[i] = p.x[i] = 10 * t;
    p.alt[i] = 2 * std::sin(t);
    p.v[i] = 1 + t;
    p.gamma[i] = 0.01 * t;
    p.iw[i] = 1.5 - 0.05 * t;
    p.alpha_e[i] = 0.1;
    p.thrust[i] = 5000 - 100 * t;
    p.torque[i] = 20 * std::cos(t);
  }
  return p;
}

SimLog flightLog(int n, double t_f) {
  SimLog s;
  s.resize(n);
  for (int i = 0; i < n; ++i) {
    const double t = t_f * i / (n - 1);
    s.t[i] = t;
    s.alt[i] = 2 * std::sin(t) + 0.1;
    s.v[i] = 1.1 + t;
    s.iw[i] = 1.5;
    s.thrust[i] = 4900;
  }
  return s;
}

nlohmann::json summaryWith(bool failing) {
  nlohmann::json r = nlohmann::json::array();
  r.push_back({{"check", "max_alt_dev_m <= 0.5"}, {"result", "pass"}, {"message", "0.1 <= 0.5"}, {"source", "a.yaml:3"}});
  if (failing) {
    r.push_back({{"check", "max_speed_err_mps <= 0.01"}, {"result", "fail"}, {"message", "0.1 > 0.01"}, {"source", "a.yaml:4"}});
  }
  return {{"scenario", "demo <b>&"},
          {"scenario_file", "scenarios/demo.yaml"},
          {"tracking", {{"controller", "tvlqr"}, {"max_alt_dev_m", 0.1}, {"wind", "calm"}}},
          {"planner", {{"status", "solved"}, {"duration_s", 10.0}}},
          {"checks", {{"passed", 1}, {"failed", failing ? 1 : 0}, {"results", r}}}};
}

std::vector<std::string> svgBlocks(const std::string& html) {
  std::vector<std::string> v;
  for (size_t p = html.find("<svg class=\"frame\""); p != std::string::npos; p = html.find("<svg class=\"frame\"", p + 1)) {
    // the frame holds one nested svg: its end is the second "</svg>"
    const size_t inner_end = html.find("</svg>", p);
    const size_t end = html.find("</svg>", inner_end + 6);
    v.push_back(html.substr(p, end + 6 - p));
  }
  return v;
}

// every polyline of one parsed SVG: name -> (t, y) pairs, y un-negated
std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>> polylines(const std::string& svg) {
  xmlDocPtr doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "chart.svg", nullptr, XML_PARSE_NONET);
  EXPECT_NE(doc, nullptr) << "the chart is not well-formed XML";
  std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>> out;
  if (!doc) return out;
  // the plot area is the one nested svg; its polylines in document order
  std::vector<xmlNodePtr> lines;
  for (xmlNodePtr c = xmlDocGetRootElement(doc)->children; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE || std::string(reinterpret_cast<const char*>(c->name)) != "svg") continue;
    for (xmlNodePtr l = c->children; l; l = l->next) {
      if (l->type == XML_ELEMENT_NODE && std::string(reinterpret_cast<const char*>(l->name)) == "polyline") lines.push_back(l);
    }
  }
  for (xmlNodePtr n : lines) {
    xmlChar* name = xmlGetProp(n, BAD_CAST "data-name");
    xmlChar* pts = xmlGetProp(n, BAD_CAST "points");
    std::vector<std::pair<double, double>> xy;
    std::string text(reinterpret_cast<const char*>(pts));
    for (char& ch : text) if (ch == ',') ch = ' ';
    std::istringstream in(text);
    double a, b;
    while (in >> a >> b) xy.push_back({a, -b});
    out.push_back({reinterpret_cast<const char*>(name), xy});
    xmlFree(name);
    xmlFree(pts);
  }
  xmlFreeDoc(doc);
  return out;
}

TEST(RunReport, Base64MatchesTheRfcVectorsAndAnIndependentDecoder) {
  EXPECT_EQ(base64Encode(""), "");
  EXPECT_EQ(base64Encode("f"), "Zg==");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Encode("foo"), "Zm9v");
  EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
  std::mt19937 rng(7);
  for (int len = 0; len < 70; ++len) {
    std::string bytes(len, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
    EXPECT_EQ(decodeBase64(base64Encode(bytes)), bytes) << len;
  }
}

TEST(RunReport, EmbedsTheVideoAndDrawsThePlanAndTheFlight) {
  const std::string video = ::testing::TempDir() + "run_report_test_video.mp4";
  std::string bytes(100003, '\0');
  std::mt19937 rng(3);
  for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
  std::ofstream(video, std::ios::binary) << bytes;

  const Plan plan = straightPlan(400, 12);
  const SimLog log = flightLog(10000, 12.5);
  const nlohmann::json sm = summaryWith(false);
  RunReportInput in;
  in.summary = &sm;
  in.plan = &plan;
  in.log = &log;
  in.video_file = video;
  in.video_name = "out/demo/transition.mp4";
  in.max_points = 1500;
  const std::string html = runReportHtml(in);
  std::remove(video.c_str());

  const std::string tag = "src=\"data:video/mp4;base64,";
  const size_t v = html.find(tag);
  ASSERT_NE(v, std::string::npos);
  const size_t v_end = html.find('"', v + tag.size());
  EXPECT_EQ(decodeBase64(html.substr(v + tag.size(), v_end - v - tag.size())), bytes);

  // self-contained: nothing fetched (the only URL is SVG's namespace name, which is never fetched)
  std::string rest = html;
  for (size_t p; (p = rest.find("http://www.w3.org/2000/svg")) != std::string::npos;) rest.erase(p, 26);
  EXPECT_EQ(rest.find("http:"), std::string::npos);
  EXPECT_EQ(rest.find("https:"), std::string::npos);
  EXPECT_EQ(rest.find("<link"), std::string::npos);
  EXPECT_EQ(rest.find("src=\"//"), std::string::npos);

  const std::vector<std::string> charts = svgBlocks(html);
  ASSERT_EQ(charts.size(), 7u);  // altitude, V, gamma, i_w, alpha_e, T, M
  const auto alt = polylines(charts[0]);
  ASSERT_EQ(alt.size(), 2u);
  EXPECT_EQ(alt[0].first, "plan");
  EXPECT_EQ(alt[1].first, "simulation");
  ASSERT_EQ(alt[0].second.size(), plan.size());  // 400 points: not decimated
  for (size_t i = 0; i < plan.size(); ++i) {
    EXPECT_NEAR(alt[0].second[i].first, plan.t[i], 1e-5 * std::max(1.0, plan.t[i]));
    EXPECT_NEAR(alt[0].second[i].second, plan.alt[i], 1e-5 * std::max(1.0, std::abs(plan.alt[i])));
  }
  // 10000 rows decimated to at most 1500 (+ the last), ending at the flight's end
  EXPECT_LE(alt[1].second.size(), 1501u);
  EXPECT_GE(alt[1].second.size(), 1000u);
  EXPECT_NEAR(alt[1].second.back().first, 12.5, 1e-9);
  // angles in degrees
  const auto iw = polylines(charts[3]);
  ASSERT_EQ(iw.size(), 2u);
  EXPECT_NEAR(iw[0].second.front().second, 1.5 * 180 / M_PI, 1e-3);

  EXPECT_NE(html.find("<span class=\"verdict pass\">PASS</span>"), std::string::npos);
  EXPECT_EQ(html.find("FAIL"), std::string::npos);
  EXPECT_NE(html.find("demo &lt;b&gt;&amp;"), std::string::npos);
  EXPECT_EQ(html.find("demo <b>"), std::string::npos);
  EXPECT_NE(html.find("<th>max_alt_dev_m</th><td>0.1</td>"), std::string::npos);
}

TEST(RunReport, AFailedCheckIsRedAndAMissingVideoIsAnError) {
  const Plan plan = straightPlan(50, 5);
  const SimLog log = flightLog(60, 5);
  const nlohmann::json sm = summaryWith(true);
  RunReportInput in;
  in.summary = &sm;
  in.plan = &plan;
  in.log = &log;
  const std::string html = runReportHtml(in);
  EXPECT_NE(html.find("<span class=\"verdict fail\">FAIL</span>"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"fail\"><td>fail</td><td>max_speed_err_mps &lt;= 0.01</td>"), std::string::npos);
  EXPECT_NE(html.find("made no video"), std::string::npos);

  in.video_file = ::testing::TempDir() + "no_such_video.mp4";
  try {
    runReportHtml(in);
    FAIL() << "a missing video was embedded";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_video.mp4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tiltwing
