// The subcommands of the tiltwing program: an explicit list, no static self-registration.
#pragma once

#include <string>
#include <vector>

namespace tiltwing {

/// One subcommand: its name, a one-line summary, its usage and its entry point.
struct Command {
  const char* name;
  const char* summary;
  const char* usage;
  int (*run)(const std::vector<std::string>& args);
};

/// All subcommands, in the order `tiltwing --help` lists them.
const std::vector<Command>& commands();

/// Runs a subcommand, turning exceptions into a message on stderr and the documented exit code.
int runGuarded(const Command& cmd, const std::vector<std::string>& args);

int runPlan(const std::vector<std::string>& args);
int runSim(const std::vector<std::string>& args);
int runRun(const std::vector<std::string>& args);
int runBatch(const std::vector<std::string>& args);
int runTune(const std::vector<std::string>& args);

}  // namespace tiltwing
