#!/bin/bash
# Study II (docs/generalisation/study-2/PLAN.md):
#   tools/generalisation-study.sh BIN OUT [ARM ...]
# For each arm (all five by default), kind (cpnc, ffnc, elman) and seed 1..SEEDS (10), `evonav evolve` trains into
# OUT/runs/ARM/KIND/seed-S (a finished run is kept, an interrupted one resumed); `evonav test` then tests every run's
# validated champion frozen for 500 steps on the test and ood splits of SET (OUT/test/ARM/KIND, OUT/ood/ARM/KIND),
# and the baselines once on each (OUT/test/baselines, OUT/ood/baselines); tools/generalisation-study.py writes the
# tables, verdicts and figures into OUT/results. PILOT=1 runs seeds 1-2 only and writes OUT/pilot.txt. Wall times go
# to OUT/times.txt.
#   SEEDS (10), BUDGET (100000), SET (docs/generalisation/sets/study-2.json), KINDS ("cpnc ffnc elman"),
#   BASE (docs/generalisation/study-2/base.json), R1 (docs/generalisation/cpnc-arms/r1.json)
set -euo pipefail
BIN=$(realpath "$1"); OUT=$(realpath -m "$2"); shift 2
cd "$(dirname "$0")/.."
set -f  # the settings hold brackets: no globbing
SEEDS=${SEEDS:-10}; BUDGET=${BUDGET:-100000}
SET=${SET:-docs/generalisation/sets/study-2.json}
KINDS=${KINDS:-cpnc ffnc elman}
BASE=${BASE:-docs/generalisation/study-2/base.json}
R1=${R1:-docs/generalisation/cpnc-arms/r1.json}
[ "${PILOT:-0}" = 1 ] && SEEDS=2
PROGRESS="--mode soop --set objectives=[\"progress\"]"
CURRICULUM='curriculum={"measure": "shortest_path_cm", "levels": 4, "advance_at": 0.25}'
VALIDATION="validation_mazes=$SET:validation"
declare -A ARMS=(
  [r1]="--config $R1 --mode soop-f2 --set generations_phase2=1000000 --set $VALIDATION --set champion=validation"
  [nsga2-progress]="--config $BASE $PROGRESS"
  [cmaes-progress]="--config $BASE $PROGRESS --set algorithm=cmaes"
  [novelty-progress]="--config $BASE $PROGRESS --set algorithm=novelty --set novelty_fitness=true --set behaviour=wall_and_heading"
  [cmaes-curriculum]="--config $BASE $PROGRESS --set algorithm=cmaes --set CURRICULUM"
)
ORDER=(r1 nsga2-progress cmaes-progress novelty-progress cmaes-curriculum)
[ $# -gt 0 ] && ORDER=("$@")
mkdir -p "$OUT"
source tools/arm-runs.sh
champion() { if [ -f "$1/best_progress.json" ]; then echo "$1/best_progress.json"; else echo "$1/best_f2.json"; fi; }
t0=$(date +%s)
for ARM in "${ORDER[@]}"; do
  [ -n "${ARMS[$ARM]+x}" ] || { echo "unknown arm '$ARM' (allowed: ${!ARMS[*]})" >&2; exit 2; }
  for KIND in $KINDS; do
    for S in $(seq 1 "$SEEDS"); do
      # shellcheck disable=SC2086
      args=(${ARMS[$ARM]} --controller "$KIND" --set "budget_episodes=$BUDGET" --seed "$S")
      for i in "${!args[@]}"; do [ "${args[$i]}" = CURRICULUM ] && args[$i]=$CURRICULUM; done
      train "$OUT/runs/$ARM/$KIND/seed-$S" "$ARM/$KIND seed-$S" "${args[@]}"
    done
  done
done
t1=$(date +%s)
for SPLIT in test ood; do
  for ARM in "${ORDER[@]}"; do
    for KIND in $KINDS; do
      T="$OUT/$SPLIT/$ARM/$KIND"
      [ -f "$T/trials.csv" ] && continue
      g=(); for S in $(seq 1 "$SEEDS"); do g+=(--genomes "$(champion "$OUT/runs/$ARM/$KIND/seed-$S")"); done
      "$BIN" test "${g[@]}" --maze-set "$SET:$SPLIT" --learn none --steps 500 --noise none --quiet --out "$T"
      stamp "tested $ARM/$KIND $SPLIT"
    done
  done
  [ -f "$OUT/$SPLIT/baselines/trials.csv" ] || \
    "$BIN" test --baseline wall_follow --baseline bug --maze-set "$SET:$SPLIT" --quiet --out "$OUT/$SPLIT/baselines"
done
t2=$(date +%s)
if [ "${PILOT:-0}" = 1 ]; then
  runs=$(( ${#ORDER[@]} * $(echo $KINDS | wc -w) * SEEDS ))
  { echo "pilot: $runs runs trained in $((t1 - t0)) s, tested in $((t2 - t1)) s"
    echo "projected for 10 seeds: $(( (t2 - t0) * 10 / SEEDS / 60 )) min"; } | tee "$OUT/pilot.txt"
  exit 0
fi
python3 tools/generalisation-study.py "$OUT" "${ORDER[@]}"
