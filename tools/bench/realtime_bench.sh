#!/usr/bin/env bash
# Issue 21's targets for wall-clock fleets (docs/realtime.md), resumable: every finished run is
# one line of a results file, and a run already there is not run again, so an interrupted
# benchmark goes on where it stopped.
#   tools/bench/realtime_bench.sh timing [BUILD] [RESULTS]     50 robots, one agent process each,
#       plus the world, 3 runs of 300 s at 1x: cycle start lag p99, deadline misses, CPU per robot
#   tools/bench/realtime_bench.sh behaviour [BUILD] [RESULTS]  10 agents per process at 1x and
#       x5 against lock-step on Gap (40 agents) and warehouse and random (50 agents), instances
#       1-5 (x5: 1-10): solved, contacts, corridor conflicts, flowtime ratio
# Knobs (for a shorter pass): CORCA_RT_ROBOTS (50), CORCA_RT_SECONDS (300), CORCA_RT_RUNS (3),
# CORCA_RT_INSTANCES (the instance numbers, e.g. "1 2"), CORCA_RT_SPEEDS ("1 5").
set -euo pipefail
cd "$(dirname "$0")/../.."
MODE=${1:?timing or behaviour}
BIN=$(realpath "${2:-build}/bin/corca")
OUT=${3:-docs/results/realtime-$MODE.tsv}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
DOMAIN=${CORCA_RT_DOMAIN:-60}

header() { [ -s "$OUT" ] || printf '%s\n' "$1" >"$OUT"; }
done_already() { grep -q "^$1	" "$OUT" 2>/dev/null; }

timing() {
  local robots=${CORCA_RT_ROBOTS:-50} seconds=${CORCA_RT_SECONDS:-300} runs=${CORCA_RT_RUNS:-3}
  header "key	robots	seconds	cycles	deadline_misses	miss_fraction	lag_p50_ms	lag_p99_ms	lag_max_ms	cpu_per_robot_pct	agent_rss_mb	contacts"
  for run in $(seq 1 "$runs"); do
    local key="warehouse-$robots-$seconds-run$run"
    done_already "$key" && continue
    local steps=$(python3 -c "print(int($seconds / 0.1))")
    "$BIN" launch --map data/maps/warehouse-20-40-10-2-1.map \
      --scen data/scens/warehouse-20-40-10-2-1-random-$run.scen --agents "$robots" --algo corca \
      --clock wall --max-steps "$steps" --domain "$DOMAIN" --json >"$TMP/r.json" 2>"$TMP/r.err" || true
    [ -s "$TMP/r.json" ] || { cat "$TMP/r.err" >&2; exit 1; }
    python3 - "$TMP/r.json" "$key" "$robots" "$seconds" >>"$OUT" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); key, robots, seconds = sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
rt = r.get("realtime", {})
cycles = int(rt.get("cycles", 0)); misses = int(rt.get("deadline_misses", 0))
wall = r.get("wall_s", seconds)
cpu = 100.0 * r.get("runtime_cpu_s", 0.0) / max(wall, 1e-9) / robots
print("\t".join(map(str, [key, robots, seconds, cycles, misses, f"{misses / max(cycles, 1):.5f}",
      rt.get("start_lag_p50_ms", 0), rt.get("start_lag_p99_ms", 0), rt.get("start_lag_max_ms", 0),
      f"{cpu:.2f}", r.get("agent_peak_rss_mb", 0), r.get("collisions_agent", 0)])))
PY
    tail -1 "$OUT"
  done
}

behaviour() {
  header "key	map	instance	agents	speed	lockstep_success	success	lockstep_flowtime	flowtime	contacts	corridor_conflicts	lag_p99_ms	misses"
  local speeds=${CORCA_RT_SPEEDS:-1 5}
  for speed in $speeds; do
    local instances=${CORCA_RT_INSTANCES:-$( [ "$speed" = 1 ] && echo "1 2 3 4 5" || echo "1 2 3 4 5 6 7 8 9 10")}
    for map in gap-64-64 warehouse-20-40-10-2-1 random-64-64-10; do
      for i in $instances; do
        local scen n
        if [ "$map" = gap-64-64 ]; then scen=data/scens/gap/gap-64-64-$i.scen; n=40
        else scen=data/scens/$map-random-$i.scen; n=50; fi
        local key="$map-$i-x$speed"
        done_already "$key" && continue
        "$BIN" run --map "data/maps/$map.map" --scen "$scen" --agents "$n" --algo corca --json \
          >"$TMP/l.json"
        "$BIN" launch --map "data/maps/$map.map" --scen "$scen" --agents "$n" --algo corca \
          --clock wall --speed "$speed" --agents-per-process 10 --domain "$DOMAIN" --json \
          >"$TMP/w.json" 2>"$TMP/w.err" || true
        [ -s "$TMP/w.json" ] || { cat "$TMP/w.err" >&2; exit 1; }
        python3 - "$TMP/l.json" "$TMP/w.json" "$key" "$map" "$i" "$n" "$speed" >>"$OUT" <<'PY'
import json, sys
l = json.load(open(sys.argv[1])); w = json.load(open(sys.argv[2]))
key, m, i, n, speed = sys.argv[3:8]
rt = w.get("realtime", {})
print("\t".join(map(str, [key, m, i, n, speed, l.get("success", False), w.get("success", False),
      l.get("flowtime", 0), w.get("flowtime", 0), w.get("collisions_agent", 0),
      w.get("corridor_conflicts", 0), rt.get("start_lag_p99_ms", 0), rt.get("deadline_misses", 0)])))
PY
        tail -1 "$OUT"
      done
    done
  done
  python3 - "$OUT" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
for speed in sorted({r["speed"] for r in rows}):
    for m in sorted({r["map"] for r in rows}):
        sel = [r for r in rows if r["speed"] == speed and r["map"] == m]
        both = [r for r in sel if r["lockstep_success"] == "True" and r["success"] == "True"]
        ls = sum(r["lockstep_success"] == "True" for r in sel); ws = sum(r["success"] == "True" for r in sel)
        ratio = (sum(float(r["flowtime"]) for r in both) / sum(float(r["lockstep_flowtime"]) for r in both)) if both else float("nan")
        contacts = sum(int(r["contacts"]) for r in sel); conflicts = sum(int(r["corridor_conflicts"]) for r in sel)
        print(f"x{speed} {m}: {len(sel)} runs, solved {ws} (lock-step {ls}), flowtime ratio {ratio:.3f}, contacts {contacts}, conflicts {conflicts}")
PY
}

"$MODE"
