#!/usr/bin/env bash
# Sets up (Debian packages + Release build), checks that the setup script installs every Debian package the build
# used, and runs the whole test suite.
# The check is check-setup-deps (EVONAV_CHECK_SETUP_DEPS, else ../shared/tools/check-setup-deps beside the clone): it
# reads the headers and libraries the finished build used and names each Debian package that tools/setup.sh neither
# installs nor gets as a dependency. CI sets EVONAV_CHECK_SETUP_DEPS, so there a missing checker is an error.
set -euo pipefail
cd "$(dirname "$0")/.."
EVONAV_SETUP_TESTS=1 bash tools/setup.sh build
checker=${EVONAV_CHECK_SETUP_DEPS:-../shared/tools/check-setup-deps}
if [ -x "$checker" ]; then
  "$checker" build tools/setup.sh || { echo "run-tests: tools/setup.sh misses the packages above" >&2; exit 1; }
elif [ -n "${EVONAV_CHECK_SETUP_DEPS:-}" ]; then
  echo "run-tests: EVONAV_CHECK_SETUP_DEPS=$EVONAV_CHECK_SETUP_DEPS is not an executable" >&2
  exit 1
else
  echo "run-tests: no check-setup-deps at $checker; the setup script's package list is not checked" >&2
fi
cd build
ctest --output-on-failure -j"$(nproc)"
