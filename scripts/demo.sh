#!/usr/bin/env bash
# The main job: sets up (scripts/setup.sh), then moves 40 robots through the one-cell gap of the
# paper's Gap map with C-ORCA* over DDS: 10 corca-agent processes of 4 robots each, a coordinator
# and a sim host on Fast DDS (UDP on 127.0.0.1, domain 42). --agents-per-process 1 gives every
# robot its own process (about four times slower on two cores: the robots at the gap all hear
# each other). For comparison it runs plain ORCA* and C-ORCA* again
# in-process; the C-ORCA* results must match the DDS run exactly. Then the same robots on the
# wall clock (docs/realtime.md). Writes results, records, pictures and replay pages to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out/demo
INSTANCE=(--map data/maps/gap-64-64.map --scen data/scens/gap/gap-64-64-1.scen --agents 40)

echo "== C-ORCA* over DDS: 40 robots in 10 agent processes"
./build/bin/corca launch "${INSTANCE[@]}" --algo corca --domain 42 --agents-per-process 4 \
  --record out/demo/gap-corca.rec --picture out/demo/gap-corca.png --result out/demo/gap-corca.json
./build/bin/corca replay out/demo/gap-corca.rec -o out/demo/gap-corca.html

echo "== plain ORCA*, in-process, for comparison"
./build/bin/corca run "${INSTANCE[@]}" --algo orca --record out/demo/gap-orca.rec \
  --picture out/demo/gap-orca.png --result out/demo/gap-orca.json
./build/bin/corca replay out/demo/gap-orca.rec -o out/demo/gap-orca.html

./build/bin/corca run "${INSTANCE[@]}" --algo corca --result out/demo/gap-corca-inprocess.json >/dev/null
python3 - <<'PY'
import json
dds = json.load(open("out/demo/gap-corca.json"))
local = json.load(open("out/demo/gap-corca-inprocess.json"))
same = all(dds[k] == local[k] for k in ("steps", "flowtime", "arrivals", "collisions_agent"))
print("== the DDS run and the in-process run of C-ORCA* agree:", "yes" if same else "NO")
PY

# Five times faster than real time, every agent process cycles at 50 Hz: 40 such processes are
# more than two cores carry, so the demo hosts 4 robots per process. At --speed 1,
# --agents-per-process 1 gives each robot its own process (docs/realtime.md has the CPU cost).
echo "== C-ORCA* on the wall clock: 40 robots in 10 agent processes, each on its own loop against"
echo "   a real-time world (bases over ROS 2 topics, 20 ms actuation delay, pose noise), 5x real time"
./build/bin/corca launch "${INSTANCE[@]}" --algo corca --domain 43 --clock wall --speed 5 \
  --agents-per-process 4 --record out/demo/gap-wall.rec --picture out/demo/gap-wall.png \
  --result out/demo/gap-wall.json

echo "results: out/demo/gap-{corca,orca,wall}.json  pictures: out/demo/gap-{corca,orca,wall}.png"
echo "any step of a run: ./build/bin/corca replay out/demo/gap-corca.rec --frame 1500 -o frame.png"
echo "watch the DDS run: open out/demo/gap-corca.html in a browser (one file, works offline)"
