#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer job: builds build-asan (CMakePresets.json "asan":
# clang 14 -O1, line tables, -fsanitize=address,undefined, any UB aborts) and runs the test suite under
# it. The same build holds the libFuzzer targets that scripts/fuzz.sh runs next, so CI compiles the
# instrumented code once. Third-party suppressions: tests/sanitizers/ (docs/hardening.md). Extra
# arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
if [ -f build-asan/CMakeCache.txt ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' build-asan/CMakeCache.txt; then
  rm -rf build-asan  # configured by an older preset (another generator or compiler)
fi
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)" "$@"
