#!/bin/bash
# The pre-registered generalisation study (docs/generalisation/PLAN.md), end to end:
#   tools/generalisation-study.sh BIN OUT
# 1. `evonav study` trains the 480 runs of docs/generalisation/study-plan.json into OUT/study (resumable: run the
#    same command again after an interruption);
# 2. `evonav test` tests each regime's tested controllers (best_f2.json of every run) frozen for 500 steps on the
#    1,000 test mazes (with the OOD measure), on the paper's testing maze and the suite, and on the 50 validation
#    mazes, without noise, one folder per (regime, kind, mode);
# 3. `evonav compare` puts CPNC against FFNC per (regime, mode) on the test split: OUT/compare/R-MODE/compare.csv.
# Every step keeps its finished work; wall times go to OUT/times.txt.
set -euo pipefail
BIN=$(realpath "$1"); OUT=$(realpath -m "$2")
SET=docs/generalisation/sets/study.json
cd "$(dirname "$0")/.."
mkdir -p "$OUT"
stamp() { echo "$1 $(date +%s)" >> "$OUT/times.txt"; }
stamp start-training
"$BIN" study --plan docs/generalisation/study-plan.json --out "$OUT/study"
stamp end-training
for R in R0 R1 R2 R3; do
  for K in cpnc ffnc; do
    for M in moop soop-f2; do
      files=("$OUT"/study/variants/$R/runs/$K-$M/run-*/best_f2.json)
      [ ${#files[@]} -eq 30 ] || { echo "$R $K-$M: ${#files[@]} tested controllers, expected 30" >&2; exit 1; }
      args=()
      for f in "${files[@]}"; do args+=(--genomes "$f"); done
      [ -f "$OUT/test/$R-$K-$M/trials.csv" ] ||
        "$BIN" test "${args[@]}" --maze-set "$SET:test" --learn none --steps 500 --noise none --ood --quiet \
          --out "$OUT/test/$R-$K-$M"
      [ -f "$OUT/suite/$R-$K-$M/trials.csv" ] ||
        "$BIN" test "${args[@]}" --maze mazes/testing.json $(printf -- '--maze %s ' mazes/suite/*.json) --learn none \
          --steps 500 --noise none --quiet --out "$OUT/suite/$R-$K-$M"
      [ -f "$OUT/validation/$R-$K-$M/trials.csv" ] ||
        "$BIN" test "${args[@]}" --maze-set "$SET:validation" --learn none --steps 500 --noise none --quiet \
          --out "$OUT/validation/$R-$K-$M"
    done
  done
done
stamp end-tests
for R in R0 R1 R2 R3; do
  for M in moop soop-f2; do
    "$BIN" compare "$OUT/test/$R-cpnc-$M" "$OUT/test/$R-ffnc-$M" --out "$OUT/compare/$R-$M" > /dev/null
  done
done
stamp end
