#!/usr/bin/env bash
# ctest's browser test: records a 200-agent run, writes its replay page with `corca replay`, asks
# `corca inspect` how many agents are parked at a chosen step, and has replay_test.mjs check the
# page in headless chromium against that. usage: run_replay_test.sh CORCA_BIN SOURCE_DIR WORK_DIR
set -euo pipefail
corca=$1 src=$2 work=$3
mkdir -p "$work"
if [ ! -d "$src/tests/browser/node_modules/puppeteer-core" ]; then
  echo "run_replay_test: puppeteer-core missing; run scripts/setup.sh (npm ci in tests/browser)" >&2
  exit 1
fi
"$corca" run --map "$src/data/maps/room-32-32-4.map" --scen "$src/data/scens/room-32-32-4-random-1.scen" \
  --agents 200 --algo corca --max-steps 3000 --record "$work/room200.rec" >/dev/null
"$corca" replay "$work/room200.rec" -o "$work/room200.html"
step=1500
arrived=$("$corca" inspect "$work/room200.rec" --frame "$step" | awk 'NR > 2 && $4 == "parked"' | wc -l)
node "$src/tests/browser/replay_test.mjs" --html "$work/room200.html" --step "$step" \
  --arrived "$arrived" --agents 200 --min-fps 30
