#!/usr/bin/env bash
# Sets up (Debian packages + Release build of the command line and the renderer only) and runs the main job on the
# bundled mazes: the paper's study at the quick preset (about a minute on 2 cores), with tables, figures and report.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh build evonav evonav_render  # the command line and its renderer: no tests, no benchmarks
out=${EVONAV_DEMO_OUT:-demo/experiment}
build/tools/evonav experiment --preset quick --out "$out"
echo "demo: report in $out/report.md and $out/report.html (figures in $out/figures/, tables in $out/tables/)"
