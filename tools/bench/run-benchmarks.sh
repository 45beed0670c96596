#!/usr/bin/env bash
# Runs every Google Benchmark binary and keeps the results as data: tools/bench/results/MACHINE.csv (Google
# Benchmark's CSV output, repetitions with their median/mean/stddev aggregates), and MACHINE.txt (the machine,
# its load and the commit). Usage: tools/bench/run-benchmarks.sh [MACHINE] [BUILD_DIR]   (defaults: cpp-2core, build)
set -euo pipefail
cd "$(dirname "$0")/../.."
machine=${1:-cpp-2core}
build=${2:-build}
out=tools/bench/results
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for b in bench_engine bench_evolution bench_mazes; do
  "$build/tools/bench/$b" --benchmark_repetitions=5 --benchmark_out="$tmp/$b.json" --benchmark_out_format=json >/dev/null
done
# One CSV of Google Benchmark's results (its own CSV writer needs the same counters in every benchmark): one row per
# repetition and aggregate, user counters (the step breakdown) in the last column as name=value pairs.
python3 - "$tmp/bench_engine.json" "$tmp/bench_evolution.json" "$tmp/bench_mazes.json" > "$out/$machine.csv" <<'PY'
import json, sys
fixed = ["name", "run_name", "run_type", "aggregate_name", "repetitions", "iterations", "real_time", "cpu_time", "time_unit"]
print("binary," + ",".join(fixed) + ",counters")
for path in sys.argv[1:]:
    binary = path.rsplit("/", 1)[-1][:-5]
    for b in json.load(open(path))["benchmarks"]:
        counters = ";".join(f"{k}={b[k]}" for k in sorted(b) if k not in fixed and k not in
                            ("family_index", "per_family_instance_index", "repetition_index", "threads", "error_occurred", "error_message"))
        print(",".join([binary] + [str(b.get(k, "")) for k in fixed] + [counters]))
PY
{
  echo "machine: $machine ($(nproc) cores, $(uname -sr))"
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/$machine.txt"
echo "wrote $out/$machine.csv and $out/$machine.txt" >&2
