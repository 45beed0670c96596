#!/bin/bash
# Study III (docs/generalisation/study-3/PLAN.md):
#   tools/study-3.sh BIN OUT [ARM ...]
# For the warm arm, `evonav imitate` first fits each kind's student to wall_follow on SET's imitation split
# (OUT/students/KIND; a finished fit is kept). Then for each arm (reference, warm, ipop-floor by default), kind
# (ffnc, elman, cpnc, cpnc-nolearn) and seed 1..SEEDS (10), `evonav evolve` trains into OUT/runs/ARM/KIND/seed-S (a
# finished run is kept, an interrupted one resumed). `evonav test` tests every run's validated champion frozen for 500
# steps on the test and ood splits of SET (OUT/test/ARM/KIND, OUT/ood/ARM/KIND), the baselines once on each
# (OUT/SPLIT/baselines) and the students before evolution (OUT/SPLIT/students); tools/study-3.py writes the tables,
# verdicts and figures into OUT/results. PILOT=1 trains and times seeds 1-2 only, writes OUT/pilot.txt with the
# projection for SEEDS seeds and tests nothing. Wall times go to OUT/times.txt.
#   SEEDS (10), BUDGET (300000), SET (docs/generalisation/sets/study-3.json), KINDS ("ffnc elman cpnc cpnc-nolearn"),
#   BASE (docs/generalisation/study-3/base.json), CPNC_GENERATIONS (2000: es generations of a CPNC fit),
#   FIT (extra options of every imitation, for a quick test)
set -euo pipefail
BIN=$(realpath "$1"); OUT=$(realpath -m "$2"); shift 2
cd "$(dirname "$0")/.."
SEEDS=${SEEDS:-10}; BUDGET=${BUDGET:-300000}
SET=${SET:-docs/generalisation/sets/study-3.json}
KINDS=${KINDS:-ffnc elman cpnc cpnc-nolearn}
BASE=${BASE:-docs/generalisation/study-3/base.json}
FIT=${FIT:-}
CPNC_GENERATIONS=${CPNC_GENERATIONS:-2000}
ALL_SEEDS=$SEEDS
[ "${PILOT:-0}" = 1 ] && SEEDS=2
ORDER=(reference warm ipop-floor)
[ $# -gt 0 ] && ORDER=("$@")
for ARM in "${ORDER[@]}"; do
  case $ARM in reference|warm|ipop-floor) ;; *) echo "unknown arm '$ARM' (allowed: reference, warm, ipop-floor)" >&2; exit 2 ;; esac
done
for KIND in $KINDS; do
  case $KIND in ffnc|elman|cpnc|cpnc-nolearn) ;; *) echo "unknown kind '$KIND' (allowed: ffnc, elman, cpnc, cpnc-nolearn)" >&2; exit 2 ;; esac
done
mkdir -p "$OUT"
source tools/arm-runs.sh

kind_args() {  # the evolve options of a kind
  case $1 in
    cpnc-nolearn) echo "--controller cpnc --set params.alpha0=0" ;;
    *) echo "--controller $1" ;;
  esac
}

student() {  # fits the kind's imitation of wall_follow once; prints its genome file
  local kind=$1 dir="$OUT/students/$1"
  if [ ! -f "$dir/student.json" ]; then
    stamp "start imitate $kind"
    rm -rf "$dir"
    mkdir -p "$OUT/students"
    local fit
    case $kind in
      ffnc|elman) fit=(--kind "$kind" --fitter adam) ;;
      cpnc) fit=(--kind cpnc --generations "$CPNC_GENERATIONS") ;;
      cpnc-nolearn) fit=(--kind cpnc --set alpha0=0 --generations "$CPNC_GENERATIONS") ;;
    esac
    # shellcheck disable=SC2086
    "$BIN" imitate --teacher baseline:wall_follow "${fit[@]}" $FIT --maze-set "$SET:imitation" --out "$dir" --quiet >&2
    stamp "end imitate $kind"
  fi
  echo "$dir/student.json"
}

arm_args() {  # the evolve options of an arm for a kind
  case $1 in
    reference) echo "" ;;
    warm) echo "--set initial_genome=$(student "$2")" ;;
    ipop-floor) echo "--set restarts=ipop --set restart_patience=5 --set restart_floor=0.25" ;;
  esac
}

t0=$(date +%s)
for ARM in "${ORDER[@]}"; do
  for KIND in $KINDS; do
    [ "$ARM" = warm ] && student "$KIND" > /dev/null
    extra=$(arm_args "$ARM" "$KIND")
    for S in $(seq 1 "$SEEDS"); do
      # shellcheck disable=SC2086
      train "$OUT/runs/$ARM/$KIND/seed-$S" "$ARM/$KIND seed-$S" --config "$BASE" $(kind_args "$KIND") $extra \
        --set "budget_episodes=$BUDGET" --seed "$S"
    done
  done
done
t1=$(date +%s)
if [ "${PILOT:-0}" = 1 ]; then
  runs=$(( ${#ORDER[@]} * $(echo $KINDS | wc -w) * SEEDS ))
  { echo "pilot: $runs runs (seeds 1-$SEEDS) and their students trained in $((t1 - t0)) s"
    echo "projected training for $ALL_SEEDS seeds: $(( (t1 - t0) * ALL_SEEDS / SEEDS / 60 )) min"; } | tee "$OUT/pilot.txt"
  exit 0
fi
for SPLIT in test ood; do
  for ARM in "${ORDER[@]}"; do
    for KIND in $KINDS; do
      T="$OUT/$SPLIT/$ARM/$KIND"
      [ -f "$T/trials.csv" ] && continue
      g=(); for S in $(seq 1 "$SEEDS"); do g+=(--genomes "$OUT/runs/$ARM/$KIND/seed-$S/best_progress.json"); done
      "$BIN" test "${g[@]}" --maze-set "$SET:$SPLIT" --learn none --steps 500 --noise none --quiet --out "$T"
      stamp "tested $ARM/$KIND $SPLIT"
    done
  done
  if [ ! -f "$OUT/$SPLIT/baselines/trials.csv" ]; then
    "$BIN" test --baseline wall_follow --baseline bug --maze-set "$SET:$SPLIT" --steps 500 --quiet \
      --out "$OUT/$SPLIT/baselines"
    stamp "tested baselines $SPLIT"
  fi
  if [ -d "$OUT/students" ] && [ ! -f "$OUT/$SPLIT/students/trials.csv" ]; then
    g=(); for KIND in $KINDS; do [ -f "$OUT/students/$KIND/student.json" ] && g+=(--genomes "$OUT/students/$KIND/student.json"); done
    if [ ${#g[@]} -gt 0 ]; then
      "$BIN" test "${g[@]}" --maze-set "$SET:$SPLIT" --learn none --steps 500 --noise none --quiet \
        --out "$OUT/$SPLIT/students"
      stamp "tested students $SPLIT"
    fi
  fi
done
/usr/bin/python3 tools/study-3.py "$OUT" "${ORDER[@]}"
