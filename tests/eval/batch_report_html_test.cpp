// report.html of `tiltwing batch`: a made-up batch (random metrics, ties, an unfinished flight) is
// written both as batch.csv and as the page; the page, parsed back with libxml2's HTML parser, must
// show the failure counts per controller and check and the ECDF steps that a separate reading of
// batch.csv gives. Also: the seed, sample count and versions, escaping, nothing fetched, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <libxml/HTMLparser.h>
#include <libxml/tree.h>

#include "eval/batch_metrics.h"
#include "eval/batch_report.h"
#include "eval/batch_report_html.h"
#include "eval/scenario.h"

namespace tiltwing {
namespace {

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

// one CSV line split into fields, quotes ("" inside) undone: written apart from batch_report.cpp
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// batch.csv as rows of column name -> text
std::vector<std::map<std::string, std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = csvFields(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = csvFields(line);
    EXPECT_EQ(f.size(), head.size()) << line;
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < head.size() && i < f.size(); ++i) row[head[i]] = f[i];
    rows.push_back(row);
  }
  return rows;
}

std::string attr(xmlNodePtr n, const char* name) {
  xmlChar* v = xmlGetProp(n, BAD_CAST name);
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return s;
}

std::string text(xmlNodePtr n) {
  xmlChar* v = xmlNodeGetContent(n);
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return s;
}

bool is(xmlNodePtr n, const char* tag) {
  return n->type == XML_ELEMENT_NODE && std::string(reinterpret_cast<const char*>(n->name)) == tag;
}

// every element under `n` (depth first) with the tag `tag`
void collect(xmlNodePtr n, const char* tag, std::vector<xmlNodePtr>* out) {
  for (xmlNodePtr c = n; c; c = c->next) {
    if (is(c, tag)) out->push_back(c);
    if (c->children) collect(c->children, tag, out);
  }
}

std::vector<xmlNodePtr> under(xmlNodePtr n, const char* tag) {
  std::vector<xmlNodePtr> v;
  if (n->children) collect(n->children, tag, &v);
  return v;
}

// a batch of `n` samples under two controllers with metrics drawn at random (seeded), judged by the
// scenario's default thresholds
struct MadeUpBatch {
  Scenario sc;
  BatchReport r;

  explicit MadeUpBatch(long n) {
    sc = parseScenario("name: demo\naircraft: " + kModel +
                           "\npath: {type: level, length_m: 120}\nmesh: {steps: 240}\n"
                           "boundary: {V0_mps: 0.5, Vf_mps: 20, iw0_deg: 75}\n"
                           "batch:\n  gust: {amplitude_mps: {uniform: [1, 4]}}\n",
                       "made_up <b>&.yaml");  // a name escaping must handle (scenario names cannot)
    r.scenario = &sc;
    r.seed = 42;
    r.first_sample = 10;
    r.plan_source = "planned";
    r.criteria = failureCriteria(sc);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    for (long i = 0; i < n; ++i) r.samples.push_back({10 + i, 1000 + static_cast<uint64_t>(i), {}, {}});
    for (const char* name : {"open_loop", "tvlqr"}) {
      ControllerOutcome o;
      o.controller = name;
      for (long i = 0; i < n; ++i) {
        SampleRun run;
        TrackingMetrics& m = run.metrics;
        m.max_alt_dev_m = 8 * u(rng);
        m.rms_path_dev_m = u(rng);
        m.max_speed_err_mps = 3 * u(rng);
        m.max_ground_speed_err_mps = 4 * u(rng);
        m.max_alpha_e_deg = 25 * u(rng);
        m.max_loaded_alpha_e_deg = 5 + 15 * u(rng);
        m.saturation_fraction = u(rng) < 0.5 ? 0 : u(rng);
        m.thrust_saturation_fraction = u(rng) * 0.2;
        m.torque_saturation_fraction = u(rng) * 0.3;
        m.energy_J = 1e6 + 2e6 * u(rng);
        m.final_ground_speed_err_mps = 4 * u(rng) - 2;
        run.tube.max_air_deg = 3 * u(rng);
        run.tube.max_ground_deg = 3 * u(rng);
        o.runs.push_back(run);
      }
      o.runs[1].metrics.max_alt_dev_m = o.runs[0].metrics.max_alt_dev_m;  // a tie: one riser of two steps
      o.runs[2].status = SimStatus::Diverged;                             // fails every check, not drawn
      o.runs[2].message = "diverged, at t = 3 s";
      judgeOutcome(r.criteria, sc, &o);
      r.outcomes.push_back(o);
    }
  }
};

