#include "eval/junit_report.h"

#include <cstdio>
#include <ctime>

#include "common/atomic_file.h"
#include "common/xml_escape.h"

namespace tiltwing {

namespace {

std::string num(double v, const char* f = "%.6g") {
  char buf[32];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

std::string timestamp() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

// the check as written, with the metric it resolved to when the text does not already say it
std::string caseName(const Check& c) {
  return c.text.find(c.metric) == std::string::npos ? c.text + " [" + c.metric + "]" : c.text;
}

}  // namespace

std::string junitXml(const JunitRun& run, const std::vector<Check>& checks, const std::vector<CheckResult>& results) {
  const bool evaluated = run.not_evaluated.empty();
  int failures = 0, errors = 0;
  if (evaluated) {
    for (const CheckResult& r : results) failures += !r.passed;
  } else {
    errors = static_cast<int>(checks.size());
  }
  const std::string counts = " tests=\"" + std::to_string(checks.size()) + "\" failures=\"" + std::to_string(failures) +
                             "\" errors=\"" + std::to_string(errors) + "\"";
  const std::string time = " time=\"" + num(run.time_s, "%.3f") + "\"";
  const std::string classname = escapeXml(run.suite + ".checks");
  std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<testsuites name=\"tiltwing\"" + counts + time + ">\n";
  o += "  <testsuite name=\"" + escapeXml(run.suite) + "\"" + counts + " skipped=\"0\"" + time + " timestamp=\"" +
       timestamp() + "\">\n";
  o += "    <properties>\n";
  o += "      <property name=\"scenario_file\" value=\"" + escapeXml(run.scenario_file) + "\"/>\n";
  o += "      <property name=\"controller\" value=\"" + escapeXml(run.controller) + "\"/>\n";
  o += "    </properties>\n";
  if (evaluated) {
    for (const CheckResult& r : results) {
      o += "    <testcase name=\"" + escapeXml(caseName(r.check)) + "\" classname=\"" + classname + "\" time=\"0\"";
      if (r.passed) {
        o += "/>\n";
        continue;
      }
      const std::string measured = r.value ? num(*r.value) : "n/a";
      o += ">\n      <failure type=\"threshold\" message=\"" + escapeXml(r.check.metric + ": " + r.message) + "\">" +
           escapeXml("measured " + measured + ", required " + r.check.op + " " + num(r.check.threshold) + " (" +
               r.check.text + ", " + r.check.where + ")") +
           "</failure>\n    </testcase>\n";
    }
  } else {
    for (const Check& c : checks) {
      o += "    <testcase name=\"" + escapeXml(caseName(c)) + "\" classname=\"" + classname + "\" time=\"0\">\n";
      o += "      <error type=\"not_evaluated\" message=\"" + escapeXml("not evaluated: " + run.not_evaluated) + "\"/>\n";
      o += "    </testcase>\n";
    }
  }
  o += "  </testsuite>\n</testsuites>\n";
  return o;
}

void writeJunit(const std::string& path, const JunitRun& run, const std::vector<Check>& checks,
                const std::vector<CheckResult>& results) {
  writeFileAtomic(path, junitXml(run, checks, results));
}

}  // namespace tiltwing
