// Hostile inputs through the binary, second round: plans that contradict themselves, scenario names
// that would escape out/, oversized files and lists, and the messages of the parsers (docs/hardening.md,
// "Faults and bad input"). Each case checks the exit code, the message and that nothing was written.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/cli_harness.h"

namespace tiltwing {
namespace {

namespace fs = std::filesystem;
using namespace test;

const std::string kSource = TILTWING_SOURCE_DIR;
const std::string kModel = kSource + "/models/vahana.xml";

#define EXPECT_HAS(text, part) \
  EXPECT_NE((text).find(part), std::string::npos) << "missing: " << (part) << "\n" << (text)

// plan.csv's rows as cells (the header kept apart)
struct CsvTable {
  std::string header;
  std::vector<std::vector<std::string>> rows;
};

CsvTable readCsv(const std::string& text) {
  CsvTable t;
  std::istringstream in(text);
  std::getline(in, t.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream c(line);
    for (std::string cell; std::getline(c, cell, ',');) cells.push_back(cell);
    t.rows.push_back(cells);
  }
  return t;
}

std::string writeCsv(const CsvTable& t) {
  std::string out = t.header + "\n";
  for (const auto& r : t.rows) {
    for (size_t i = 0; i < r.size(); ++i) out += (i ? "," : "") + r[i];
    out += "\n";
  }
  return out;
}

class InputHardening : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir(testScratchPath("input_hardening_"));
    out_ = dir_ + "/out";
  }
  CliResult run(const std::string& args, const std::string& prefix = "") {
    return runTiltwing(args, dir_ + "/stderr.txt", prefix);
  }
  // the short forward transition (120 m, 0.5 -> 20 m/s), `head` replacing its first line (the name)
  std::string scenario(const std::string& extra = "", const std::string& head = "name: short\n",
                       const std::string& file = "scenario.yaml") {
    const std::string path = dir_ + "/" + file;
    std::ofstream(path) << head << "aircraft: " << kModel
                        << "\npath:\n  type: level\n  length_m: 120\nmesh:\n  steps: 240\n"
                           "boundary:\n  V0_mps: 0.5\n  Vf_mps: 20\n  iw0_deg: 75\n"
                        << extra;
    return path;
  }
  // a plan of the short scenario, made on first use
  std::string plan() {
    const std::string dir = dir_ + "/planned";
    if (!fs::exists(dir + "/plan.csv")) {
      const CliResult r = run("plan '" + scenario() + "' --out '" + dir + "'");
      EXPECT_EQ(r.code, 0) << "planning the short scenario failed: " << r.err;
    }
    return dir + "/plan.csv";
  }
  std::string writeFile(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::string dir_, out_;
};

// ---- class: plans that cannot be what they claim ----

TEST_F(InputHardening, PlansThatContradictThemselvesAreRefusedOrWarnedOnLoad) {
  const CsvTable real = readCsv(slurp(plan()));
  ASSERT_GT(real.rows.size(), 100u);
  const std::string sc = scenario();

  // t_s scaled by 1e-3: ds/dt is 1000 V, whatever the cells' syntax; refused before any simulation
  CsvTable fast = real;
  for (auto& r : fast.rows) r[1] = std::to_string(std::stod(r[1]) * 1e-3);
  CliResult r = run("sim '" + sc + "' --plan '" + writeFile("fast.csv", writeCsv(fast)) + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "fast.csv: the plan contradicts itself");
  EXPECT_HAS(r.err, "differs from its V_mps column by 100% on average (more than the 20% allowed");
  EXPECT_FALSE(fs::exists(out_));

  // two rows (the first and the last of a real plan): consistent speeds, but nothing to interpolate
  CsvTable two = real;
  two.rows = {real.rows.front(), real.rows.back()};
  r = run("sim '" + sc + "' --plan '" + writeFile("two.csv", writeCsv(two)) + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "two.csv: 2 rows over ");
  EXPECT_HAS(r.err, "rows per second, fewer than the 2 a plan needs");
  EXPECT_FALSE(fs::exists(out_));

  // a hexadecimal cell: strtod reads 0x1A as 26, the reader refuses it
  CsvTable hex = real;
  hex.rows[10][4] = "0x1A";
  r = run("sim '" + sc + "' --plan '" + writeFile("hex.csv", writeCsv(hex)) + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "hex.csv:12: column 'V_mps' is not a number");
  EXPECT_FALSE(fs::exists(out_));

  // below the refusal threshold: every 4th row of the real plan is accepted with a warning
  CsvTable thin = real;
  thin.rows.clear();
  for (size_t k = 0; k < real.rows.size(); k += 4) thin.rows.push_back(real.rows[k]);
  if ((real.rows.size() - 1) % 4) thin.rows.push_back(real.rows.back());
  r = run("sim '" + sc + "' --plan '" + writeFile("thin.csv", writeCsv(thin)) + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_HAS(r.err, "warning: " + dir_ + "/thin.csv: " + std::to_string(thin.rows.size()) + " rows over ");
  EXPECT_HAS(r.err, "rows per second (a warning below 10 per second or 20 rows;");
  // the planner's own plan loads without a warning
  r = run("sim '" + sc + "' --plan '" + plan() + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning:"), std::string::npos) << r.err;
}

// ---- class: scenario names that escape ----

TEST_F(InputHardening, ScenarioNamesAreSafeFileNamesOrRefused) {
  // no --out: the output folder would be out/NAME in the working directory
  const std::string cd = "cd '" + dir_ + "' && exec ";
  struct Case {
    std::string head, message;
  };
  const Case cases[] = {
      {"name: ../../../../elsewhere\n", "key 'name': the scenario's name starts with '.'"},
      {"name: sub/../../elsewhere\n", "key 'name': the scenario's name holds the character '/'"},
      {"name: \"\"\n", "key 'name': the scenario's name is empty"},
      {"name: \"a\\0b\"\n", "key 'name': the scenario's name holds the character 0x00"},
      {"name: \"tab\\there\"\n", "holds the character 0x09"},
      {"name: " + std::string(101, 'n') + "\n", "is 101 characters long; at most 100"},
  };
  for (const Case& c : cases) {
    const CliResult r = run("plan '" + scenario("", c.head) + "'", cd);
    EXPECT_EQ(r.code, 2) << c.head << r.err;
    EXPECT_HAS(r.err, c.message);
    EXPECT_HAS(r.err, "a name is a folder name: letters, digits, '.', '_' and '-'");
  }
  // without a name, the file's stem is the name, and is held to the same rule
  CliResult r = run("plan '" + scenario("", "", "my scenario.yaml") + "'", cd);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "my scenario.yaml: the scenario has no 'name' and its file name's stem 'my scenario' holds the "
                    "character ' '; give a 'name' of letters, digits");
  // nothing was written anywhere near: no out/ here, no elsewhere/ above it
  EXPECT_FALSE(fs::exists(dir_ + "/out"));
  for (fs::path p = dir_; p.has_relative_path(); p = p.parent_path()) EXPECT_FALSE(fs::exists(p / "elsewhere")) << p;
  // a safe name still works, and names the default folder
  r = run("plan '" + scenario("", "name: Short-1.v2_x\n") + "'", cd);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ + "/out/Short-1.v2_x/plan.csv"));
}

