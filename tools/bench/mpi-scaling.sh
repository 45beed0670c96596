#!/usr/bin/env bash
# Speed-up of `mpirun -np N evonav experiment` (quick preset, no figures) and `evonav test` over N = 1, 2, 3
# processes, as medians of interleaved repeats, against one plain process with one thread ("serial"); "plain" is
# one process with every core's thread. Efficiency = speed-up / cores used (at most the machine's). Writes
# tools/bench/results/mpi-2core.csv. Usage: tools/bench/mpi-scaling.sh [REPEATS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
repeats=${1:-3}
build=${2:-build}
evonav=$PWD/$build/tools/evonav
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# --bind-to none: a rank with several threads may use every core (mpirun binds each rank to one core at -np <= 2).
mpirun_np() { mpirun --allow-run-as-root --oversubscribe --bind-to none --mca btl self,vader -np "$1" "${@:2}"; }
"$evonav" experiment --preset quick --no-figures --quiet --out "$work/quick" >/dev/null
# The test job: the 48 best genomes of those runs, each after an Interact #a learning episode, in the testing maze
# and the suite, 64 times over (about 25,000 trials).
mkdir -p "$work/genomes"
find "$work/quick/runs" -name 'best_f*.json' | while read -r f; do cp "$f" "$work/genomes/$(echo "${f#"$work"/}" | tr / _)"; done
mazes=()
for k in $(seq 64); do mazes+=(mazes/testing.json mazes/suite/*.json); done
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
declare -A times
for r in $(seq "$repeats"); do
  for n in serial plain 1 2 3; do
    for job in experiment test; do
      rm -rf "$work/out"
      if [ "$job" = experiment ]; then
        args=(experiment --preset quick --no-figures --quiet --out "$work/out")
      else
        args=(test --genomes "$work/genomes" --learn testing --quiet --out "$work/out" --maze "${mazes[@]}")
      fi
      case $n in
        serial) t=$(seconds "$evonav" "${args[@]}" --threads 1) ;;
        plain) t=$(seconds "$evonav" "${args[@]}") ;;
        *) t=$(seconds mpirun_np "$n" "$evonav" "${args[@]}") ;;
      esac
      times[$job,$n]+="$t "
    done
  done
done
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
out=tools/bench/results/mpi-2core.csv
echo "job,processes,median_seconds,speedup_vs_serial,efficiency_per_core,repeats,load_before" > "$out"
load=$(cut -d' ' -f1 /proc/loadavg)
for job in experiment test; do
  base=$(echo "${times[$job,serial]}" | median)
  for n in serial plain 1 2 3; do
    m=$(echo "${times[$job,$n]}" | median)
    case $n in serial) cores=1 ;; plain|1) cores=$(nproc) ;; *) cores=$(( n < $(nproc) ? n : $(nproc) )) ;; esac
    echo "$job,$n,$m,$(echo "scale=3; $base / $m" | bc),$(echo "scale=3; $base / $m / $cores" | bc),$repeats,$load" >> "$out"
  done
done
cat "$out"
