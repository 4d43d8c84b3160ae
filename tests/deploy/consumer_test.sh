#!/usr/bin/env bash
# find_package(corca) from an install prefix (issue 23, item 1): installs the build into a
# scratch prefix, builds tests/deploy/consumer against it (no path into corca's tree or build),
# and runs its two programs: one links only the pure corca::map, the other corca::io and
# corca::dds (Protobuf, Fast DDS and spdlog found through the package's find_dependency).
# usage: consumer_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
work=$3
rm -rf "$work"
mkdir -p "$work"
work=$(realpath "$work")
fail() {
  echo "consumer_test: FAIL: $*" >&2
  exit 1
}

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" || fail "cmake --install failed"
# The installed package must not point back into the build or the source tree.
if grep -rlE "$build|$source" "$work/prefix/lib/cmake/corca"; then
  fail "the installed CMake package names the build or source tree"
fi
cmake -S "$source/tests/deploy/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log" 2>&1 || {
  cat "$work/configure.log"
  fail "the consumer project did not configure against the prefix"
}
cmake --build "$work/consumer" >"$work/build.log" 2>&1 || {
  cat "$work/build.log"
  fail "the consumer project did not build against the prefix"
}

core=$("$work/consumer/consumer_core")
[ "$core" = "3 2 5" ] || fail "consumer_core printed '$core', expected '3 2 5'"
map=$work/prefix/share/corca/data/maps/room-32-32-4.map
# The free cells of the installed map, counted here: '.' below its "map" line.
free=$(awk 'body { n += gsub(/\./, ".") } /^map$/ { body = 1 } END { print n }' "$map")
io=$("$work/consumer/consumer_io" "$map")
[ "$io" = "32 32 $free udp" ] || fail "consumer_io printed '$io', expected '32 32 $free udp'"
echo "consumer_test: 1 passed, 0 failed"
