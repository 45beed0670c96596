#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (a second build in build-asan).
# Sets up the Debian packages first, like run-tests.sh. The quick-preset smoke test is left out (it is the same
# code as the tiny experiment tests, 30x longer under the sanitizers).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh build >/dev/null
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEVONAV_SANITIZE=ON -DEVONAV_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd build-asan
ctest --output-on-failure -j"$(nproc)" -E 'QuickPresetSmoke'
