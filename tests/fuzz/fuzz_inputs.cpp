#include "tests/fuzz/fuzz_inputs.h"

#include <cmath>
#include <exception>

#include "eval/scenario.h"
#include "planner/plan_csv.h"

namespace tiltwing {

namespace {

// the scenario's name anchors relative paths: seeds say `aircraft: ../models/vahana.xml`
const std::string kScenarioName = std::string(TILTWING_SOURCE_DIR) + "/scenarios/fuzz.yaml";

bool finiteColumn(const std::vector<double>& c) {
  for (double v : c) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

std::string fuzzScenario(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Scenario sc = parseScenario(text, kScenarioName);
    if (sc.aircraft.empty()) return "accepted a scenario without an aircraft";
  } catch (const ScenarioError&) {
    // refused with a message naming the file and key: the expected outcome for bad input
  } catch (const std::exception& e) {
    return std::string("unexpected exception: ") + e.what();
  } catch (...) {
    return "unexpected non-standard exception";
  }
  return "";
}

std::string fuzzPlanCsv(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Plan p = parsePlanCsv(text, "fuzz.csv");
    if (p.size() < 2) return "accepted a plan with fewer than 2 rows";
    for (const auto* c : {&p.s, &p.t, &p.x, &p.alt, &p.v, &p.gamma, &p.gamma_ref, &p.gamma_lo, &p.gamma_hi, &p.iw,
                          &p.alpha, &p.alpha_e, &p.thrust, &p.torque, &p.tau}) {
      if (c->size() != p.size()) return "accepted a plan with columns of different lengths";
      if (!finiteColumn(*c)) return "accepted a plan with a non-finite cell";
    }
    for (size_t k = 1; k < p.size(); ++k) {
      if (!(p.s[k] > p.s[k - 1]) || !(p.t[k] > p.t[k - 1])) return "accepted a plan whose s or t does not increase";
    }
  } catch (const PlanFileError&) {
    // refused with a message naming the line and column
  } catch (const std::exception& e) {
    return std::string("unexpected exception: ") + e.what();
  } catch (...) {
    return "unexpected non-standard exception";
  }
  return "";
}

}  // namespace tiltwing
