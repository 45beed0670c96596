#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (a second build in build-asan), pytest
# included (through an interpreter with the sanitizer runtimes preloaded). Sets up the Debian packages first, like
# run-tests.sh. The quick-preset smoke test is left out (it is the same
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
ctest --output-on-failure -j"$(nproc)" -E 'QuickPresetSmoke|ClusterMpi'
# Open MPI keeps its own allocations, and those of the plug-ins it unloads, until exit; LeakSanitizer cannot tell
# them from evonav's by name, so the MPI jobs run with leak detection off (ASan's other checks and UBSan stay on).
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ctest --output-on-failure -j1 -R 'ClusterMpi'
