#include "tests/fuzz/fuzz_inputs.h"

#include <cmath>
#include <exception>

#include "app/cli.h"
#include "app/commands.h"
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

std::string fuzzCommandLine(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> argv(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      argv.emplace_back();
    } else {
      argv.back() += static_cast<char>(data[i]);
    }
  }
  const std::vector<Command>& cmds = commands();
  const Command* cmd = nullptr;
  for (const Command& c : cmds) {
    if (argv[0] == c.name) cmd = &c;
  }
  if (!cmd) cmd = &cmds[(argv[0].empty() ? 0 : static_cast<unsigned char>(argv[0][0])) % cmds.size()];
  const std::vector<std::string> args(argv.begin() + 1, argv.end());
  try {
    const CliArgs cli(args, cmd->options);
    const size_t n = cli.positional().size();
    if (n < cmd->options.positional_min || n > cmd->options.positional_max) {
      return "accepted " + std::to_string(n) + " positional arguments for '" + cmd->name + "'";
    }
    for (const std::string& opt : cmd->options.with_value) {
      if (!cli.has(opt)) continue;
      (void)cli.value(opt);
      // each conversion on its own: one refused must not hide another's problem
      try {
        const long v = cli.integer(opt, 0, -1000000000L, 1000000000L);
        if (v < -1000000000L || v > 1000000000L) return "integer " + opt + " outside the range asked for";
      } catch (const UsageError&) {
      }
      try {
        const long v = cli.integer(opt, 0, 0, 9007199254740991L);
        if (v < 0 || v > 9007199254740991L) return "integer " + opt + " outside [0, 2^53)";
      } catch (const UsageError&) {
      }
      try {
        const double v = cli.number(opt, 0, -1e12, 1e12);
        if (!std::isfinite(v) || v < -1e12 || v > 1e12) return "number " + opt + " outside the range asked for";
      } catch (const UsageError&) {
      }
    }
  } catch (const UsageError&) {
    // refused with a message naming the option: the expected outcome for a bad command line
  } catch (const std::exception& e) {
    return std::string("unexpected exception: ") + e.what();
  } catch (...) {
    return "unexpected non-standard exception";
  }
  return "";
}

}  // namespace tiltwing
