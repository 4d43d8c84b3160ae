#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run): installs what is missing (scripts/setup.sh),
# then builds two trees and runs every test through ctest:
#   build-asan/  AddressSanitizer and UndefinedBehaviorSanitizer: the core (at -O1), io and the
#                unit tests, which run there. The sanitizers watch the code the unit tests drive.
#   build-ci/    no sanitizers, -O1: the programs and the tests that start them (command line,
#                DDS processes on real Fast DDS, the replay page in a browser), the layer checks
#                and the package (install, find_package, the .deb in a clean Debian root, whose
#                first making on a machine is cached in /var/cache/corca-testroot). Under the sanitizers these processes took four times the CPU.
# Its tests run while build-asan compiles; "build (build-asan)" is the time both took together.
# Prints the time of each part.
# CORCA_SKIP_SANITIZE=1 runs every test on the Release build in build/ instead.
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

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
# Leaks of libraries corca links but does not own (fontconfig, under cairo) are not reported.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
jobs=$(nproc)
status=0

if [ "${CORCA_SKIP_SANITIZE:-0}" = "1" ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j "$jobs"
  part "build (build)"
  ctest --test-dir build --output-on-failure -j "$jobs" --timeout 300 || status=$?
  part "tests (build)"
else
  # build-ci first: its tests then run while build-asan compiles (niced), so that the DDS tests'
  # waits for processes and timeouts are spent compiling. The unit tests run last.
  # -O1 compiles about as fast as -O0 here and runs the processes several times faster.
  # The core's files share one precompiled header of standard headers in both trees
  # (CORCA_CORE_PCH): parsing them was most of their compile time.
  cmake -S . -B build-ci -G Ninja -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" \
    "-DCORCA_TESTS=cli;dds;browser;layers;deploy" -DCORCA_CORE_PCH=ON >/dev/null
  cmake --build build-ci -j "$jobs"
  part "build (build-ci: programs, tests)"
  # The build-ci tests in the background, their output and their own time kept for the end.
  (
    begin=$SECONDS
    rc=0
    ctest --test-dir build-ci --output-on-failure -j "$jobs" --timeout 300 >build-ci/ctest.log 2>&1 ||
      rc=$?
    echo $((SECONDS - begin)) >build-ci/ctest.seconds
    exit "$rc"
  ) &
  tests=$!
  # The core at -O1, where the unit tests spend their time; io and the tests unoptimised, where
  # the compile time goes; -g1 gives the sanitizers' reports file and line. The unit tests run as
  # 8 shards: a start of this binary costs about what an average unit test does.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 \
    -DCORCA_CORE_FLAGS=-O1 -DCORCA_SANITIZE=ON -DCORCA_TESTS=unit -DCORCA_UNIT_SHARDS=8 \
    -DCORCA_CORE_PCH=ON >/dev/null
  built=0
  nice cmake --build build-asan -j "$jobs" --target corca_unit_tests || built=$?
  part "build (build-asan: core, io, unit)"
  wait "$tests" || status=$?
  cat build-ci/ctest.log
  part "(then waiting for the build-ci tests)"
  printf 'test.sh: %-34s %4d s\n' "tests (build-ci, beside build-asan)" "$(cat build-ci/ctest.seconds)"
  if [ "$built" = 0 ]; then
    ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 300 || status=$?
  else
    status=$built
  fi
  part "tests (build-asan: unit)"
fi
printf 'test.sh: %-34s %4d s\n' "total" $((SECONDS - start))
exit "$status"
