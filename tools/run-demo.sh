#!/usr/bin/env bash
# Sets up (Debian packages + Release build) and runs the main job on the bundled mazes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh build
out=${EVONAV_DEMO_OUT:-demo}
mkdir -p "$out"
build/tools/evonav drive --maze mazes/training.json --start 0 --wheels 0.5,0.45 --out "$out/drive-training.csv"
echo "demo: output in $out/"
