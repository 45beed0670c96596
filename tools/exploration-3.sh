#!/usr/bin/env bash
# Exploration III (docs/generalisation/exploration-3/PLAN.md): the generalist preset at 3x10^5 episodes under four
# arms (reference, ipop, bipop, warm) for ffnc, elman, cpnc and cpnc without lifetime learning, seeds 1-3; each
# champion tested frozen on the dev split. Then prints the per-run table (arm, kind, seed, dev reach, restarts,
# seconds). Resumable: a finished run, imitation or test is reused.
# Usage: tools/exploration-3.sh [WORK_DIR] [EVONAV_BINARY] [ARMS] [KINDS]
set -euo pipefail
work=${1:-exploration-3}
bin=${2:-build/tools/evonav}
arms=${3:-reference ipop bipop warm}
kinds=${4:-ffnc elman cpnc cpnc-nolearn}
dev=mazes/sets/study-2.json:dev
budget=300000
mkdir -p "$work"

kind_sets() {  # the evolve options of a kind
  case $1 in
    cpnc-nolearn) echo "--controller cpnc --set params.alpha0=0" ;;
    *) echo "--controller $1" ;;
  esac
}

student() {  # the kind's imitation of wall_follow on dev: the warm arm's first mean
  local kind=$1 dir="$work/imitate-$1"
  if [ ! -f "$dir/student.json" ]; then
    case $kind in
      ffnc) "$bin" imitate --teacher baseline:wall_follow --kind ffnc --fitter adam --maze-set "$dev" --out "$dir" --quiet ;;
      cpnc-nolearn) "$bin" imitate --teacher baseline:wall_follow --kind cpnc --set alpha0=0 --generations 2000 \
        --maze-set "$dev" --out "$dir" --quiet ;;
      *) "$bin" imitate --teacher baseline:wall_follow --kind "$kind" --generations 2000 --maze-set "$dev" \
        --out "$dir" --quiet ;;
    esac
  fi
  echo "$dir/student.json"
}

arm_sets() {  # the evolve options of an arm for a kind
  case $1 in
    reference) echo "" ;;
    ipop) echo "--set restarts=ipop --set restart_patience=5" ;;
    bipop) echo "--set restarts=bipop --set restart_patience=5" ;;
    warm) echo "--set initial_genome=$(realpath "$(student "$2")")" ;;
  esac
}

dev_reach() { /usr/bin/python3 "$(dirname "$0")/summary-reach.py" "$1" --counts; }  # "reached of 200 | share% [...]"

echo "| arm | kind | seed | dev mazes reached | dev reach [95% Wilson] | restarts | seconds |"
echo "|---|---|---|---|---|---:|---:|"
for arm in $arms; do
  for kind in $kinds; do
    for seed in 1 2 3; do
      run="$work/$arm-$kind-$seed"
      if [ ! -f "$run/manifest.json" ]; then
        start=$(date +%s.%N)
        # shellcheck disable=SC2046
        "$bin" evolve --preset generalist $(kind_sets "$kind") $(arm_sets "$arm" "$kind") --seed "$seed" \
          --set budget_episodes=$budget --out "$run" --quiet
        echo "$(date +%s.%N) - $start" | bc > "$run/seconds"
      fi
      [ -f "$run/dev/summary.csv" ] || "$bin" test --genomes "$run/best_progress.json" --maze-set "$dev" \
        --out "$run/dev" --quiet
      restarts=0
      [ -f "$run/restarts.csv" ] && restarts=$(($(wc -l < "$run/restarts.csv") - 2))
      printf '| %s | %s | %s | %s | %s | %.0f |\n' "$arm" "$kind" "$seed" "$(dev_reach "$run/dev/summary.csv")" \
        "$restarts" "$(cat "$run/seconds")"
    done
  done
done
