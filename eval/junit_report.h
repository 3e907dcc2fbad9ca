// A JUnit XML report of a run's checks, one test case per check, for CI systems to display.
#pragma once

#include <string>
#include <vector>

#include "eval/checks.h"

namespace tiltwing {

/// What the report says about the run besides the checks.
struct JunitRun {
  std::string suite;           // test suite name, e.g. "tiltwing.forward_ci"
  std::string scenario_file;   // shown as a property
  std::string controller;      // shown as a property
  double time_s = 0;           // wall time of the run [s]
  std::string not_evaluated;   // if set, every check is an <error> with this reason (e.g. planning failed)
};

/// The report as XML text (UTF-8, XML 1.0; control characters, which XML 1.0 cannot hold, become ?).
std::string junitXml(const JunitRun& run, const std::vector<Check>& checks, const std::vector<CheckResult>& results);

/// Writes the report to `path` atomically; throws OutputError.
void writeJunit(const std::string& path, const JunitRun& run, const std::vector<Check>& checks,
                const std::vector<CheckResult>& results);

}  // namespace tiltwing
