#!/usr/bin/env bash
# The installed evonav as another project sees it: `cmake --install` into a fresh prefix, then
#  - the files where they belong, and no path of the source or build tree inside the installed programs;
#  - the installed command line from another folder: its version, its bundled mazes and its renderer plug-in;
#  - examples/cpp-consumer built with find_package(evonav) and with pkg-config, its episode equal to `evonav drive`;
#  - examples/pagmo (pagmo2's nsga2 and moead on evonav's problem) built against it, on a tiny budget;
#  - `import evonav` from the installed Python package.
# Usage: install-test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
work=$(mktemp -d /tmp/evonav-install-XXXXXX)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "install test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/evonav lib/libevonav_render.so lib/libevonav_io.a lib/libevonav_study.a \
         lib/cmake/evonav/evonavConfig.cmake lib/cmake/evonav/evonavConfigVersion.cmake \
         lib/cmake/evonav/evonavTargets.cmake lib/pkgconfig/evonav.pc \
         lib/python3/dist-packages/evonav/__init__.py include/evonav/engine/episode.hpp \
         include/evonav/evolution/evaluate.hpp include/evonav/trials/trials.hpp \
         share/evonav/mazes/training.json share/evonav/mazes/testing.json share/doc/evonav/README.md \
         share/doc/evonav/LICENSE share/doc/evonav/embedding.md; do
  [ -e "$prefix/$f" ] || fail "missing $f"
done
ls "$prefix"/lib/python3/dist-packages/evonav/evonav.*.so >/dev/null || fail "missing the Python module"
for f in "$prefix/bin/evonav" "$prefix/lib/libevonav_render.so"; do
  if grep -a -q -e "$src" -e "$build" "$f"; then fail "$f holds a path of the source or build tree"; fi
done
# No public header includes Box2D or oneTBB; the full JSON header only the JSON reader, the file formats and a study
# plan (which holds its JSON override).
if grep -r -l -E '#include <(box2d/|tbb/)' "$prefix/include/evonav"; then fail "a public header includes Box2D or TBB"; fi
if grep -r -l '#include <nlohmann/json.hpp>' "$prefix/include/evonav" |
   grep -v -E '(io/json_fields|_file|study/study)\.hpp$'; then
  fail "a public header includes the full JSON header"
fi

cd "$work"
ev=$prefix/bin/evonav
[ "$("$ev" --version)" = "evonav 0.2.0" ] || fail "version: $("$ev" --version)"
"$ev" maze render "$prefix/share/evonav/mazes/testing.json" --out maze.png 2>/dev/null
[ -s maze.png ] || fail "the installed renderer drew nothing"
"$ev" experiment --preset tiny --no-figures --quiet --out exp
grep -q "$prefix/share/evonav/mazes/training.json" exp/report.md || fail "the experiment did not take the bundled mazes"

cmake -S "$src/examples/cpp-consumer" -B consumer -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build consumer -j2 >/dev/null
g++ -O2 -ffp-contract=off "$src/examples/cpp-consumer/main.cpp" -o consumer-pc \
    $(PKG_CONFIG_PATH=$prefix/lib/pkgconfig pkg-config --cflags --libs --static evonav)
maze=$prefix/share/evonav/mazes/training.json
for wheels in "0.5 0.3" "0.2 0.2" "-0.1 0.4"; do
  set -- $wheels
  expect=$("$ev" drive --maze "$maze" --start 0 --wheels "$1,$2" --steps 200 | tail -1 | sed 's/ touched=.*//')
  for c in consumer/consumer ./consumer-pc; do
    got=$("$c" "$maze" "$1" "$2" 200 | head -1)
    [ "$got" = "$expect" ] || fail "$c $wheels: '$got', evonav drive: '$expect'"
  done
done

# pagmo2 as an outside client (Debian's libpagmo-dev, which tools/setup.sh installs for the tests): its nsga2 and
# moead and evonav's own NSGA-II (both ways) on a tiny budget, each final front with a positive hypervolume.
cmake -S "$src/examples/pagmo" -B pagmo -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build pagmo -j2 >/dev/null
pagmo/pagmo-evonav "$maze" --population 16 --generations 52 --seeds 1 > pagmo.csv
[ "$(wc -l < pagmo.csv)" = 5 ] || fail "pagmo example: $(cat pagmo.csv)"
awk -F, 'NR > 1 && !($3 > 0 && $4 == 16 + 52 * 16) { bad = 1 } END { exit bad }' pagmo.csv ||
  fail "pagmo example: a front without hypervolume, or another budget: $(cat pagmo.csv)"

PYTHONPATH=$prefix/lib/python3/dist-packages /usr/bin/python3 - "$maze" <<'PY'
import sys
import evonav
assert evonav.__version__ == "0.2.0", evonav.__version__
assert evonav.__file__.endswith("dist-packages/evonav/__init__.py"), evonav.__file__
m = evonav.Maze.load(sys.argv[1])
assert len(m.targets) == 13, m.targets
PY
echo "install test: ok ($prefix)"
