#!/usr/bin/env bash
# README quick start, command 1: set everything up and run the main job on the default
# forward transition. Extra arguments go to `tiltwing run` (e.g. a scenario and --out).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
if [ $# -eq 0 ]; then
  set -- scenarios/forward.yaml --out out/forward
fi
exec ./build/bin/tiltwing plan "$@"
