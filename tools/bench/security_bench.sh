#!/usr/bin/env bash
# DDS-Security's overhead (docs/security.md, Measured): the same lock-step `corca launch` with and
# without `--security`, one agent per process, on random-64-64-10 (instance 1). Prints steps per
# second, CPU per step (sim host and agents, start-up included), time from launch to the first
# step, and the machine's load average before each run. Usage:
#   tools/bench/security_bench.sh [BUILD_DIR] [DOMAIN] [REPEATS] [FLEETS...]
# (defaults: build, 61, 2, fleets of 20 and 50 processes).
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${1:-build}/bin/corca
DOMAIN=${2:-61}
REPEATS=${3:-2}
shift $(($# < 3 ? $# : 3))
FLEETS=("${@:-20 50}")
read -r -a FLEETS <<<"${FLEETS[*]}"
MAP=data/maps/random-64-64-10.map
SCEN=data/scens/random-64-64-10-random-1.scen
KEYS=$(mktemp -d)
trap 'rm -rf "$KEYS"' EXIT

printf '%-9s %6s %6s %8s %13s %13s %7s\n' security procs steps 'steps/s' 'CPU ms/step' 'first step s' 'load'
run() {  # agents max-steps security-dir-or-empty
  local line load
  load=$(cut -d' ' -f1 /proc/loadavg)
  local security=()
  [[ -n "$3" ]] && security=(--security "$3")
  local code=0
  line=$("$BIN" launch --map "$MAP" --scen "$SCEN" --agents "$1" --algo orca \
    --max-steps "$2" --domain "$DOMAIN" --wait-s 120 --json "${security[@]}" 2>"$KEYS/err") ||
    code=$?
  if ((code != 0)); then  # a failed launch is a result too: its line says why
    printf '%-9s %6s failed (exit %d): %s\n' "${3:+on}" "$1" "$code" "$(tail -n 1 "$KEYS/err")"
    return
  fi
  python3 - "${3:+on}" "$load" "$line" <<'PY'
import json, sys
security, load, line = sys.argv[1:4]
r = json.loads(line)
steps = r["steps"]
print(f"{security or 'off':<9} {r['processes']:>6} {steps:>6} "
      f"{1e3 / r['step_ms_mean'] if r['step_ms_mean'] else 0:>8.0f} "
      f"{1e3 * r['runtime_cpu_s'] / steps if steps else 0:>13.2f} "
      f"{r['startup_s']:>13.2f} {load:>7}")
PY
}
for n in "${FLEETS[@]}"; do
  "$BIN" keys "$KEYS/$n" --agents "$n" >/dev/null
  steps=$((n >= 50 ? 300 : 1000))
  for _ in $(seq "$REPEATS"); do
    run "$n" "$steps" ""
    run "$n" "$steps" "$KEYS/$n"
  done
done