TEST(BatchReportHtml, ShowsTheFailuresAndDistributionsOfBatchCsv) {
  MadeUpBatch b(23);
  const std::string csv = ::testing::TempDir() + "batch_report_html_test.csv";
  writeBatchCsv(csv, b.r);
  const std::string html = batchReportHtml(b.r);
  const std::vector<std::map<std::string, std::string>> rows = readCsv(csv);
  std::remove(csv.c_str());
  ASSERT_EQ(rows.size(), 2u * 23u);

  htmlDocPtr doc = htmlReadMemory(html.data(), static_cast<int>(html.size()), "report.html", "utf-8",
                                  HTML_PARSE_NONET | HTML_PARSE_NOERROR | HTML_PARSE_NOWARNING);
  ASSERT_NE(doc, nullptr);
  xmlNodePtr root = xmlDocGetRootElement(doc);

  // the failures table: one column per controller, in order; counts as data-count
  std::vector<xmlNodePtr> tables = under(root, "table");
  xmlNodePtr failures = nullptr;
  for (xmlNodePtr t : tables) failures = attr(t, "class") == "failures" ? t : failures;
  ASSERT_NE(failures, nullptr);
  const std::vector<std::string> controllers = {"open_loop", "tvlqr"};
  std::map<std::string, std::vector<long>> shown;  // row label -> count per controller
  for (xmlNodePtr tr : under(failures, "tr")) {
    std::vector<xmlNodePtr> th = under(tr, "th"), td = under(tr, "td");
    if (td.empty()) continue;
    ASSERT_EQ(td.size(), controllers.size());
    for (xmlNodePtr c : td) {
      shown[text(th[0])].push_back(std::stol(attr(c, "data-count")));
      // the colour says whether any sample failed
      EXPECT_EQ(attr(c, "class"), std::stol(attr(c, "data-count")) > 0 ? "fail" : "pass");
    }
  }
  for (size_t k = 0; k < controllers.size(); ++k) {
    long failed = 0, unfinished = 0, n = 0;
    std::map<std::string, long> by_check;
    for (const auto& row : rows) {
      if (row.at("controller") != controllers[k]) continue;
      ++n;
      failed += row.at("failed") == "1";
      unfinished += row.at("status") != "ok";
      std::istringstream list(row.at("failed_checks"));
      for (std::string c; std::getline(list, c, ';');) ++by_check[c];
    }
    EXPECT_EQ(n, 23);
    EXPECT_EQ(shown.at("failure rate")[k], failed) << controllers[k];
    EXPECT_EQ(shown.at("\xe2\x80\xa6 did not finish")[k], unfinished) << controllers[k];
    EXPECT_EQ(unfinished, 1);
    for (const char* c : {"max_alt_dev_m <= 5", "max_loaded_alpha_e_deg <= 15", "abs(final_ground_speed_err_mps) <= 1"}) {
      EXPECT_EQ(shown.at(std::string("\xe2\x80\xa6 fails ") + c)[k], by_check[c]) << controllers[k] << " " << c;
    }
    EXPECT_GT(failed, 0);
    EXPECT_LT(failed, n);
  }

  // one ECDF per drawn metric; each controller's line steps up by 1/n at each finished flight's value
  std::map<std::string, xmlNodePtr> figures;
  for (xmlNodePtr f : under(root, "figure")) figures[attr(f, "id")] = f;
  const std::vector<const BatchMetric*> drawn = batchReportMetrics();
  ASSERT_EQ(figures.size(), drawn.size());
  for (const char* must : {"max_alt_dev_m", "max_speed_err_mps", "max_alpha_e_deg", "torque_saturation_fraction"}) {
    EXPECT_TRUE(figures.count(std::string("ecdf_") + must)) << must;
  }
  for (const BatchMetric* m : drawn) {
    xmlNodePtr fig = figures.at(std::string("ecdf_") + m->name);
    const std::vector<xmlNodePtr> lines = under(fig, "polyline");
    ASSERT_EQ(lines.size(), controllers.size()) << m->name;
    for (size_t k = 0; k < controllers.size(); ++k) {
      EXPECT_EQ(attr(lines[k], "data-name"), controllers[k]);
      std::vector<double> expect;
      for (const auto& row : rows) {
        if (row.at("controller") == controllers[k] && row.at("status") == "ok") {
          expect.push_back(std::stod(row.at(m->name)) * m->display_scale);
        }
      }
      std::sort(expect.begin(), expect.end());
      ASSERT_EQ(expect.size(), 22u);
      std::string pts = attr(lines[k], "points");
      std::replace(pts.begin(), pts.end(), ',', ' ');
      std::istringstream in(pts);
      std::vector<std::pair<double, double>> xy;
      for (double x, y; in >> x >> y;) xy.push_back({x, -y});
      // start at 0, a riser (two points) per value, then the end at 1
      ASSERT_EQ(xy.size(), 2 * expect.size() + 2) << m->name;
      EXPECT_EQ(xy.front().second, 0);
      EXPECT_EQ(xy.back().second, 1);
      for (size_t i = 0; i < expect.size(); ++i) {
        const double tol = 1e-5 * std::max(1.0, std::abs(expect[i]));
        EXPECT_NEAR(xy[1 + 2 * i].first, expect[i], tol) << m->name << " " << i;
        EXPECT_NEAR(xy[2 + 2 * i].first, expect[i], tol) << m->name << " " << i;
        EXPECT_NEAR(xy[1 + 2 * i].second, static_cast<double>(i) / 22, 1e-5);
        EXPECT_NEAR(xy[2 + 2 * i].second, static_cast<double>(i + 1) / 22, 1e-5);
      }
    }
  }
  // the thresholds of the default checks are marked on their metrics
  bool mark5 = false;
  for (xmlNodePtr l : under(figures.at("ecdf_max_alt_dev_m"), "line")) mark5 = mark5 || (attr(l, "class") == "mark" && attr(l, "x1") == "5");
  EXPECT_TRUE(mark5);

  // what batch, and which build
  std::string seed, samples;
  for (xmlNodePtr c : under(root, "code")) seed = attr(c, "id") == "seed" ? text(c) : seed;
  for (xmlNodePtr s : under(root, "span")) samples = attr(s, "id") == "samples" ? text(s) : samples;
  EXPECT_EQ(seed, "42");
  EXPECT_EQ(samples, "23");
  EXPECT_NE(html.find("(10 to 32)"), std::string::npos);
  EXPECT_NE(html.find("tiltwing "), std::string::npos);
  EXPECT_NE(html.find("MuJoCo"), std::string::npos);
  xmlFreeDoc(doc);

  EXPECT_NE(html.find("made_up &lt;b&gt;&amp;.yaml"), std::string::npos);
  EXPECT_EQ(html.find("made_up <b>"), std::string::npos);
  // self-contained: the only URL is SVG's namespace name, which is never fetched
  std::string rest = html;
  for (size_t p; (p = rest.find("http://www.w3.org/2000/svg")) != std::string::npos;) rest.erase(p, 26);
  EXPECT_EQ(rest.find("http:"), std::string::npos);
  EXPECT_EQ(rest.find("https:"), std::string::npos);
  EXPECT_EQ(rest.find("<link"), std::string::npos);
}

TEST(BatchReportHtml, BadInputIsAClearError) {
  BatchReport none;
  EXPECT_THROW(batchReportHtml(none), std::invalid_argument);
  MadeUpBatch b(4);
  b.r.outcomes[1].runs.pop_back();
  try {
    batchReportHtml(b.r);
    FAIL() << "outcomes shorter than the samples were drawn";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'tvlqr' has 3 runs for 4 samples"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tiltwing
