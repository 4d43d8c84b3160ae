#!/usr/bin/env bash
# The main job: sets up (scripts/setup.sh), then moves 40 robots through the one-cell gap of the
# paper's Gap map with C-ORCA* and, for comparison, plain ORCA*; writes results, records,
# pictures and replay pages to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out/demo
for algo in corca orca; do
  ./build/bin/corca run --map data/maps/gap-64-64.map --scen data/scens/gap/gap-64-64-1.scen \
    --agents 40 --algo "$algo" --record "out/demo/gap-$algo.rec" --picture "out/demo/gap-$algo.png" \
    --result "out/demo/gap-$algo.json"
  ./build/bin/corca replay "out/demo/gap-$algo.rec" -o "out/demo/gap-$algo.html"
done
echo "results: out/demo/gap-{corca,orca}.json  pictures: out/demo/gap-{corca,orca}.png"
echo "any step of a run: ./build/bin/corca replay out/demo/gap-corca.rec --frame 1500 -o frame.png"
echo "watch the run: open out/demo/gap-corca.html in a browser (one file, works offline)"
