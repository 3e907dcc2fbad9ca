// libFuzzer target: the command-line parser (each subcommand's declared options, CliArgs).
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string problem = tiltwing::fuzzCommandLine(data, size);
  if (!problem.empty()) {
    std::fprintf(stderr, "fuzz_cli: %s\n", problem.c_str());
    std::abort();  // libFuzzer saves the input as a crash
  }
  return 0;
}
