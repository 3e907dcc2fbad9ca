#!/usr/bin/env bash
# libFuzzer job: builds the three fuzz targets in build-asan (CMakePresets.json "asan": clang 14,
# ASan + UBSan + libFuzzer coverage; after scripts/sanitize.sh they are already built),
# seeds their corpora from scenarios/*.yaml and tests/fuzz/corpus/ (plus a fresh plan.csv when
# build/bin/tiltwing exists), and runs each for FUZZ_SECONDS (default 40: CI's budget). Prints the executions
# per target; fails if a target found a crash, a leak or a hang, leaving the input under
# build-asan/fuzz-run/ to be added to tests/fuzz/regressions/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-40}"
case "$seconds" in
  ''|*[!0-9]*) echo "fuzz.sh: FUZZ_SECONDS must be a whole number of seconds, got '$seconds'" >&2; exit 2 ;;
esac
bash scripts/install-deps.sh
if [ -f build-asan/CMakeCache.txt ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' build-asan/CMakeCache.txt; then
  rm -rf build-asan  # configured by an older preset (another generator or compiler)
fi
cmake --preset asan >/dev/null
cmake --build --preset fuzz -j"$(nproc)" >build-asan/fuzz-build.log 2>&1 || { tail -40 build-asan/fuzz-build.log; exit 1; }

work=build-asan/fuzz-run
rm -rf "$work"
targets="scenario plan_csv cli"
mkdir -p "$work/artifacts"
for target in $targets; do
  mkdir -p "$work/corpus_$target"
  cp tests/fuzz/corpus/$target/* "$work/corpus_$target/" 2>/dev/null || true
  cp tests/fuzz/regressions/$target/* "$work/corpus_$target/" 2>/dev/null || true
done
cp scenarios/*.yaml "$work/corpus_scenario/"
rm -f "$work"/corpus_*/README.md
if [ -x build/bin/tiltwing ]; then
  # a real plan, cut to its first rows (libFuzzer mutates small inputs faster)
  if build/bin/tiltwing plan scenarios/forward_ci.yaml --out "$work/plan" 2>/dev/null; then
    head -25 "$work/plan/plan.csv" > "$work/corpus_plan_csv/forward_ci_head.csv"
  fi
fi

status=0
for target in $targets; do
  log="$work/fuzz_$target.log"
  # -timeout: an input slower than 10 s is a hang; -rss_limit_mb: one that needs 2 GB is a bug too.
  # On the RSS limit libFuzzer prints ASan's heap profile before it saves the input. That profile looks
  # up each live chunk's allocation stack in a linear list, so on yaml-cpp's runaway (8 million chunks)
  # it ran for over 10 minutes with stacks of 3 or more frames, and the run was killed with the input
  # unsaved. Without allocation stacks it takes seconds; ASan's reports then lack the allocation and free
  # stacks, which the saved input gives back when replayed by fuzz_regression_tests under the sanitizers.
  # The outer timeout bounds whatever else a report may do.
  rc=0
  ASAN_OPTIONS="malloc_context_size=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}" \
    timeout --kill-after=10 "$((seconds + 180))" "build-asan/bin/fuzz_$target" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -dict="tests/fuzz/$target.dict" \
    -artifact_prefix="$work/artifacts/$target-" "$work/corpus_$target" >"$log" 2>&1 || rc=$?
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    status=1
    echo "fuzz_$target: KILLED by the outer timeout after $((seconds + 180)) s, probably inside a sanitizer's report; no input was saved (see $log):"
    grep -E "ERROR|fuzz_$target:|SUMMARY" "$log" | head -20 || true
  elif [ "$rc" -ne 0 ]; then
    status=1
    echo "fuzz_$target: FOUND A PROBLEM (see $log; the input is in $work/artifacts/):"
    grep -E "ERROR|fuzz_$target:|SUMMARY|Test unit written" "$log" | head -20 || true
  fi
  runs=$(grep -oE "stat::number_of_executed_units: *[0-9]+" "$log" | grep -oE "[0-9]+$" | tail -1 || true)
  cov=$(grep -oE "cov: [0-9]+" "$log" | tail -1 || true)
  echo "fuzz_$target: ${runs:-?} executions in ${seconds} s (${cov:-cov: ?}, corpus $(ls "$work/corpus_$target" | wc -l) inputs)"
done
exit "$status"
