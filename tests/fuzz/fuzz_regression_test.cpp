// Every input the fuzzers ever flagged (regressions/) and every seed (corpus/, scenarios/) replayed
// through the same readers the fuzzers call: each must be accepted or refused as bad input.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/cli.h"
#include "app/commands.h"
#include "eval/scenario.h"
#include "planner/plan_csv.h"
#include "tests/fuzz/fuzz_inputs.h"
#include "tests/support/cli_harness.h"

namespace tiltwing {
namespace {

namespace fs = std::filesystem;
using test::slurp;

const std::string kFuzzDir = TILTWING_FUZZ_DIR;
const std::string kSource = TILTWING_SOURCE_DIR;

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& ext = "") {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && (ext.empty() || e.path().extension() == ext) && e.path().filename() != "README.md") {
      out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string replay(std::string (*reader)(const std::uint8_t*, std::size_t), const fs::path& p) {
  const std::string data = slurp(p);
  return reader(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
}

TEST(FuzzRegressions, ScenarioInputsAreAcceptedOrRefusedAsBadInput) {
  const auto files = filesIn(kFuzzDir + "/regressions/scenario");
  for (const fs::path& p : files) EXPECT_EQ(replay(fuzzScenario, p), "") << p;
  RecordProperty("inputs", static_cast<int>(files.size()));
}

TEST(FuzzRegressions, PlanCsvInputsAreAcceptedOrRefusedAsBadInput) {
  const auto files = filesIn(kFuzzDir + "/regressions/plan_csv");
  ASSERT_FALSE(files.empty());
  for (const fs::path& p : files) EXPECT_EQ(replay(fuzzPlanCsv, p), "") << p;
  RecordProperty("inputs", static_cast<int>(files.size()));
}

TEST(FuzzRegressions, CommandLineInputsAreAcceptedOrRefusedAsUsageErrors) {
  const auto files = filesIn(kFuzzDir + "/regressions/cli");
  for (const fs::path& p : files) EXPECT_EQ(replay(fuzzCommandLine, p), "") << p;
  RecordProperty("inputs", static_cast<int>(files.size()));
}

TEST(FuzzSeeds, TheCommandLineSeedsParse) {
  const auto files = filesIn(kFuzzDir + "/corpus/cli");
  ASSERT_GE(files.size(), 5u);
  for (const fs::path& p : files) EXPECT_EQ(replay(fuzzCommandLine, p), "") << p;
}

TEST(FuzzSeeds, EveryShippedScenarioParses) {
  const auto files = filesIn(kSource + "/scenarios", ".yaml");
  ASSERT_FALSE(files.empty());
  for (const fs::path& p : files) {
    EXPECT_EQ(replay(fuzzScenario, p), "") << p;
    // the seeds are valid scenarios: the fuzzer starts from inputs that reach every section
    EXPECT_NO_THROW(loadScenario(p.string())) << p;
  }
}

TEST(FuzzSeeds, ThePlanCsvSeedsParse) {
  const auto files = filesIn(kFuzzDir + "/corpus/plan_csv");
  ASSERT_FALSE(files.empty());
  for (const fs::path& p : files) {
    EXPECT_EQ(replay(fuzzPlanCsv, p), "") << p;
    EXPECT_NO_THROW(parsePlanCsv(slurp(p), p.string())) << p;
  }
}

// the reader's refusals name the cause; a few hand-written cases of what the fuzzers explore
TEST(FuzzInputs, MalformedPlanCsvIsRefusedWithTheLineAndColumn) {
  const std::string header = std::string(kPlanCsvHeader) + "\n";
  const std::string row0 = "0,0,0,0,0.5,0,0,0,0,75,75,10,7000,0,1000\n";
  auto refusal = [&](const std::string& body) {
    try {
      parsePlanCsv(header + body, "p.csv");
    } catch (const PlanFileError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal(row0 + "1,1,1,0,nan,0,0,0,0,75,75,10,7000,0,1000\n"), "p.csv:3: column 'V_mps' is not finite");
  EXPECT_EQ(refusal(row0 + "1,1,1,0,0.5,0,0,0,0,75,75,10,inf,0,1000\n"), "p.csv:3: column 'T_N' is not finite");
  EXPECT_EQ(refusal(row0 + "1,1,1,0,0.5,0,0,0,0,75,75,10,1e999,0,1000\n"), "p.csv:3: column 'T_N' is not finite");
  EXPECT_EQ(refusal(row0 + "1,1,1,0,0.5,0,0,0,0,75,75,10\n"), "p.csv:3: expected 15 columns");
  EXPECT_EQ(refusal(row0 + "1,1,1,0,0.5,0,0,0,0,75,75,10,7000,0,1" + std::string(1, '\0') + "000\n"),
            "p.csv:3: column 'tau_N' is not a number");
  EXPECT_EQ(refusal(row0 + row0), "p.csv:3: s_m must increase");
  EXPECT_EQ(refusal(row0), "p.csv: a plan needs at least 2 rows");
  EXPECT_EQ(refusal(""), "p.csv: a plan needs at least 2 rows");
}

// what fuzz_cli explores, by hand: a refusal names the option and the reason
TEST(FuzzInputs, BadCommandLinesAreRefusedNamingTheOption) {
  const Command* batch = nullptr;
  for (const Command& c : commands()) {
    if (std::string(c.name) == "batch") batch = &c;
  }
  ASSERT_NE(batch, nullptr);
  auto refusal = [&](const std::vector<std::string>& args, const char* integer_opt = nullptr) {
    try {
      const CliArgs cli(args, batch->options);
      if (integer_opt) cli.integer(integer_opt, 0, 1, 100000000);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal({"s.yaml", "--samples", "--out", "D"}), "option --samples needs a value (found the option --out after it)");
  EXPECT_EQ(refusal({"s.yaml", "--samples"}), "option --samples needs a value");
  EXPECT_EQ(refusal({"s.yaml", "--samples=--out"}, "--samples"), "option --samples expects a whole number, got '--out'");
  EXPECT_EQ(refusal({"s.yaml", "--samples", "0x1A"}, "--samples"), "option --samples expects a whole number, got '0x1A'");
  EXPECT_EQ(refusal({"s.yaml", "--samples", " 5"}, "--samples"), "option --samples expects a whole number, got ' 5'");
  EXPECT_EQ(refusal({"s.yaml", "--samples", "0"}, "--samples"), "option --samples = 0 is outside [1, 100000000]");
  EXPECT_EQ(refusal({"s.yaml", "--samples", "1e300"}, "--samples"), "option --samples = 1e300 is outside [1, 100000000]");
  EXPECT_EQ(refusal({"s.yaml", "--no-figures=yes"}), "option --no-figures takes no value (got '--no-figures=yes')");
  EXPECT_EQ(refusal({"s.yaml", "-n", "5"}), "unknown option -n (options are spelled --name)");
  EXPECT_EQ(refusal({"s.yaml", "--samples", "-5"}, "--samples"), "option --samples = -5 is outside [1, 100000000]");
  EXPECT_EQ(refusal({"s.yaml", "--samples", "1e2"}, "--samples"), "accepted");
}

}  // namespace
}  // namespace tiltwing
