#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run): installs what is missing (scripts/setup.sh),
# builds the whole tree once with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-asan/, and runs every test through ctest on that build: the unit tests, the command line,
# DDS (real processes on real Fast DDS), the replay page in a browser and the layer checks. So
# the sanitizers watch the core, io, the CLI and the DDS processes alike, and the tree is
# compiled once. Prints the time of each part.
# CORCA_SKIP_SANITIZE=1 runs the same tests on the Release build in build/ instead.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
mark=$SECONDS
part() {
  printf 'test.sh: %-34s %4d s\n' "$1" $((SECONDS - mark))
  mark=$SECONDS
}

CORCA_SETUP_BUILD=0 bash scripts/setup.sh
part "set-up (packages)"

if [ "${CORCA_SKIP_SANITIZE:-0}" = "1" ]; then
  dir=build
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
else
  dir=build-asan
  # The core at -O1, where the tests spend their time; the layers above it unoptimised, where
  # the compile time goes; -g1 gives the sanitizers' reports file and line.
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 \
    -DCORCA_CORE_FLAGS=-O1 -DCORCA_SANITIZE=ON >/dev/null
fi
cmake --build "$dir" -j "$(nproc)"
part "build ($dir)"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
# Leaks of libraries corca links but does not own (fontconfig, under cairo) are not reported.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
status=0
ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 300 || status=$?
part "tests (ctest)"
printf 'test.sh: %-34s %4d s\n' "total" $((SECONDS - start))
exit "$status"
