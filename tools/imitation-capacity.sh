#!/usr/bin/env bash
# What each kind can hold: `evonav imitate` of each kind and size by each fitter that suits it, with wall_follow and
# bug as teachers, on a maze set's development split; then `evonav test` of each student on the same split, frozen,
# and for the CPNC also after an Interact #a in each test maze (--learn testing). Prints the markdown table of
# docs/controllers.md ("What each kind can hold"). Resumable: a finished imitation or test is reused.
# Usage: tools/imitation-capacity.sh [WORK_DIR] [EVONAV_BINARY] [SET:SPLIT]
set -euo pipefail
work=${1:-capacity}
bin=${2:-build/tools/evonav}
split=${3:-mazes/sets/study-2.json:dev}
mkdir -p "$work"
# kind|params (--set)|fitter|more imitate options
rows=(
  'ffnc|neurons=9|adam|'
  'ffnc|neurons=9|es|'
  'ffnc|neurons=9|es|--generations 2000'
  'elman|neurons=9|adam|'
  'elman|neurons=9|es|'
  'elman|neurons=9|es|--generations 2000'
  'ctrnn|neurons=9|adam|'
  'ctrnn|neurons=9|es|'
  'ctrnn|neurons=9|es|--generations 2000'
  'cpnc|neurons=9|rule|'
  'cpnc|neurons=9|es|'
  'cpnc|neurons=9|es|--generations 2000'
  'cpnc|neurons=36|rule|'
  'cpnc|neurons=36|es|'
  'cpnc|neurons=36|es|--generations 2000'
  'cpnc|neurons=144|rule|'
)
# "share% [Wilson low, high]" of the student's row of a test's summary.csv.
reach() { /usr/bin/python3 "$(dirname "$0")/summary-reach.py" "$1"; }
echo "| teacher | student | fitter | data (steps) | loss (train / held out) | reach, frozen [95% Wilson] | reach after an Interact #a in the test maze | seconds |"
echo "|---|---|---|---:|---|---|---|---:|"
for teacher in wall_follow bug; do
  for row in "${rows[@]}"; do
    IFS='|' read -r kind params fitter more <<<"$row"
    name="$teacher-$kind-${params#neurons=}-$fitter${more:+-g${more##* }}"
    dir="$work/$name"
    if [ ! -f "$dir/student.json" ]; then
      start=$(date +%s.%N)
      # shellcheck disable=SC2086
      "$bin" imitate --teacher "baseline:$teacher" --kind "$kind" --set "$params" --fitter "$fitter" $more \
        --maze-set "$split" --out "$dir" --quiet
      echo "$(date +%s.%N) - $start" | bc > "$dir/seconds"
    fi
    [ -f "$dir/test/summary.csv" ] || "$bin" test --genomes "$dir/student.json" --maze-set "$split" --out "$dir/test" --quiet
    learnt="-"
    if [ "$kind" = cpnc ]; then
      [ -f "$dir/test-learn/summary.csv" ] || "$bin" test --genomes "$dir/student.json" --maze-set "$split" \
        --learn testing --out "$dir/test-learn" --quiet
      learnt=$(reach "$dir/test-learn/summary.csv")
    fi
    last=$(tail -1 "$dir/imitate.csv")
    IFS=',' read -r _ data train held _ <<<"$last"
    printf '| %s | %s %s | %s | %s | %.4f / %.4f | %s | %s | %.0f |\n' "$teacher" "$kind" "$params" "$fitter${more:+ $more}" "$data" \
      "$train" "$held" "$(reach "$dir/test/summary.csv")" "$learnt" "$(cat "$dir/seconds")"
  done
done
