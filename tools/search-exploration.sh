#!/bin/bash
# The equal-budget exploration of search algorithms (docs/generalisation/exploration/README.md):
#   tools/search-exploration.sh BIN OUT [ARM ...]
# For each arm (all of them by default) and seeds 1..SEEDS (5), `evonav evolve` trains an FFNC on
# docs/generalisation/exploration/base.json with the arm's settings into OUT/runs/ARM/seed-S (a finished run is kept,
# an interrupted one resumed); `evonav test` then tests each run's champion (chosen on the validation split) frozen
# for 500 steps on the study set's 1,000 test mazes into OUT/test/ARM; tools/search-exploration.py tabulates the
# reach into OUT/exploration.md and OUT/exploration.csv. Wall times go to OUT/times.txt.
set -euo pipefail
BIN=$(realpath "$1"); OUT=$(realpath -m "$2"); shift 2
SEEDS=${SEEDS:-5}
cd "$(dirname "$0")/.."
BASE=docs/generalisation/exploration/base.json
SET=docs/generalisation/sets/study.json
GEO="'objectives=[\"f2_geodesic\"]'"
CURRICULUM='curriculum={"measure": "shortest_path_cm", "levels": 4, "advance_at": 0.25}'
declare -A ARMS=(
  [nsga2-f2-fresh]="--mode soop-f2"
  [nsga2-geodesic-fresh]="--mode soop --set $GEO"
  [novelty-fresh]="--mode soop --set $GEO --set algorithm=novelty"
  [map_elites-fresh]="--mode soop --set $GEO --set algorithm=map_elites"
  [cmaes-fresh]="--mode soop --set $GEO --set algorithm=cmaes"
  [openai_es-fresh]="--mode soop --set $GEO --set algorithm=openai_es"
  [nsga2-f2-curriculum]="--mode soop-f2 --set '$CURRICULUM'"
  [nsga2-geodesic-curriculum]="--mode soop --set $GEO --set '$CURRICULUM'"
  [novelty-curriculum]="--mode soop --set $GEO --set algorithm=novelty --set '$CURRICULUM'"
  [map_elites-curriculum]="--mode soop --set $GEO --set algorithm=map_elites --set '$CURRICULUM'"
  [cmaes-curriculum]="--mode soop --set $GEO --set algorithm=cmaes --set '$CURRICULUM'"
  [openai_es-curriculum]="--mode soop --set $GEO --set algorithm=openai_es --set '$CURRICULUM'"
)
ORDER=(nsga2-f2-fresh nsga2-geodesic-fresh novelty-fresh map_elites-fresh cmaes-fresh openai_es-fresh
       nsga2-f2-curriculum nsga2-geodesic-curriculum novelty-curriculum map_elites-curriculum cmaes-curriculum
       openai_es-curriculum)
[ $# -gt 0 ] && ORDER=("$@")
mkdir -p "$OUT"
stamp() { echo "$1 $(date +%s)" >> "$OUT/times.txt"; }
for ARM in "${ORDER[@]}"; do
  [ -n "${ARMS[$ARM]+x}" ] || { echo "unknown arm '$ARM' (allowed: ${!ARMS[*]})" >&2; exit 2; }
  for S in $(seq 1 "$SEEDS"); do
    RUN="$OUT/runs/$ARM/seed-$S"
    [ -f "$RUN/manifest.json" ] && continue
    stamp "start $ARM seed-$S"
    if [ -f "$RUN/checkpoint.json" ]; then
      "$BIN" evolve --resume "$RUN" --quiet
    else
      rm -rf "$RUN"; mkdir -p "$(dirname "$RUN")"
      eval "\"$BIN\" evolve --config $BASE ${ARMS[$ARM]} --seed $S --out \"$RUN\" --quiet"
    fi
    stamp "end $ARM seed-$S"
  done
  if [ ! -f "$OUT/test/$ARM/trials.csv" ]; then
    args=()
    for S in $(seq 1 "$SEEDS"); do  # the champion of the run's one objective
      R="$OUT/runs/$ARM/seed-$S"
      if [ -f "$R/best_f2_geodesic.json" ]; then args+=(--genomes "$R/best_f2_geodesic.json"); else args+=(--genomes "$R/best_f2.json"); fi
    done
    "$BIN" test "${args[@]}" --maze-set "$SET:test" --learn none --steps 500 --noise none --quiet --out "$OUT/test/$ARM"
    stamp "tested $ARM"
  fi
done
python3 tools/search-exploration.py "$OUT"
