#!/usr/bin/env bash
# Runs `evonav experiment --preset paper --runs 10 --adaptation-runs 0` for the baseline and each first-layer
# switch of SPEC 10 (A20-A25) alone, plus a few combinations, and prints the markdown table of
# docs/clustering/RESULTS.md. Resumable: finished experiments are reused. About 3-5 minutes per variant on 2 cores.
# Usage: tools/clustering-table.sh [WORK_DIR] [EVONAV_BINARY]
set -euo pipefail
work=${1:-clustering-study}
bin=${2:-build/tools/evonav}
mkdir -p "$work"
variants=(
  'baseline|{}'
  'small|{"kohonen_init":"small"}'
  'sampled|{"kohonen_init":"sampled"}'
  'unit|{"normalise":"unit"}'
  'conscience|{"winner":"conscience"}'
  'lifetime|{"alpha_schedule":"lifetime"}'
  'kmut|{"kohonen_mutation":"on"}'
  'ring|{"neighbourhood":"ring"}'
  'grid|{"neighbourhood":"grid"}'
  'small-conscience|{"kohonen_init":"small","winner":"conscience"}'
  'small-ring|{"kohonen_init":"small","neighbourhood":"ring"}'
  'sampled-conscience-ring|{"kohonen_init":"sampled","winner":"conscience","neighbourhood":"ring"}'
  'small-conscience-grid|{"kohonen_init":"small","winner":"conscience","neighbourhood":"grid"}'
  'unit-conscience-ring|{"normalise":"unit","winner":"conscience","neighbourhood":"ring"}'
)
echo "| variant (params) | MOOP: controllers, classes used, used >= 5%, dead | SOOP-F2: classes used, used >= 5%, dead | S median CPNC / FFNC | best F1 median CPNC / FFNC | best F2 median CPNC / FFNC | reached the testing target: CPNC moop, soop-f1, soop-f2 / FFNC moop, soop-f1, soop-f2 |"
echo "|---|---|---|---|---|---|---|"
for v in "${variants[@]}"; do
  name=${v%%|*}
  params=${v#*|}
  out="$work/paper-$name"
  if [ "$params" = "{}" ]; then echo '{}' > "$work/$name.json"; else echo "{\"run\": {\"params\": $params}}" > "$work/$name.json"; fi
  "$bin" experiment --preset paper --runs 10 --adaptation-runs 0 --config "$work/$name.json" --out "$out" --quiet --no-figures >&2
  cl() { awk -F, -v c="$1" '$1==c{printf "%s", $0}' "$out/tables/clustering_summary.csv"; }
  moop=$(cl cpnc-moop | awk -F, '{printf "%s, %s, %s, %s", $2, $3, $4, $5}')
  sf2=$(cl cpnc-soop-f2 | awk -F, '{printf "%s, %s, %s", $3, $4, $5}')
  med() { awk -F, -v m="$1" -v k="$2" '$1==m && $3==k{printf "%.3f", $5}' "$out/tables/table1.csv"; }
  reach() { awk -F, -v c="$1" '$1==c{printf "%s/%s", $3, $2}' "$out/tables/generalisation_summary.csv"; }
  echo "| $name \`$params\` | $moop | $sf2 | $(med moop cpnc) / $(med moop ffnc) | $(med soop-f1 cpnc) / $(med soop-f1 ffnc) | $(med soop-f2 cpnc) / $(med soop-f2 ffnc) | $(reach cpnc-moop), $(reach cpnc-soop-f1), $(reach cpnc-soop-f2) / $(reach ffnc-moop), $(reach ffnc-soop-f1), $(reach ffnc-soop-f2) |"
done
