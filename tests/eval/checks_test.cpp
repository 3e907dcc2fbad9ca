// The checks' syntax, name resolution and evaluation; the JUnit report read back with libxml2; and
// the scenario's render: and checks: sections, whose errors name the file, the line and the key.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include "eval/checks.h"
#include "eval/junit_report.h"
#include "eval/scenario.h"

namespace tiltwing {
namespace {

// a summary shaped like the real one (the real schema is exercised through parseScenario below)
const nlohmann::json kSchema = {
    {"planner",
     {{"status", "solved"}, {"max_alpha_e_deg", 16.9}, {"duration_s", 21.3}, {"time_s", {{"p1", 0.5}, {"total", 1.8}}}}},
    {"tracking",
     {{"status", "ok"},
      {"max_alt_dev_m", 1.7},
      {"max_alpha_e_deg", 13.1},
      {"final_speed_err_mps", -0.4},
      {"tube_exit_fraction", nullptr}}}};

std::string parseError(const std::string& text) {
  try {
    parseCheck(text, "f.yaml:7", "checks[0]", kSchema);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Checks, SyntaxAndResolution) {
  Check c = parseCheck("max_alt_dev_m <= 5", "f.yaml:7", "checks[0]", kSchema);
  EXPECT_EQ(c.metric, "tracking.max_alt_dev_m");
  EXPECT_EQ(c.op, "<=");
  EXPECT_DOUBLE_EQ(c.threshold, 5);
  EXPECT_FALSE(c.absolute);
  // unqualified names in both objects resolve to the flown result; qualified ones as written
  EXPECT_EQ(parseCheck("max_alpha_e_deg<15", "", "", kSchema).metric, "tracking.max_alpha_e_deg");
  EXPECT_EQ(parseCheck("planner.max_alpha_e_deg < 17", "", "", kSchema).metric, "planner.max_alpha_e_deg");
  EXPECT_EQ(parseCheck("duration_s >= 1e1", "", "", kSchema).metric, "planner.duration_s");
  EXPECT_EQ(parseCheck("planner.time_s.total <= 60", "", "", kSchema).metric, "planner.time_s.total");
  c = parseCheck("  abs( final_speed_err_mps ) <= 0.5 ", "", "", kSchema);
  EXPECT_TRUE(c.absolute);
  EXPECT_EQ(c.metric, "tracking.final_speed_err_mps");
  // a non-finite metric (null in summary.json) is still a metric
  EXPECT_EQ(parseCheck("tube_exit_fraction <= 0.01", "", "", kSchema).metric, "tracking.tube_exit_fraction");
  EXPECT_EQ(metricNames(kSchema).size(), 8u);  // numbers only: not status, not the time_s group
}

TEST(Checks, ErrorsNameTheEntryAndSayWhy) {
  std::string e = parseError("max_alt_dev <= 5");
  EXPECT_NE(e.find("f.yaml:7: key 'checks[0]': check 'max_alt_dev <= 5': unknown metric 'max_alt_dev'"),
            std::string::npos) << e;
  EXPECT_NE(e.find("did you mean tracking.max_alt_dev_m?"), std::string::npos) << e;
  e = parseError("planner.time_s <= 5");
  EXPECT_NE(e.find("'planner.time_s' is a group"), std::string::npos) << e;
  EXPECT_NE(e.find("planner.time_s.total"), std::string::npos) << e;
  e = parseError("tracking.status <= 1");
  EXPECT_NE(e.find("'tracking.status' is not a number (it is string)"), std::string::npos) << e;
  EXPECT_NE(parseError("max_alt_dev_m = 5").find("expected a comparison"), std::string::npos);
  EXPECT_NE(parseError("max_alt_dev_m").find("no comparison"), std::string::npos);
  EXPECT_NE(parseError("max_alt_dev_m <= 5 m").find("threshold '5 m' is not a finite number"), std::string::npos);
  EXPECT_NE(parseError("max_alt_dev_m <= inf").find("not a finite number"), std::string::npos);
  EXPECT_NE(parseError("<= 5").find("no metric name"), std::string::npos);
  EXPECT_NE(parseError("abs(max_alt_dev_m <= 5").find("missing ')'"), std::string::npos);
}

TEST(Checks, EvaluationAtAndAroundTheThreshold) {
  auto eval = [](const std::string& text) { return evaluateCheck(parseCheck(text, "", "", kSchema), kSchema); };
  EXPECT_TRUE(eval("max_alt_dev_m <= 1.7").passed);  // equality passes <=
  EXPECT_FALSE(eval("max_alt_dev_m < 1.7").passed);
  EXPECT_TRUE(eval("max_alt_dev_m > 1").passed);
  EXPECT_FALSE(eval("max_alt_dev_m >= 2").passed);
  const CheckResult f = eval("max_alt_dev_m <= 1");
  ASSERT_TRUE(f.value.has_value());
  EXPECT_DOUBLE_EQ(*f.value, 1.7);
  EXPECT_EQ(f.message, "1.7 > 1");
  // abs() turns -0.4 into 0.4
  EXPECT_TRUE(eval("abs(final_speed_err_mps) <= 0.5").passed);
  EXPECT_FALSE(eval("final_speed_err_mps >= 0").passed);
  // no value never passes
  const CheckResult n = eval("tube_exit_fraction <= 0.01");
  EXPECT_FALSE(n.passed);
  EXPECT_FALSE(n.value.has_value());
  const CheckResult missing = evaluateCheck(parseCheck("max_alt_dev_m <= 5", "", "", kSchema), nlohmann::json::object());
  EXPECT_FALSE(missing.passed);
  EXPECT_NE(missing.message.find("summary.json has no tracking.max_alt_dev_m"), std::string::npos);
}

TEST(Checks, SummaryObjectCountsAndVerdict) {
  std::vector<Check> checks = {parseCheck("max_alt_dev_m <= 5", "f:1", "", kSchema),
                               parseCheck("max_alpha_e_deg <= 10", "f:2", "", kSchema)};
  std::vector<CheckResult> results;
  for (const Check& c : checks) results.push_back(evaluateCheck(c, kSchema));
  nlohmann::json j = checksSummary(checks, results, "");
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(j["total"], 2);
  EXPECT_EQ(j["failed"], 1);
  EXPECT_EQ(j["passed"], 1);
  EXPECT_EQ(j["results"][1]["result"], "fail");
  EXPECT_DOUBLE_EQ(j["results"][1]["value"].get<double>(), 13.1);
  EXPECT_EQ(j["results"][1]["source"], "f:2");
  j = checksSummary(checks, {}, "the plan stage failed");
  EXPECT_EQ(j["verdict"], "not_evaluated");
  EXPECT_EQ(j["results"][0]["result"], "not_evaluated");
  EXPECT_EQ(checksSummary({}, {}, "")["verdict"], "none");
}

// ---- JUnit, read back by libxml2 ----

struct XmlDoc {
  explicit XmlDoc(const std::string& text)
      : doc(xmlReadMemory(text.data(), static_cast<int>(text.size()), "junit.xml", nullptr, XML_PARSE_NONET)) {}
  ~XmlDoc() { xmlFreeDoc(doc); }
  xmlDocPtr doc;
};

std::string attr(xmlNodePtr n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return s;
}

std::vector<xmlNodePtr> children(xmlNodePtr n, const char* name) {
  std::vector<xmlNodePtr> out;
  for (xmlNodePtr c = n->children; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && xmlStrcmp(c->name, reinterpret_cast<const xmlChar*>(name)) == 0) {
      out.push_back(c);
    }
  }
  return out;
}

TEST(Junit, OneTestCasePerCheckWithMeasuredValueAndThreshold) {
  std::vector<Check> checks = {parseCheck("max_alt_dev_m <= 5", "ci.yaml:3", "", kSchema),
                               parseCheck("max_alpha_e_deg <= 10", "ci.yaml:4", "", kSchema)};
  std::vector<CheckResult> results;
  for (const Check& c : checks) results.push_back(evaluateCheck(c, kSchema));
  JunitRun run;
  run.suite = "tiltwing.ci<&>\"";  // markup in names must be escaped
  run.scenario_file = "ci.yaml";
  run.controller = "tvlqr";
  run.time_s = 1.5;
  XmlDoc x(junitXml(run, checks, results));
  ASSERT_NE(x.doc, nullptr) << "not well-formed XML";
  xmlNodePtr root = xmlDocGetRootElement(x.doc);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "testsuites");
  const auto suites = children(root, "testsuite");
  ASSERT_EQ(suites.size(), 1u);
  EXPECT_EQ(attr(suites[0], "name"), "tiltwing.ci<&>\"");
  EXPECT_EQ(attr(suites[0], "tests"), "2");
  EXPECT_EQ(attr(suites[0], "failures"), "1");
  EXPECT_EQ(attr(suites[0], "errors"), "0");
  const auto cases = children(suites[0], "testcase");
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(attr(cases[0], "name"), "max_alt_dev_m <= 5 [tracking.max_alt_dev_m]");
  EXPECT_TRUE(children(cases[0], "failure").empty());
  const auto failure = children(cases[1], "failure");
  ASSERT_EQ(failure.size(), 1u);
  EXPECT_EQ(attr(failure[0], "message"), "tracking.max_alpha_e_deg: 13.1 > 10");
  xmlChar* body = xmlNodeGetContent(failure[0]);
  const std::string text = reinterpret_cast<const char*>(body);
  xmlFree(body);
  EXPECT_EQ(text, "measured 13.1, required <= 10 (max_alpha_e_deg <= 10, ci.yaml:4)");
}

TEST(Junit, ChecksNotEvaluatedAreErrors) {
  std::vector<Check> checks = {parseCheck("max_alt_dev_m <= 5", "ci.yaml:3", "", kSchema)};
  JunitRun run;
  run.suite = "tiltwing.x";
  run.not_evaluated = "the run stopped in its plan stage";
  XmlDoc x(junitXml(run, checks, {}));
  ASSERT_NE(x.doc, nullptr);
  xmlNodePtr suite = children(xmlDocGetRootElement(x.doc), "testsuite")[0];
  EXPECT_EQ(attr(suite, "errors"), "1");
  EXPECT_EQ(attr(suite, "failures"), "0");
  const auto error = children(children(suite, "testcase")[0], "error");
  ASSERT_EQ(error.size(), 1u);
  EXPECT_EQ(attr(error[0], "message"), "not evaluated: the run stopped in its plan stage");
}

// ---- the scenario sections ----

const std::string kDir = std::string(TILTWING_SOURCE_DIR) + "/scenarios/";

std::string base(const std::string& extra) {
  return "name: t\naircraft: ../models/vahana.xml\npath:\n  type: level\n  length_m: 500\n"
         "boundary:\n  V0_mps: 0.5\n  Vf_mps: 40\n  iw0_deg: 75\n" + extra;
}

std::string scenarioError(const std::string& text) {
  try {
    parseScenario(text, kDir + "inline.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(RenderSection, MapsOntoVideoSettings) {
  const Scenario sc = parseScenario(base("render:\n  width: 640\n  height: 360\n  fps: 24\n  camera: chase\n"
                                         "  crf: 30\n  speed: 2.5\n  max_duration_s: 4\n  strip_charts: false\n"
                                         "  video: false\n  figure_size: [800, 500]\n"
                                         "  scenery:\n    tube: false\n    thrust_m_per_kN: 1.2\n"),
                                    kDir + "inline.yaml");
  const VideoSettings& v = sc.render.video_settings;
  EXPECT_EQ(v.width, 640);
  EXPECT_EQ(v.height, 360);
  EXPECT_EQ(v.fps, 24);
  EXPECT_EQ(v.camera, "chase");
  EXPECT_EQ(v.crf, 30);
  EXPECT_DOUBLE_EQ(v.speed, 2.5);
  EXPECT_DOUBLE_EQ(v.max_duration_s, 4);
  EXPECT_FALSE(v.strip_charts);
  EXPECT_FALSE(v.scenery.tube);
  EXPECT_DOUBLE_EQ(v.scenery.thrust_m_per_kN, 1.2);
  EXPECT_FALSE(sc.render.video);
  EXPECT_TRUE(sc.render.figures);
  EXPECT_EQ(sc.render.figure_settings.width, 800);
  EXPECT_EQ(v.title, "tiltwing: t");
  // defaults: the 1280x720 at 30 fps, automatic playback speed
  const Scenario d = parseScenario(base(""), kDir + "inline.yaml");
  EXPECT_EQ(d.render.video_settings.width, 1280);
  EXPECT_EQ(d.render.video_settings.height, 720);
  EXPECT_EQ(d.render.video_settings.fps, 30);
  EXPECT_EQ(d.render.video_settings.speed, 0);
  EXPECT_TRUE(d.render.video);
  EXPECT_EQ(parseScenario(base("render:\n  speed: auto\n"), kDir + "inline.yaml").render.video_settings.speed, 0);
}

TEST(RenderSection, BadSettingsNameFileLineAndKey) {
  std::string e = scenarioError(base("render:\n  width: 641\n"));
  EXPECT_NE(e.find("inline.yaml:11: key 'render.width': must be even"), std::string::npos) << e;
  e = scenarioError(base("render:\n  fps: 15\n  camera: drone\n"));
  EXPECT_NE(e.find("inline.yaml:12: key 'render.camera': unknown camera 'drone'"), std::string::npos) << e;
  e = scenarioError(base("render:\n  scenery:\n    thrust_m_per_kN: 0\n"));
  EXPECT_NE(e.find("inline.yaml:12: key 'render.scenery.thrust_m_per_kN': must be positive"), std::string::npos) << e;
  e = scenarioError(base("render:\n  speed: fast\n"));
  EXPECT_NE(e.find("key 'render.speed': expected 'auto' or a positive playback factor"), std::string::npos) << e;
  e = scenarioError(base("render:\n  fps: thirty\n"));
  EXPECT_NE(e.find("key 'render.fps': expected a number"), std::string::npos) << e;
  e = scenarioError(base("render:\n  resolution: 720p\n"));
  EXPECT_NE(e.find("unknown key 'render.resolution'"), std::string::npos) << e;
  e = scenarioError(base("render:\n  preset: quick\n"));
  EXPECT_NE(e.find("key 'render.preset'"), std::string::npos) << e;
}

TEST(ChecksSection, ResolvesAgainstTheRealSummary) {
  const Scenario sc = parseScenario(
      base("checks:\n  - max_alt_dev_m <= 5\n  - planner.final.V_mps >= 39.9\n  - planner.mesh.points < 5000\n"
           "  - abs(final_alt_dev_m) <= 1\n  - tracking.steps_per_s > 0\n"),
      kDir + "inline.yaml");
  ASSERT_EQ(sc.checks.size(), 5u);
  EXPECT_EQ(sc.checks[0].metric, "tracking.max_alt_dev_m");
  EXPECT_EQ(sc.checks[0].where, kDir + "inline.yaml:11");
  EXPECT_EQ(sc.checks[1].metric, "planner.final.V_mps");
  EXPECT_EQ(sc.checks[3].metric, "tracking.final_alt_dev_m");
  EXPECT_TRUE(sc.checks[3].absolute);
}

TEST(ChecksSection, UnknownMetricNamesFileAndLine) {
  std::string e = scenarioError(base("checks:\n  - max_alt_dev_m <= 5\n  - max_alt_dev <= 5\n"));
  EXPECT_NE(e.find("inline.yaml:12: key 'checks[1]': check 'max_alt_dev <= 5': unknown metric 'max_alt_dev'"),
            std::string::npos) << e;
  e = scenarioError(base("checks:\n  - {metric: max_alt_dev_m, max: 5}\n"));
  EXPECT_NE(e.find("inline.yaml:11: key 'checks[0]': expected a string"), std::string::npos) << e;
  e = scenarioError(base("checks: max_alt_dev_m <= 5\n"));
  EXPECT_NE(e.find("key 'checks': expected a list"), std::string::npos) << e;
}

}  // namespace
}  // namespace tiltwing
