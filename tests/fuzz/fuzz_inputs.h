// The three fuzzed input readers, as functions shared by the libFuzzer targets and the regression
// tests of the normal suite (tests/fuzz/regressions/ replayed by fuzz_regression_test.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace tiltwing {

/// Parses `data` as a scenario file (relative paths resolve next to scenarios/). Returns "" when it
/// was accepted or refused with a ScenarioError; otherwise what went wrong (another exception: bad
/// input that the command line would report as an internal error).
std::string fuzzScenario(const std::uint8_t* data, std::size_t size);

/// Parses `data` as plan.csv. Returns "" when it was accepted as a valid plan or refused with a
/// PlanFileError; otherwise what went wrong (another exception, or an accepted plan that breaks
/// the reader's own guarantees: at least 2 rows, finite cells, s and t increasing).
std::string fuzzPlanCsv(const std::uint8_t* data, std::size_t size);

/// Parses `data` as a command line: arguments separated by NUL bytes, the first naming the
/// subcommand (an unknown name picks one by its first byte). Parses the rest with that command's
/// declared options (CliArgs, as runGuarded() does) and reads every option given as a string, a
/// whole number and a number. Returns "" when everything was accepted or refused with a UsageError;
/// otherwise what went wrong (another exception, a value outside the range asked for, a positional
/// count outside the command's).
std::string fuzzCommandLine(const std::uint8_t* data, std::size_t size);

}  // namespace tiltwing
