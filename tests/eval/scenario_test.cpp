// Strict scenario validation: each bad input names the file, the line and the key.
#include <string>

#include <gtest/gtest.h>

#include "eval/scenario.h"

namespace tiltwing {
namespace {

const std::string kDir = std::string(TILTWING_SOURCE_DIR) + "/scenarios/";

std::string base(const std::string& extra_boundary = "", const std::string& extra = "") {
  return "name: t\naircraft: ../models/vahana.xml\npath:\n  type: level\n  length_m: 500\n"
         "boundary:\n  V0_mps: 0.5\n  Vf_mps: 40\n  iw0_deg: 75\n" +
         extra_boundary + extra;
}

std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, kDir + "inline.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, MinimalScenarioParses) {
  const Scenario sc = parseScenario(base(), kDir + "inline.yaml");
  EXPECT_EQ(sc.name, "t");
  EXPECT_DOUBLE_EQ(sc.boundary.vf, 40);
  EXPECT_NEAR(sc.boundary.iw0, 75 * M_PI / 180, 1e-15);
}

TEST(Scenario, UnknownKeyNamesFileLineAndKey) {
  const std::string e = errorOf(base("  V_final: 3\n"));
  EXPECT_NE(e.find("inline.yaml:10"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'boundary.V_final'"), std::string::npos) << e;
}

TEST(Scenario, WrongTypeIsReported) {
  const std::string e = errorOf(base("", "p1:\n  time_weight: fast\n"));
  EXPECT_NE(e.find("inline.yaml:11"), std::string::npos) << e;
  EXPECT_NE(e.find("p1.time_weight"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(Scenario, OutOfRangeIsReported) {
  const std::string e = errorOf(base("", "tube:\n  alpha_e_max_deg: 120\n"));
  EXPECT_NE(e.find("tube.alpha_e_max_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("outside"), std::string::npos) << e;
}

TEST(Scenario, P1SolverAcceptsStructuredAndListsTheValues) {
  const Scenario sc = parseScenario(base("", "p1:\n  solver: structured\n"), kDir + "inline.yaml");
  EXPECT_EQ(sc.planner.p1.solver, SpeedProfileSettings::Solver::Structured);
  const std::string e = errorOf(base("", "p1:\n  solver: mumps\n"));
  EXPECT_NE(e.find("p1.solver"), std::string::npos) << e;
  for (const char* v : {"auto", "clp", "glpk", "ipopt", "cutting_plane", "structured"})
    EXPECT_NE(e.find(v), std::string::npos) << v << " missing from: " << e;
}

TEST(Scenario, RefineSolverAcceptsIpoptAndStructuredOnly) {
  EXPECT_FALSE(parseScenario(base("", ""), kDir + "inline.yaml").planner.refine.structured);
  const Scenario sc = parseScenario(base("", "refine:\n  solver: structured\n"), kDir + "inline.yaml");
  EXPECT_TRUE(sc.planner.refine.structured);
  const std::string e = errorOf(base("", "refine:\n  solver: mumps\n"));
  EXPECT_NE(e.find("refine.solver"), std::string::npos) << e;
  EXPECT_NE(e.find("structured"), std::string::npos) << e;
}

TEST(Scenario, MpcSettingsParseForAnyControllerType) {
  const std::string mpc =
      "controller:\n  type: mpc\n  mpc:\n    horizon_s: 2\n    update_hz: 10\n    thrust_rate_Nps: 3000\n"
      "    torque_rate_Nmps: 150\n    alpha_e_max_deg: 14\n    speed_margin_mps: 1\n    soft_weight: 500\n"
      "    soft_linear: 50\n    max_iter: 12\n    time_budget_ms: 8\n    warm_start: false\n"
      "    prestabilised: false\n    ancillary_feedback: true\n    solver: riccati\n";
  const Scenario sc = parseScenario(base("", mpc), kDir + "inline.yaml");
  EXPECT_EQ(sc.controller.type.name, "mpc");
  const MpcSettings& m = sc.controller.mpc;
  EXPECT_DOUBLE_EQ(m.horizon_s, 2);
  EXPECT_DOUBLE_EQ(m.update_hz, 10);
  EXPECT_DOUBLE_EQ(m.thrust_rate_Nps, 3000);
  EXPECT_DOUBLE_EQ(m.torque_rate_Nmps, 150);
  EXPECT_DOUBLE_EQ(m.alpha_e_max_deg, 14);
  EXPECT_DOUBLE_EQ(m.speed_margin_mps, 1);
  EXPECT_DOUBLE_EQ(m.soft_weight, 500);
  EXPECT_DOUBLE_EQ(m.soft_linear, 50);
  EXPECT_EQ(m.max_iter, 12);
  EXPECT_DOUBLE_EQ(m.time_budget_ms, 8);
  EXPECT_FALSE(m.warm_start);
  EXPECT_TRUE(m.ancillary_feedback);
  EXPECT_EQ(m.solver, MpcSolver::Riccati);
  EXPECT_FALSE(m.prestabilised);
  // the defaults of sim/mpc_settings.h when absent; the block is read for tvlqr too (a batch's
  // --controllers may add mpc)
  const Scenario d = parseScenario(base(), kDir + "inline.yaml");
  EXPECT_DOUBLE_EQ(d.controller.mpc.horizon_s, MpcSettings().horizon_s);
  EXPECT_TRUE(d.controller.mpc.warm_start);
  EXPECT_EQ(d.controller.mpc.solver, MpcSolver::Structured);
  EXPECT_TRUE(d.controller.mpc.prestabilised);
  const Scenario t = parseScenario(base("", "controller:\n  type: tvlqr\n  mpc:\n    horizon_s: 3\n"), kDir + "inline.yaml");
  EXPECT_DOUBLE_EQ(t.controller.mpc.horizon_s, 3);
}

TEST(Scenario, MpcSettingsAreStrict) {
  std::string e = errorOf(base("", "controller:\n  type: mpc\n  mpc:\n    horizon: 2\n"));
  EXPECT_NE(e.find("inline.yaml:13"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'controller.mpc.horizon'"), std::string::npos) << e;
  e = errorOf(base("", "controller:\n  mpc:\n    max_iter: -1\n"));
  EXPECT_NE(e.find("controller.mpc.max_iter"), std::string::npos) << e;
  EXPECT_NE(e.find("outside"), std::string::npos) << e;
  e = errorOf(base("", "controller:\n  mpc:\n    horizon_s: long\n"));
  EXPECT_NE(e.find("controller.mpc.horizon_s"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
  e = errorOf(base("", "controller:\n  mpc:\n    warm_start: 3\n"));
  EXPECT_NE(e.find("controller.mpc.warm_start"), std::string::npos) << e;
  e = errorOf(base("", "controller:\n  mpc:\n    ancillary_feedback: true\n"));
  EXPECT_NE(e.find("controller.mpc.ancillary_feedback"), std::string::npos) << e;
  EXPECT_NE(e.find("prestabilised"), std::string::npos) << e;
  e = errorOf(base("", "controller:\n  mpc:\n    solver: qpoases\n"));
  EXPECT_NE(e.find("controller.mpc.solver"), std::string::npos) << e;
  EXPECT_NE(e.find("riccati"), std::string::npos) << e;
  e = errorOf(base("", "controller:\n  mpc: 3\n"));
  EXPECT_NE(e.find("controller.mpc"), std::string::npos) << e;
}

TEST(Scenario, MissingModelIsReported) {
  std::string t = base();
  t.replace(t.find("../models/vahana.xml"), 20, "../models/none.xml");
  const std::string e = errorOf(t);
  EXPECT_NE(e.find("'aircraft'"), std::string::npos) << e;
  EXPECT_NE(e.find("none.xml"), std::string::npos) << e;
}

TEST(Scenario, DuplicateKeyIsReported) {
  const std::string e = errorOf(base("  Vf_mps: 30\n"));
  EXPECT_NE(e.find("duplicate key 'boundary.Vf_mps'"), std::string::npos) << e;
}

TEST(Scenario, NonFiniteNumberIsReported) {
  const std::string e = errorOf(base("  gamma0_deg: .nan\n"));
  EXPECT_NE(e.find("boundary.gamma0_deg"), std::string::npos) << e;
}

TEST(Scenario, PathThatDoublesBackIsReported) {
  const std::string t = "aircraft: ../models/vahana.xml\npath:\n  type: polyline\n  waypoints: [[0, 0], [100, 0], [90, 5]]\n"
                        "boundary:\n  V0_mps: 0.5\n  Vf_mps: 40\n  iw0_deg: 75\n";
  const std::string e = errorOf(t);
  EXPECT_NE(e.find("doubles back"), std::string::npos) << e;
}

// yaml-cpp 0.7's LoadAll never returns when a token that no value can take follows the first value: it
// emits empty documents at that token without end. Each form below made it allocate until memory ran out
// (most were found by the fuzzer); the reader must name the token, at the line and column that yaml-cpp
// itself stops at, and must still accept the commas, quotes and keys that YAML allows
TEST(Scenario, StrayTokenIsASyntaxErrorNotAnEndlessParse) {
  struct Case {
    std::string text;
    const char* where;  // ":line: YAML syntax error: <token> at column <c>"
  };
  const std::vector<Case> commas = {
      {",ame: nan\naircraft: ../models/vahana.xml\n", ":1: YAML syntax error: ',' at column 1"},
      {"# c\n  ,name: t\n", ":2: YAML syntax error: ',' at column 3"},
      {"---\n,\n", ":2: YAML syntax error: ',' at column 1"},
      {"!,an\ncriaa.,/e.f}\n", ":1: YAML syntax error: ',' at column 2"},
      {"'',\n", ":1: YAML syntax error: ',' at column 3"},
      {"'x' , 1\n", ":1: YAML syntax error: ',' at column 5"},
      {"\"x\",\n", ":1: YAML syntax error: ',' at column 4"},
      {"&a 'x',\n", ":1: YAML syntax error: ',' at column 7"},
      {"!t 'x' ,\n", ":1: YAML syntax error: ',' at column 8"},
      {"'x\n y',\n", ":2: YAML syntax error: ',' at column 4"},
      {"'x'\n  ,\n", ":2: YAML syntax error: ',' at column 3"},
      {"--- 'x'\n  ,\n", ":2: YAML syntax error: ',' at column 3"},
      {"'x' # c\n  ,\n", ":2: YAML syntax error: ',' at column 3"},
      {"'x\n  y'\n  ,\n", ":3: YAML syntax error: ',' at column 3"},
      {"a #\n ,\n", ":2: YAML syntax error: ',' at column 2"},
      {"\xdf #\n ,\n", ":2: YAML syntax error: ',' at column 2"},
      {"a # c, d\n  ,\n", ":2: YAML syntax error: ',' at column 3"},
      {"l\n[ #\n,\n", ":3: YAML syntax error: ',' at column 1"},
      {"a #\n\n,\n", ":3: YAML syntax error: ',' at column 1"},
      {" - m\n ,", ":2: YAML syntax error: ',' at column 2"},
      {"v\n' #\n,", ":3: YAML syntax error: ',' at column 1"},
      {"name: t\n---\n,\n", ":3: YAML syntax error: ',' at column 1"},  // stuck in the second document
      {"\xEF\xBB\xBF'x' , 1\n", ":1: YAML syntax error: ',' at column 5"},  // after a byte-order mark
  };
  for (const Case& c : commas) {
    const std::string e = errorOf(c.text);
    EXPECT_NE(e.find("inline.yaml" + std::string(c.where)), std::string::npos) << c.text << ": " << e;
    EXPECT_NE(e.find("a comma separates entries only inside [...] or {...}"), std::string::npos) << e;
  }
  const std::vector<Case> others = {
      {"'' '''',\n", ":1: YAML syntax error: a quoted scalar (') at column 4"},
      {"'x' 'y'\n", ":1: YAML syntax error: a quoted scalar (') at column 5"},
      {"'x'\r\n  \"y\",\r\n", ":2: YAML syntax error: a quoted scalar (\") at column 3"},
      {"!\xff\n?\t\n", ":2: YAML syntax error: an explicit key ('? ') at column 1"},
      {"!\xc3\xa9 a\n? \n", ":2: YAML syntax error: an explicit key ('? ') at column 1"},
      {"!\ta\n?\t\n", ":2: YAML syntax error: an explicit key ('? ') at column 1"},
      {"&x a\n? b\n", ":2: YAML syntax error: an explicit key ('? ') at column 1"},
      {"'a' ---\n", ":1: YAML syntax error: '-' at column 5"},  // a document marker only opens a line
  };
  for (const Case& c : others) {
    const std::string e = errorOf(c.text);
    EXPECT_NE(e.find("inline.yaml" + std::string(c.where)), std::string::npos) << c.text << ": " << e;
    EXPECT_NE(e.find("cannot follow the value before it"), std::string::npos) << e;
  }
  // yaml-cpp refuses these itself, with its own message and the line
  for (const Case& c : std::vector<Case>{{"name: t\n- a\n,\n", ":2: YAML syntax error"},
                                         {"name: &x ,\n", ":1: YAML syntax error"},
                                         {"name: t\n- a\n  ,\n- b\n,\n", ":2: YAML syntax error"},
                                         {"name: 'x' y\n", ":1: YAML syntax error"},
                                         {"\"a\" - b\n", ":1: YAML syntax error"}}) {
    const std::string e = errorOf(c.text);
    EXPECT_NE(e.find("inline.yaml" + std::string(c.where)), std::string::npos) << c.text << ": " << e;
  }
  // a real second document, after '---' or after '...', is counted, not taken for a stray token
  EXPECT_NE(errorOf(base() + "...\nname: u\n---\nname: v\n").find("the file holds 3 YAML documents"), std::string::npos);
  EXPECT_NE(errorOf("\xEF\xBB\xBF" + base() + "--- # two\nname: u\n").find(":10: the file holds 2 YAML documents"),
            std::string::npos);
  // control characters ("\0,", found by the fuzzer: yaml-cpp skips the NUL)
  EXPECT_NE(errorOf(std::string("\0,", 2)).find(":1: YAML syntax error: control character (byte 0) at column 1"),
            std::string::npos);
  EXPECT_NE(errorOf("name: t\n  \x1b[0m\n").find(":2: YAML syntax error: control character (byte 27) at column 3"),
            std::string::npos);
  EXPECT_NE(errorOf("name: t\x7f\n").find("control character (byte 127)"), std::string::npos);
  // commas, quotes and keys that YAML allows: plain, quoted, flow and block scalars, comments, a continued
  // plain scalar, a comma-first continuation inside [...] after a comment, quoted and explicit keys, CRLF,
  // non-ASCII text and 'why?' in a plain scalar
  const Scenario sc = parseScenario(base() + "# a, comment\n", kDir + "inline.yaml");
  EXPECT_FALSE(sc.name.empty());
  for (const char* text : {"name: a, b\n", "name: 'x,\n  ,y'\n", "name: \"x\n,y\"\n", "name: a\n  ,b\n",
                           "name: |\n  ,x\n", "name: !!str a,b\n", "name: ['a', \"b\"]\n", "name: {a: 'x', b: 1}\n",
                           "name: 'x' # ,\n", "'name': t\n", "\"name\" : t\n", "name: 'x'\r\n", "name: 'x' \r\n# c\r\n",
                           "name: [pilot's, test]\ndescription: 'see ]'\n", "name: {\"a\":\"b\", 'c': d}\n",
                           "name: [1 # one\n  , 2]\n", "? name\n: t\n", "name: caf\xc3\xa9\n", "name: 'caf\xc3\xa9'\n",
                           "name: &caf\xc3\xa9 x\n", "name: t\ndescription: why? because\n"}) {
    const std::string e = errorOf(std::string(text) + "aircraft: ../models/vahana.xml\n");
    EXPECT_EQ(e.find("YAML syntax error"), std::string::npos) << text << ": " << e;
    EXPECT_EQ(e.find("YAML documents"), std::string::npos) << text << ": " << e;
  }
}

TEST(Scenario, StructuredToleranceIsAKeyWithARange) {
  const Scenario sc = parseScenario(base("", "tube:\n  solver: structured\n  structured_tol: 1.0e-9\n"), kDir + "inline.yaml");
  EXPECT_EQ(sc.planner.tube.structured_tol, 1e-9);
  EXPECT_EQ(parseScenario(base(), kDir + "inline.yaml").planner.tube.structured_tol, TubeSettings{}.structured_tol);
  const std::string e = errorOf(base("", "tube:\n  structured_tol: 0.5\n"));
  EXPECT_NE(e.find("key 'tube.structured_tol'"), std::string::npos) << e;
}

TEST(Scenario, SyntaxErrorHasLine) {
  const std::string e = errorOf("name: t\npath: [1, 2\n");
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

}  // namespace
}  // namespace tiltwing
