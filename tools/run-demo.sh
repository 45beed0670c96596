#!/usr/bin/env bash
# Sets up (Debian packages + Release build) and runs the main job on the bundled mazes: the paper's study at the
# quick preset (about a minute on 2 cores), with tables, figures and report.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh build
out=${EVONAV_DEMO_OUT:-demo/experiment}
build/tools/evonav experiment --preset quick --out "$out"
echo "demo: report in $out/report.md (figures in $out/figures/, tables in $out/tables/)"
