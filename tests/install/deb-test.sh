#!/usr/bin/env bash
# `cpack -G DEB` of a build: the package's files (the command line, its plug-ins, the libraries, headers, CMake and
# pkg-config files, the Python package, the mazes and the docs, all under /usr) and its declared dependencies.
# Usage: deb-test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d /tmp/evonav-deb-XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "deb test: $*" >&2; exit 1; }
(cd "$work" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work" >/dev/null)
deb=$(ls "$work"/evonav_0.2.0_*.deb) || fail "no evonav_0.2.0_*.deb"
files=$(dpkg-deb -c "$deb" | awk '{print $6}')
for f in ./usr/bin/evonav ./usr/lib/libevonav_render.so ./usr/lib/libevonav_evolution.a \
         ./usr/lib/cmake/evonav/evonavConfig.cmake ./usr/lib/pkgconfig/evonav.pc \
         ./usr/lib/python3/dist-packages/evonav/__init__.py ./usr/include/evonav/engine/episode.hpp \
         ./usr/share/evonav/mazes/testing.json ./usr/share/doc/evonav/README.md; do
  grep -qx -- "$f" <<<"$files" || fail "the package lacks $f"
done
grep -q -- './usr/lib/python3/dist-packages/evonav/evonav\..*\.so' <<<"$files" || fail "the package lacks the module"
depends=$(dpkg-deb -f "$deb" Depends)
# What find_package(evonav) needs, and what the binaries link (found by dpkg-shlibdeps).
for d in libbox2d-dev libeigen3-dev nlohmann-json3-dev libfmt-dev libtbb-dev python3-numpy libosmesa6 libgif7 libtbb12; do
  grep -q "$d" <<<"$depends" || fail "Depends lacks $d: $depends"
done
[ "$(dpkg-deb -f "$deb" Version)" = "0.2.0" ] || fail "version $(dpkg-deb -f "$deb" Version)"
echo "deb test: ok ($(basename "$deb"), $(du -h "$deb" | cut -f1))"
