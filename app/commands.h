// The subcommands of the tiltwing program: an explicit list, no static self-registration.
#pragma once

#include <string>
#include <vector>

#include "app/cli.h"

namespace tiltwing {

/// One subcommand: its name, a one-line summary, its usage, the options it takes and its entry point.
struct Command {
  const char* name;
  const char* summary;
  const char* usage;
  CliSpec options;                  // parsed by runGuarded() before `run` is called
  int (*run)(const CliArgs& cli);
};

/// All subcommands, in the order `tiltwing --help` lists them.
const std::vector<Command>& commands();

/// Runs a subcommand, turning exceptions into a message on stderr and the documented exit code.
int runGuarded(const Command& cmd, const std::vector<std::string>& args);

int runPlan(const CliArgs& cli);
int runSim(const CliArgs& cli);
int runRun(const CliArgs& cli);
int runBatch(const CliArgs& cli);
int runTune(const CliArgs& cli);

}  // namespace tiltwing
