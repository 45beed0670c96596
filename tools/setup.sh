#!/usr/bin/env bash
# Installs the Debian 12 packages evonav needs (when run as root or with sudo) and builds it in Release.
# Usage: tools/setup.sh [BUILD_DIR [TARGET...]]   (default: build, every target)
# With EVONAV_SETUP_TESTS=1 it also installs what only the tests use: ffmpeg (MP4 animations) and Chromium with its
# driver (the HTML report's tests in a real browser), and DEAP and pagmo2 (the examples of outside optimisers).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
targets=("$@")
pkgs=(build-essential cmake pkg-config git
      libbox2d-dev libeigen3-dev libosmesa6-dev libpng-dev libgif-dev
      libgtest-dev libgmock-dev libtbb-dev libcli11-dev nlohmann-json3-dev libfmt-dev libstb-dev
      libbenchmark-dev gnuplot-nox
      pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
      libopenmpi-dev openmpi-bin)
if [ "${EVONAV_SETUP_TESTS:-0}" = 1 ]; then pkgs+=(ffmpeg chromium chromium-driver python3-deap libpagmo-dev); fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
if [ ${#targets[@]} -gt 0 ]; then
  cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
else
  cmake --build "$build" -j"$(nproc)"
fi