// ---- class: resource limits ----

TEST_F(InputHardening, OversizedFilesAndListsAndSecondDocumentsAreRefused) {
  // a scenario above 1 MiB (a long comment: the size alone refuses it, before any parsing)
  std::string big = slurp(scenario());
  big += "# " + std::string(1u << 20, 'x') + "\n";
  CliResult r = run("plan '" + writeFile("big.yaml", big) + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "big.yaml: scenario file is larger than 1 MiB, the limit for this file");

  // 10001 checks: over the list bound, whichever key holds the list
  std::string checks = "checks:\n";
  for (int i = 0; i <= 10000; ++i) checks += "  - tracking.max_alt_dev_m < 5\n";
  r = run("plan '" + scenario(checks) + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "key 'checks': a list of 10001 entries; at most 10000 are supported");
  std::string waypoints = "path:\n  type: polyline\n  waypoints:\n";
  for (int i = 0; i <= 10000; ++i) waypoints += "    - [" + std::to_string(i) + ", 0]\n";
  std::string text = slurp(scenario());
  text.replace(text.find("path:"), text.find("mesh:") - text.find("path:"), waypoints);
  r = run("plan '" + writeFile("waypoints.yaml", text) + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "key 'path.waypoints': a list of 10001 entries; at most 10000 are supported");

  // 17 included files
  std::string includes = "include: [";
  for (int i = 0; i < 17; ++i) includes += std::string(i ? ", " : "") + "inc" + std::to_string(i) + ".yaml";
  r = run("plan '" + scenario(includes + "]\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "key 'include': 17 included files; at most 16");

  // a second YAML document was silently ignored; the message names its '---' (line 12)
  r = run("plan '" + scenario("---\nname: other\n") + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "scenario.yaml:12: the file holds 2 YAML documents (separated by '---'); a scenario is one");

  // a plan.csv above 128 MiB (sparse: no disk used) is refused by its size, not read
  const std::string huge = dir_ + "/huge.csv";
  std::ofstream(huge) << slurp(plan());
  fs::resize_file(huge, (128u << 20) + 1);
  r = run("sim '" + scenario() + "' --plan '" + huge + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "huge.csv: plan file is larger than 128 MiB, the limit for this file");
  EXPECT_FALSE(fs::exists(out_));
}

// ---- class: messages ----

TEST_F(InputHardening, ParserMessagesSayWhatIsWrong) {
  // YAML nested 1000 deep once said "YAML syntax error: bad file"
  const std::string deep = "description: " + std::string(1000, '[') + std::string(1000, ']') + "\n";
  CliResult r = run("plan '" + scenario(deep) + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "scenario.yaml:12: YAML nests too deeply (");
  EXPECT_EQ(r.err.find("bad file"), std::string::npos) << r.err;

  // hexadecimal and other non-decimal numbers in a scenario
  std::string text = slurp(scenario());
  text.replace(text.find("length_m: 120"), 13, "length_m: 0x78");
  r = run("plan '" + writeFile("hex.yaml", text) + "' --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "hex.yaml:5: key 'path.length_m': expected a number, got '0x78' (plain decimals only");

  // a BOM in plan.csv is skipped, as in a scenario: the plan replays
  const std::string bom = writeFile("bom.csv", "\xEF\xBB\xBF" + slurp(plan()));
  r = run("sim '" + writeFile("bom.yaml", "\xEF\xBB\xBF" + slurp(scenario())) + "' --plan '" + bom + "' --out '" +
          out_ + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out_ + "/sim.csv"));
  fs::remove_all(out_);

  // an option without its value, before another option
  const std::string sc = scenario("batch:\n  controllers: [open_loop]\n");
  r = run("batch '" + sc + "' --samples --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "tiltwing batch: option --samples needs a value (found the option --out after it)");
  // ranges in the numbers' own spelling, not %f's
  r = run("batch '" + sc + "' --samples 0 --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "option --samples = 0 is outside [1, 100000000]");
  r = run("batch '" + sc + "' --samples 0x10 --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "option --samples expects a whole number, got '0x10'");
  r = run("batch '" + sc + "' --max-failure-rate 2 --out '" + out_ + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_HAS(r.err, "option --max-failure-rate = 2 is outside [0, 1]");
  EXPECT_FALSE(fs::exists(out_));
}

}  // namespace
}  // namespace tiltwing
