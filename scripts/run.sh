#!/usr/bin/env bash
# README quick start, command 1: set everything up (Debian packages, Release build) and run the main
# job on the default forward transition: plan, simulate, render transition.mp4 and the figures, and
# summarise, into out/forward/. Extra arguments replace the defaults and go to `tiltwing run`
# (e.g. scenarios/forward_ci.yaml --out out/ci --junit out/ci/junit.xml); see docs/run.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
if [ $# -eq 0 ]; then
  set -- scenarios/forward.yaml --out out/forward
fi
exec ./build/bin/tiltwing run "$@"
