// tiltwing: plan, simulate and show tiltwing VTOL transitions.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/exit_codes.h"

namespace {

void usage(std::ostream& o) {
  o << "usage: tiltwing COMMAND [ARGS]\n\ncommands:\n";
  for (const auto& c : tiltwing::commands()) o << "  " << c.usage << "\n      " << c.summary << "\n";
  o << "\nexit codes: 0 ok, 1 checks failed, 2 bad input, 3 planning failed, 4 simulation failed,\n"
       "            5 output failed, 10 internal error, 130 interrupted\n";
}

}  // namespace

int main(int argc, char** argv) {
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
