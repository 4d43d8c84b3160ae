#!/usr/bin/env bash
# Whole runs compared: every instance below once in-process (corca run) and once over DDS
# (corca launch), printing steps, flowtime and whether every per-agent arrival matches.
#   tools/bench/dds_equivalence.sh [BUILD_DIR] [DOMAIN]
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${1:-build}/bin/corca
DOMAIN=${2:-70}
printf '| map | scen | agents | algo | faults | processes | steps | flowtime (s) | stop | DDS = in-process |
'
printf '|---|---|---|---|---|---|---|---|---|---|
'
compare() {  # map scen agents algo agents-per-process [run parameters...]
  local local_line dds_line
  local_line=$("$BIN" run --map "$1" --scen "$2" --agents "$3" --algo "$4" "${@:6}" --json)
  dds_line=$("$BIN" launch --map "$1" --scen "$2" --agents "$3" --algo "$4" "${@:6}" \
    --agents-per-process "$5" --domain "$DOMAIN" --wait-s 60 --json || true)
  python3 - "$1" "$2" "$3" "$4" "$local_line" "$dds_line" "${*:6}" <<'PY'
import json, os, sys
m, s, n, algo, a, b, extra = sys.argv[1:8]
# The fault spec has a column of its own; other run parameters are named with the algorithm.
words = extra.split()
shown = [w for i, w in enumerate(words)
         if w not in ("--fault", "--max-steps") and (i == 0 or words[i - 1] not in ("--fault", "--max-steps"))]
if shown:
    algo += " " + " ".join(shown)
a = json.loads(a)
try:
    b = json.loads(b)
except ValueError:
    b = {}
keys = ("steps", "flowtime", "arrivals", "stop_reason", "collisions_agent", "collisions_obstacle",
        "fault")
same = all(a.get(k) == b.get(k) for k in keys)
print(f"| {os.path.basename(m)} | {os.path.basename(s)} | {n} | {algo} | {a.get('fault', 'none')} | "
      f"{b.get('processes', '-')} | "
      f"{a['steps']} | {a['flowtime']:.1f} | {a['stop_reason']} | {'yes' if same else 'NO'} |")
PY
}
compare data/maps/gap-64-64.map data/scens/gap/gap-64-64-3.scen 10 orca 2
for algo in corca lns-orca corca-nodrift; do
  compare data/maps/gap-64-64.map data/scens/gap/gap-64-64-3.scen 20 "$algo" 4
done
for algo in orca corca lns-orca corca-nodrift; do
  compare data/maps/random-64-64-10.map data/scens/random-64-64-10-random-3.scen 30 "$algo" 5
done
compare data/maps/room-32-32-4.map data/scens/room-32-32-4-random-2.scen 10 corca 2
compare data/maps/warehouse-20-40-10-2-1.map data/scens/warehouse-20-40-10-2-1-random-2.scen 30 corca 5
# Neighbouring goals in one aisle reached in the wrong order: parked tokens, clearing out and
# the way back in (docs/corridor-tokens.md, "Goals inside corridors").
compare data/maps/warehouse-20-40-10-2-1.map data/scens/warehouse-20-40-10-2-1-random-5.scen 20 corca 4
compare data/maps/random-64-64-10.map data/scens/random-64-64-10-random-3.scen 30 orca-mapf 6
compare data/maps/gap-64-64.map data/scens/gap/gap-64-64-3.scen 20 corca-mapf 5
# The corridor handshake (--token-protocol handshake): its tokens in the bundles, the same run.
compare data/maps/gap-64-64.map data/scens/gap/gap-64-64-3.scen 20 corca 4 --token-protocol handshake
compare data/maps/warehouse-20-40-10-2-1.map data/scens/warehouse-20-40-10-2-1-random-5.scen 20 corca 4 --token-protocol handshake
# Under network faults in steps (docs/resilience.md): every family at 200 ms and 10% loss, and
# every kind of fault at once across blocks of agents. Such runs end by 4000 steps: ORCA* under
# delay can go on to the 30000-step limit.
faulty=(--max-steps 4000 --fault)
for algo in orca corca lns-orca corca-nodrift orca-mapf corca-mapf; do
  compare data/maps/gap-64-64.map data/scens/gap/gap-64-64-1.scen 12 "$algo" 3 "${faulty[@]}" \
    latency=200ms,loss=10%
done
compare data/maps/random-64-64-10.map data/scens/random-64-64-10-random-3.scen 30 corca 5 \
  "${faulty[@]}" latency=200ms,loss=10%
compare data/maps/warehouse-20-40-10-2-1.map data/scens/warehouse-20-40-10-2-1-random-2.scen 30 \
  corca 5 "${faulty[@]}" seed=4,latency=100ms,jitter=100ms,loss=5%,burst=2%/30%,dup=5%,reorder=10%/200ms,partition=20s-30s/0-14
