#!/usr/bin/env bash
# Another DDS inside a wall-clock fleet (issue 21 item 5; docs/realtime.md): two robots swap
# places head on at 1x; robot 1's base is corca-cyclone-base on Cyclone DDS (Twist in, Odometry
# out, odometry starting at zero), robot 0's is the real-time world's, and both agents are Fast
# DDS processes. Passes when the run is solved without contact. Real processes on loopback.
# Usage: run_wall_fleet_cyclone.sh BIN_DIR SOURCE_DIR DOMAIN
set -euo pipefail
bin=$1
src=$2
domain=$3
dir=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$dir"
}
trap cleanup EXIT

export CYCLONEDDS_URI='<CycloneDDS><Domain Id="any"><General><Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>40</MaxAutoParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>'
instance=(--map "$src/data/maps/gap-64-64.map" --scen "$src/tests/data/two-robots.scenario" --agents 2)
bus=(--domain "$domain" --wait-s 60)

"$bin/corca-cyclone-base" --ns robot1 --domain "$domain" --seconds 120 >"$dir/base.out" 2>&1 &
pids+=($!)
"$bin/corca-coordinator" "${instance[@]}" --algo corca "${bus[@]}" >"$dir/coordinator.out" 2>&1 &
pids+=($!)
"$bin/corca-agent" --id 0 --clock wall "${bus[@]}" >"$dir/agent0.out" 2>&1 &
pids+=($!)
"$bin/corca-agent" --id 1 --clock wall --odom-origin start "${bus[@]}" >"$dir/agent1.out" 2>&1 &
pids+=($!)
status=0
"$bin/corca-simhost" --clock wall --external-bases 1 "${bus[@]}" --result "$dir/result.json" \
  >"$dir/simhost.out" 2>"$dir/simhost.err" || status=$?
if [ "$status" -ne 0 ] || [ ! -s "$dir/result.json" ]; then
  echo "the world failed ($status)"; cat "$dir"/*.out "$dir/simhost.err"; exit 1
fi
python3 - "$dir/result.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
rt = r.get("realtime", {})
print(f"solved {r['success']} after {r['steps']} cycles, arrived {r['arrived']}, "
      f"contacts {r['collisions_agent']} (episodes {rt.get('contacts', 0)}), "
      f"closest centres {rt.get('min_separation', 0):.3f} m")
ok = r["success"] and r["arrived"] == 2 and r["collisions_agent"] == 0 and rt.get("contacts", 0) == 0
sys.exit(0 if ok else 1)
PY
