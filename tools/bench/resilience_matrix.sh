#!/usr/bin/env bash
# The first slice of the resilience matrix (docs/resilience.md): docs/results/resilience.sweep
# once per fault cell, latency {0, 100, 200} ms x loss {0, 10%}, each into its own results file
# docs/results/resilience/lat<L>-loss<P>.jsonl. Resumable: corca sweep skips the runs a file
# already has. Usage: tools/bench/resilience_matrix.sh [CORCA_BINARY]
set -euo pipefail
cd "$(dirname "$0")/../.."
corca=${1:-build/bin/corca}
out=docs/results/resilience
mkdir -p "$out"
for cell in 0:0 200:10 100:0 0:10 100:10 200:0; do
  lat=${cell%%:*}
  loss=${cell##*:}
  spec=none
  if [[ $lat != 0 || $loss != 0 ]]; then spec="latency=${lat}ms,loss=${loss}%"; fi
  nice -n 10 "$corca" sweep --sweep docs/results/resilience.sweep --fault "$spec" \
    --out "$out/lat${lat}-loss${loss}.jsonl"
done
