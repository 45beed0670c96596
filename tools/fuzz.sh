#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer + UndefinedBehaviorSanitizer) and runs each for a
# bounded time on the corpus in tools/fuzz/corpus/TARGET. Crashing inputs are written to build-fuzz/crashes/;
# copy them to tests/regressions/TARGET/ so that test_regressions keeps checking them.
# Usage: tools/fuzz.sh [SECONDS_PER_TARGET]   (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
command -v clang++ >/dev/null || { echo "fuzz: needs clang++ (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DEVONAV_FUZZ=ON \
      -DEVONAV_BUILD_TESTS=OFF -DEVONAV_BUILD_BENCH=OFF -DEVONAV_SANITIZE=ON >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_maze fuzz_genome fuzz_config fuzz_checkpoint fuzz_csv
mkdir -p build-fuzz/crashes
for t in maze genome config checkpoint csv; do
  work=build-fuzz/corpus-$t
  mkdir -p "$work"
  echo "fuzz: $t for ${seconds}s"
  build-fuzz/tools/fuzz/fuzz_$t "$work" tools/fuzz/corpus/$t -max_total_time="$seconds" -max_len=16384 \
      -artifact_prefix=build-fuzz/crashes/$t- -print_final_stats=1 2>&1 | grep -E "stat::number_of_executed_units|ERROR|crash-" || true
done
ls build-fuzz/crashes
