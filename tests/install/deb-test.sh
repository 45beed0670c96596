#!/usr/bin/env bash
# `cpack -G DEB` of a build: the packages, split as Debian splits a library (docs/embedding.md), each with its files
# under /usr and its declared dependencies. The command-line package pulls in no -dev package and no MPI runtime;
# the Python package names the interpreter version its module was built for.
# Usage: deb-test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d /tmp/evonav-deb-XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "deb test: $*" >&2; exit 1; }
(cd "$work" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work" >/dev/null)
pkg() { ls "$work"/"$1"_0.2.0_*.deb 2>/dev/null || fail "no $1_0.2.0_*.deb (made: $(cd "$work" && ls ./*.deb))"; }
has() {  # has DEB FILE...: the package holds every FILE
  local deb=$1 files
  shift
  files=$(dpkg-deb -c "$deb" | awk '{print $6}')
  for f in "$@"; do grep -qx -- "$f" <<<"$files" || fail "$(basename "$deb") lacks $f"; done
}
lacks() {  # lacks DEB PATTERN...: no file of the package matches a PATTERN
  local deb=$1 files
  shift
  files=$(dpkg-deb -c "$deb" | awk '{print $6}')
  for p in "$@"; do ! grep -q -- "$p" <<<"$files" || fail "$(basename "$deb") holds $p"; done
}
depends() { dpkg-deb -f "$1" Depends; }

run=$(pkg evonav)
has "$run" ./usr/bin/evonav ./usr/lib/libevonav_render.so ./usr/share/evonav/mazes/testing.json \
    ./usr/share/doc/evonav/README.md
lacks "$run" '\.a$' '/include/' 'libevonav_mpi' 'dist-packages'
d=$(depends "$run")
for x in libosmesa6 libgif7 libtbb12 libbox2d; do grep -q "$x" <<<"$d" || fail "evonav's Depends lacks $x: $d"; done
! grep -Eq -- '-dev|openmpi|libmpi' <<<"$d" || fail "evonav's Depends pulls in a -dev package or MPI: $d"

dev=$(pkg evonav-dev)
has "$dev" ./usr/lib/libevonav_evolution.a ./usr/lib/cmake/evonav/evonavConfig.cmake ./usr/lib/pkgconfig/evonav.pc \
    ./usr/include/evonav/engine/episode.hpp
d=$(depends "$dev")
for x in "evonav (= 0.2.0)" libbox2d-dev libeigen3-dev nlohmann-json3-dev libfmt-dev libtbb-dev; do
  grep -qF "$x" <<<"$d" || fail "evonav-dev's Depends lacks $x: $d"
done

if ls "$build"/python/evonav*.so >/dev/null 2>&1; then
  py=$(pkg python3-evonav)
  has "$py" ./usr/lib/python3/dist-packages/evonav/__init__.py
  mod=$(dpkg-deb -c "$py" | awk '{print $6}' | grep -o 'evonav\.cpython-[0-9]*-' | head -1)
  [ -n "$mod" ] || fail "python3-evonav lacks the module"
  abi=${mod#evonav.cpython-}; abi=${abi%-}           # 311
  want="python3 (>= ${abi:0:1}.${abi:1}~), python3 (<< ${abi:0:1}.$((${abi:1} + 1)))"
  d=$(depends "$py")
  grep -qF "$want" <<<"$d" || fail "python3-evonav's Depends does not name its ABI ($want): $d"
  grep -q python3-numpy <<<"$d" || fail "python3-evonav's Depends lacks python3-numpy: $d"
fi
if [ -f "$build/study/libevonav_mpi.so" ]; then
  mpi=$(pkg evonav-mpi)
  has "$mpi" ./usr/lib/libevonav_mpi.so
  grep -q libopenmpi <<<"$(depends "$mpi")" || fail "evonav-mpi's Depends lacks Open MPI: $(depends "$mpi")"
fi
for f in "$work"/*.deb; do
  [ "$(dpkg-deb -f "$f" Version)" = "0.2.0" ] || fail "$(basename "$f"): version $(dpkg-deb -f "$f" Version)"
done
echo "deb test: ok ($(cd "$work" && ls ./*.deb | xargs -n1 basename | tr '\n' ' '))"
