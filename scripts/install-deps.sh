#!/usr/bin/env bash
# Installs every Debian 12 package tiltwing needs. Idempotent: quick when all are present.
set -euo pipefail

PKGS=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev
  libmujoco-dev libqhull-dev
  libosmesa6-dev libgl-dev libpng-dev
  ffmpeg libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  libnlopt-cxx-dev
  coinor-libipopt-dev coinor-libclp-dev libglpk-dev libsdp-dev
  libyaml-cpp-dev nlohmann-json3-dev libxml2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  python3-distributed
  chromium python3-websocket
  clang libclang-rt-14-dev
)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
