// libFuzzer target: the scenario loader (parseScenario from text).
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string problem = tiltwing::fuzzScenario(data, size);
  if (!problem.empty()) {
    std::fprintf(stderr, "fuzz_scenario: %s\n", problem.c_str());
    std::abort();  // libFuzzer saves the input as a crash
  }
  return 0;
}
