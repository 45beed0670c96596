#!/usr/bin/env bash
# Whole-process timings of the speed goals, for one or more evonav binaries, as interleaved repeats (so that a
# change of the shared machine's load hits every binary alike):
#   evolve-1t / evolve-2t   a full CPNC MOOP run (300 generations, 56 individuals) at 1 and 2 threads (goal 4)
#   scaling                 the same run at 1 thread pinned to CPU 0, pinned to CPU 1, and at 2 threads, one after
#                           the other (rows scaling-cpu0, scaling-cpu1, scaling-2t): the two cores of a shared
#                           virtual machine often run at different speeds for minutes, so a 2-thread time is only
#                           comparable with 1-thread times on both cores of the same round (tools/bench/scaling.py)
#   adapt-1t                a CPNC MOOP run in the testing maze from a fixed pretrained population (goal 5's step)
#   sense                   `evonav sense` at the training maze's start (start-up, goal 3)
#   paper                   the whole `paper` preset: 180 + 40 runs, analyses, figures (goal 6; with --paper only)
#   generalist              the generalist experiment's FFNC run (`evolve --preset generalist`: CMA-ES on progress,
#                           8 fresh mazes a generation, 10^5 episodes) at 1 and at 2 threads (rows generalist-1t,
#                           generalist-2t; with --only generalist)
# Appends one row per timing to tools/bench/results/whole-runs-MACHINE.csv: job, binary label, commit, repeat,
# wall seconds, and the 1-minute load average before the timing.
# Usage: tools/bench/whole-runs.sh [--paper | --only JOB,...] [--repeats N] [--machine NAME] [--keep DIR]
#                                  LABEL=PATH/TO/evonav ...
#   --keep DIR keeps each binary's last paper experiment in DIR/LABEL (to compare the folders byte for byte).
#   e.g. tools/bench/whole-runs.sh --repeats 5 before=/tmp/old/tools/evonav after=build/tools/evonav
set -euo pipefail
cd "$(dirname "$0")/../.."
repeats=3
machine=cpp-2core
paper=0
only=
keep=
bins=()
while [ $# -gt 0 ]; do
  case $1 in
    --paper) paper=1 ;;
    --only) only=$2; shift ;;
    --keep) keep=$2; shift ;;
    --repeats) repeats=$2; shift ;;
    --machine) machine=$2; shift ;;
    *=*) bins+=("$1") ;;
    *) echo "whole-runs.sh: unknown argument '$1' (allowed: --paper, --only JOB,..., --repeats N, --machine NAME, --keep DIR, LABEL=BINARY)" >&2; exit 2 ;;
  esac
  shift
done
[ ${#bins[@]} -gt 0 ] || { echo "whole-runs.sh: name at least one LABEL=BINARY" >&2; exit 2; }
[[ "$repeats" =~ ^[1-9][0-9]*$ ]] || { echo "whole-runs.sh: --repeats $repeats: expected a whole number >= 1" >&2; exit 2; }
for b in "${bins[@]}"; do
  [ -x "${b#*=}" ] || { echo "whole-runs.sh: ${b#*=}: not an executable" >&2; exit 2; }
done
jobs=(evolve-1t evolve-2t adapt-1t sense)
[ "$paper" = 1 ] && jobs+=(paper)
if [ -n "$only" ]; then
  IFS=, read -r -a jobs <<< "$only"
  for j in "${jobs[@]}"; do
    case $j in evolve-1t|evolve-2t|scaling|adapt-1t|sense|paper|generalist) ;; *) echo "whole-runs.sh: --only: unknown job '$j' (allowed: evolve-1t, evolve-2t, scaling, adapt-1t, sense, paper, generalist)" >&2; exit 2 ;; esac
  done
fi
out=tools/bench/results/whole-runs-$machine.csv
[ -f "$out" ] || echo "job,binary,commit,repeat,seconds,load1" > "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The adaptation job's initial population: the final population of one short training run (same for every binary).
"${bins[0]#*=}" evolve --threads 0 --generations 10+20 --seed 5 --quiet --out "$work/pre" >/dev/null
python3 - "$work/pre/population.json" > "$work/adapt.json" <<'PY'
import json, sys
pop = json.load(open(sys.argv[1]))
genes = [m["genes"] for m in pop["individuals"]]
print(json.dumps({"maze_file": "mazes/testing.json", "initial": genes, "seed": 9}))
PY
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
for r in $(seq "$repeats"); do
  for job in "${jobs[@]}"; do
    for b in "${bins[@]}"; do
      label=${b%%=*}
      bin=${b#*=}
      case $job in
        scaling) parts=(scaling-cpu0 scaling-cpu1 scaling-2t) ;;
        generalist) parts=(generalist-1t generalist-2t) ;;
        *) parts=("$job") ;;
      esac
      for part in "${parts[@]}"; do
        rm -rf "$work/out"
        pin=()
        case $part in
          evolve-1t) args=(evolve --threads 1 --quiet --out "$work/out") ;;
          evolve-2t|scaling-2t) args=(evolve --threads 2 --quiet --out "$work/out") ;;
          scaling-cpu0) pin=(taskset -c 0); args=(evolve --threads 1 --quiet --out "$work/out") ;;
          scaling-cpu1) pin=(taskset -c 1); args=(evolve --threads 1 --quiet --out "$work/out") ;;
          adapt-1t) args=(evolve --threads 1 --quiet --config "$work/adapt.json" --out "$work/out") ;;
          sense) args=(sense --maze mazes/training.json --pose 10,10,0) ;;
          generalist-1t) args=(evolve --preset generalist --controller ffnc --threads 1 --quiet --out "$work/out") ;;
          generalist-2t) args=(evolve --preset generalist --controller ffnc --threads 2 --quiet --out "$work/out") ;;
          paper)
            dest=$work/out
            if [ -n "$keep" ]; then dest=$keep/$label; rm -rf "$dest"; mkdir -p "$keep"; fi
            args=(experiment --preset paper --quiet --out "$dest") ;;
        esac
        load=$(cut -d' ' -f1 /proc/loadavg)
        t0=$(date +%s.%N)
        "${pin[@]}" "$bin" "${args[@]}" >/dev/null
        t1=$(date +%s.%N)
        echo "$part,$label,$commit,$r,$(echo "$t1 - $t0" | bc),$load" | tee -a "$out"
      done
    done
  done
done
echo "appended to $out" >&2
