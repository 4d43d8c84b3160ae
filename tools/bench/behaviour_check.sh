#!/usr/bin/env bash
# The behaviour fingerprint of a build: every algorithm x the four shared maps x 10, 100 and 200
# agents, instance 1 (72 runs), each run's steps, flowtime, per-agent arrivals and run-record
# bytes, one line per run. A refactoring that claims "behaviour identical" compares this against
# the fingerprint of the commit before it:
#   tools/bench/behaviour_check.sh [BUILD_DIR] > now.tsv
#   diff docs/results/behaviour-1240226.tsv now.tsv
# Runs go two at a time (or CORCA_JOBS); the whole set takes some minutes on two cores.
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=$(realpath "${1:-build}/bin/corca")
JOBS=${CORCA_JOBS:-$(nproc)}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

cases() {
  for algo in orca orca-mapf corca corca-mapf lns-orca corca-nodrift; do
    for map in gap-64-64 random-64-64-10 room-32-32-4 warehouse-20-40-10-2-1; do
      if [ "$map" = gap-64-64 ]; then scen=data/scens/gap/gap-64-64-1.scen
      else scen=data/scens/$map-random-1.scen; fi
      for n in 10 100 200; do
        printf '%s %s %s %s\n' "$algo" "$map" "$scen" "$n"
      done
    done
  done
}

one() {  # algo map scen agents
  local out="$TMP/$1-$2-$4"
  "$BIN" run --map "data/maps/$2.map" --scen "$3" --agents "$4" --algo "$1" --json \
    --record "$out.rec" >"$out.json"
  python3 - "$1" "$2" "$4" "$out.json" "$out.rec" >"$out.line" <<'PY'
import hashlib, json, sys
algo, m, n, js, rec = sys.argv[1:6]
r = json.load(open(js))
arr = hashlib.sha256(json.dumps(r.get("arrivals"), sort_keys=True).encode()).hexdigest()[:16]
recsum = hashlib.sha256(open(rec, "rb").read()).hexdigest()[:16]
print(f"{algo}\t{m}\t{n}\t{r['steps']}\t{r['flowtime']!r}\t{r['stop_reason']}\t{arr}\t{recsum}")
PY
}
export -f one
export BIN TMP
cases | xargs -P "$JOBS" -L 1 bash -c 'one "$@"' _
printf 'algo\tmap\tagents\tsteps\tflowtime\tstop\tarrivals\trecord\n'
cases | while read -r algo map _ n; do cat "$TMP/$algo-$map-$n.line"; done
