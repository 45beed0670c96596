#!/bin/bash
# Why CPNCs stop learning on several mazes (docs/generalisation/cpnc-arms/README.md):
#   tools/cpnc-arms.sh BIN OUT [ARM ...]
# For each arm (all of them by default) and seeds 1..SEEDS (10), `evonav evolve` trains a CPNC under the first study's
# R1 (docs/generalisation/cpnc-arms/r1.json: 20 train mazes, K = 4 rotating every 10 generations, random starts,
# SOOP-F2, the paper's 56 x (50 + 250)) with the arm's switch into OUT/runs/ARM/seed-S (a finished run is kept, an
# interrupted one resumed). `evonav test` then tests each run's best_f2.json frozen (--learn none) for 500 steps on
# the 50 validation and the 1,000 test mazes of docs/generalisation/sets/study.json into OUT/validation/ARM and
# OUT/test/ARM, and tools/cpnc-arms.py tabulates OUT/arms.md and OUT/arms.csv. Wall times go to OUT/times.txt.
set -euo pipefail
BIN=$(realpath "$1"); OUT=$(realpath -m "$2"); shift 2
SEEDS=${SEEDS:-10}
cd "$(dirname "$0")/.."
BASE=docs/generalisation/cpnc-arms/r1.json
SET=docs/generalisation/sets/study.json
declare -A ARMS=(
  [reset]=""
  [carry]="--set maze_learning=carry"
  [learn_first]="--set maze_learning=learn_first"
  [no_learning]="--set params.alpha0=0 --set params.kohonen_mutation=on"
  [mean_write_back]="--set maze_learning=reset_mean"
  [fixed_starts]="--set start_poses=fixed"
  [groups_by_maze]="--set groups_by=maze"
  [no_learning_no_mutation]="--set params.alpha0=0"
  [kohonen_mutation]="--set params.kohonen_mutation=on"
  [one_maze]="--set mazes_per_evaluation=1"
  [conscience]="--set params.winner=conscience"
  [ffnc]="--controller ffnc"
  [elman]="--controller elman"
)
# The seven arms, four controls that take no_learning apart and test the explanations it suggests, and the FFNC and
# Elman kinds under the same R1 as reference rows.
ORDER=(reset carry learn_first no_learning mean_write_back fixed_starts groups_by_maze
       no_learning_no_mutation kohonen_mutation one_maze conscience ffnc elman)
[ $# -gt 0 ] && ORDER=("$@")
mkdir -p "$OUT"
source tools/arm-runs.sh
for ARM in "${ORDER[@]}"; do
  [ -n "${ARMS[$ARM]+x}" ] || { echo "unknown arm '$ARM' (allowed: ${!ARMS[*]})" >&2; exit 2; }
  for S in $(seq 1 "$SEEDS"); do
    # shellcheck disable=SC2086
    train "$OUT/runs/$ARM/seed-$S" "$ARM seed-$S" --config "$BASE" ${ARMS[$ARM]} --seed "$S"
  done
  args=()
  for S in $(seq 1 "$SEEDS"); do args+=(--genomes "$OUT/runs/$ARM/seed-$S/best_f2.json"); done
  for SPLIT in validation test; do
    [ -f "$OUT/$SPLIT/$ARM/trials.csv" ] && continue
    "$BIN" test "${args[@]}" --maze-set "$SET:$SPLIT" --learn none --steps 500 --noise none --quiet \
      --out "$OUT/$SPLIT/$ARM"
    stamp "tested $ARM $SPLIT"
  done
done
python3 tools/cpnc-arms.py "$OUT" "${ORDER[@]}"
