#!/usr/bin/env bash
# Speed and memory of the DDS runtime (docs/dds-runtime.md, Measured): lock-step steps per second,
# CPU per step, launch to first step, and agent-process peak memory, for the shapes the targets
# name. Each line is one real `corca launch` on random-64-64-10. Usage:
#   tools/bench/dds_bench.sh [BUILD_DIR] [DOMAIN]
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${1:-build}/bin/corca
DOMAIN=${2:-60}
MAP=data/maps/random-64-64-10.map
SCEN=data/scens/random-64-64-10-random-1.scen

printf '%-8s %7s %10s %6s %10s %12s %13s %13s %13s\n' algo agents per-proc procs steps 'steps/s' 'CPU ms/step' 'first step s' 'agent RSS MB'
run() {  # algo agents agents-per-process max-steps
  local line
  line=$("$BIN" launch --map "$MAP" --scen "$SCEN" --agents "$2" --algo "$1" \
    --agents-per-process "$3" --max-steps "$4" --domain "$DOMAIN" --wait-s 60 --json)
  python3 - "$1" "$2" "$3" "$line" <<'PY'
import json, sys
algo, agents, per, line = sys.argv[1:5]
r = json.loads(line)
steps = r["steps"]
print(f"{algo:<8} {agents:>7} {per:>10} {r['processes']:>6} {steps:>10} "
      f"{1e3 / r['step_ms_mean'] if r['step_ms_mean'] else 0:>12.0f} "
      f"{1e3 * r['runtime_cpu_s'] / steps if steps else 0:>13.2f} "
      f"{r['startup_s']:>13.2f} {r['agent_peak_rss_mb']:>13.1f}")
PY
}
run orca 20 1 1000
run corca 20 1 1000
run orca 50 1 300
run orca 200 20 500
run corca 200 20 500
run orca 200 50 500
