#!/usr/bin/env bash
# Installs the Debian dependencies, then configures and builds tiltwing (Release, Ninja) in build/, and
# makes the Python package built there importable by /usr/bin/python3 (scripts/link-python.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# a build/ configured earlier with another generator cannot be reused by this one: start it afresh
if [ -f build/CMakeCache.txt ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' build/CMakeCache.txt; then
  rm -rf build/CMakeCache.txt build/CMakeFiles
fi
cmake --preset release >/dev/null
cmake --build build -j"$(nproc)"
bash scripts/link-python.sh build
