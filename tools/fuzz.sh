#!/bin/bash
# Builds (once) and runs one libFuzzer target of tests/fuzz for a given time:
#   tools/fuzz.sh TARGET SECONDS      TARGET: map, scen, scenario, config, record
# The build is build-fuzz/ (clang-14, ASan + UBSan + libFuzzer); the seed corpus is the files of
# that format in tests/data and data/, copied to build-fuzz/corpus/TARGET, which keeps what the
# fuzzer finds between runs. A crash is written to build-fuzz/crashes/TARGET/ and ends the run
# with a non-zero exit: make it a case of tests/data/bad/cases.txt once fixed.
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: tools/fuzz.sh TARGET SECONDS (TARGET: map, scen, scenario, config, record)" >&2
  exit 2
fi
target=$1
seconds=$2
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-fuzz
case $target in
  map) seeds=("$root"/tests/data/bad/*.map "$root"/data/maps/room-32-32-4.map) ;;
  scen) seeds=("$root"/tests/data/bad/*.scen) ;;
  scenario) seeds=("$root"/tests/data/bad/*.scenario) ;;
  config) seeds=("$root"/tests/data/bad/*.txtpb "$root"/tests/data/*.txtpb) ;;
  record) seeds=("$root"/tests/data/bad/*.rec) ;;
  *)
    echo "tools/fuzz.sh: unknown target '$target' (map, scen, scenario, config, record)" >&2
    exit 2
    ;;
esac
if [ ! -f "$build/build.ninja" ]; then
  CXX=${CXX:-clang++-14} cmake -S "$root/tests/fuzz" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None
fi
cmake --build "$build" --target "fuzz_$target"
mkdir -p "$build/corpus/$target" "$build/crashes/$target"
cp -n "${seeds[@]}" "$build/corpus/$target/" 2>/dev/null || true
# -rss_limit_mb: a reader must never need more than this for an input of -max_len bytes.
"$build/fuzz_$target" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 \
  -artifact_prefix="$build/crashes/$target/" -print_final_stats=1 "$build/corpus/$target"
