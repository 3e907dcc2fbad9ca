// tiltwing: plan, simulate and show tiltwing VTOL transitions.
#include <csignal>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "common/cancellation.h"

namespace {

// SIGINT / SIGTERM: the first asks the long loops to stop (they unwind, removing temporaries, and the
// command exits 130); a second one, for a loop that does not poll, ends the process at once
extern "C" void onSignal(int sig) {
  if (!tiltwing::cancelRequested()) {
    tiltwing::requestCancel(sig);
    return;
  }
  static const char kMsg[] = "\ntiltwing: second signal: stopping now (temporary files may remain)\n";
  const ssize_t ignored = ::write(STDERR_FILENO, kMsg, sizeof(kMsg) - 1);
  (void)ignored;
  ::_exit(tiltwing::kExitInterrupted);
}

void installSignalHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a stop is polled for, so interrupted system calls just resume
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void usage(std::ostream& o) {
  o << "usage: tiltwing COMMAND [ARGS]\n\ncommands:\n";
  for (const auto& c : tiltwing::commands()) o << "  " << c.usage << "\n      " << c.summary << "\n";
  o << "\nexit codes: 0 ok, 1 checks failed, 2 bad input, 3 planning failed, 4 simulation failed,\n"
       "            5 output failed, 10 internal error, 130 interrupted\n";
}

}  // namespace

int main(int argc, char** argv) {
  installSignalHandlers();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    usage(std::cerr);
    return tiltwing::kExitBadInput;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage(std::cout);
    return tiltwing::kExitOk;
  }
  for (const auto& c : tiltwing::commands()) {
    if (args[0] == c.name) {
      return tiltwing::runGuarded(c, std::vector<std::string>(args.begin() + 1, args.end()));
    }
  }
  std::cerr << "tiltwing: unknown command '" << args[0] << "'\n";
  usage(std::cerr);
  return tiltwing::kExitBadInput;
}
