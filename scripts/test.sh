#!/usr/bin/env bash
# README quick start, command 2: set everything up and run the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
rc=0
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@" || rc=$?
# ctest gives one line per pytest suite; their own counts, from ctest's log
log=build/Testing/Temporary/LastTest.log
if [ -f "$log" ]; then
  awk '/^[0-9]+\/[0-9]+ Test: / { name = $3 }
       /^(=+ )?[0-9]+ (passed|failed)/ && name != "" { sub(/^=+ /, ""); sub(/ =+$/, ""); print "pytest " name ": " $0 }' "$log"
fi
exit "$rc"
