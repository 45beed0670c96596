#!/usr/bin/env bash
# Sets up (Debian packages + Release build) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
EVONAV_SETUP_TESTS=1 bash tools/setup.sh build
cd build
ctest --output-on-failure -j"$(nproc)"
