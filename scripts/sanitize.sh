#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer job: builds build-asan (CMakePresets.json "asan":
# g++ -O1 -g1, -fsanitize=address,undefined, any UB aborts) and runs the test suite under it.
# Third-party suppressions: tests/sanitizers/ (docs/hardening.md). Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)" "$@"
