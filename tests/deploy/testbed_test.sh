#!/usr/bin/env bash
# Hosts as network namespaces (issue 23 item 3, issue 22 item 2; docs/deploy.md, "The namespace
# testbed"). Each case makes its own testbed (deploy/testbed/testbed.sh), named after this
# process so that cases and parallel runs never meet, and removes it however the case ends.
#
#   testbed_test.sh lockstep BIN SRC WORK  three hosts: coordinator, sim host, agents; the
#       lock-step fleet's record equals `corca run`'s byte for byte, its result every outcome;
#       and a profile that keeps each host to its loopback keeps the hosts apart (the profile is
#       what carries the traffic, not a shared-memory path between namespaces)
#   testbed_test.sh wall BIN SRC WORK      four hosts, agents on two: a wall-clock fleet whose
#       corridor tokens cross hosts is solved, 0 contacts, 0 corridor conflicts, and again so
#       under the kernel's faults between the agent hosts
#   testbed_test.sh netfault BIN SRC WORK  the kernel's faults (netfault.sh) between two agent
#       hosts: a UDP probe on a DDS data port loses about the drop rate and is delayed by the
#       latency; a discovery port is untouched; off gives the clean network back; and a
#       lock-step fleet through loss and delay still gives corca run's record
# Needs root, iproute2, nftables and iptables (scripts/setup.sh). Fails, never skips.
set -euo pipefail
case=$1 bin=$2 src=$3 work=$4
tb=$src/deploy/testbed
name=ctb$$-$case
rm -rf "$work"
mkdir -p "$work"
fail() {
  echo "testbed_test $case: FAIL: $*" >&2
  for log in "$work"/*/*.log; do
    [ -f "$log" ] && echo "--- $log" >&2 && tail -n 5 "$log" >&2
  done
  exit 1
}
say() { echo "testbed_test $case: $*"; }
[ "$(id -u)" = 0 ] || fail "needs root (network namespaces)"
for tool in ip nft iptables-nft python3; do
  command -v "$tool" >/dev/null || fail "$tool is not installed (scripts/setup.sh)"
done
# A run killed outright (a timeout) cannot remove its testbed: those of dead runs go first.
for stale in $(ip netns list | sed -n 's/^\(ctb\([0-9]*\)-[a-z]*\)-.*/\1 \2/p' | sort -u | tr ' ' ':'); do
  kill -0 "${stale#*:}" 2>/dev/null || "$tb/testbed.sh" down "${stale%%:*}" || true
done
trap '"$tb/testbed.sh" down "$name"' EXIT
trap 'exit 130' INT TERM
# CI's machine is loaded (two cores, the suite beside): a 2 s lease has seen a starved process
# given up as lost at start-up there, which says nothing about the network under test.
lease=6

# The kernel's faults took packets of the fleet whose logs are in DIR: some dropped on each
# faulted host, some held (netfault.sh's nft counters).
acted() {
  local host counts
  for host in 2 3; do
    counts=$(ip netns exec "$name-h$host" nft list table inet corca_netfault |
      sed -n 's/.*counter packets \([0-9]*\) .*/\1/p' | tr '\n' ' ')
    read -r dropped passed <<<"$counts"
    ((dropped > 0 && passed > 0)) || fail "h$host: the faults took no packets of the fleet ($counts)"
    echo "$name-h$host: $dropped dropped, $passed passed on" >>"$1/faults.txt"
  done
}

# The keys of a result that measure the machine, not the run.
same_outcome() {
  python3 - "$1" "$2" <<'PY'
import json, sys
fleet, local = (json.load(open(p)) for p in sys.argv[1:3])
measured = {"runtime", "processes", "plan_s", "wall_s", "step_ms_mean", "step_ms_max",
            "step_cpu_ms_mean", "startup_s", "agent_peak_rss_mb", "runtime_cpu_s"}
assert (fleet["runtime"], local["runtime"]) == ("dds", "inprocess"), fleet["runtime"]
differ = [k for k in sorted((set(fleet) | set(local)) - measured)
          if fleet.get(k) != local.get(k)]
assert not differ, {k: (fleet.get(k), local.get(k)) for k in differ}
print(f"{fleet['steps']} steps, flowtime {fleet['flowtime']}, {fleet['processes']} processes")
PY
}

lockstep() {
  local instance=(--map "$src/data/maps/gap-64-64.map" --scen "$src/data/scens/gap/gap-64-64-1.scen"
    --algo corca)
  "$bin/corca" run "${instance[@]}" --agents 24 --record "$work/run.rec" --json >"$work/run.json" ||
    fail "corca run failed"
  "$tb/testbed.sh" up "$name" 3 >/dev/null
  local begin=$SECONDS
  "$tb/fleet.sh" --testbed "$name" --bin "$bin" --out "$work/fleet" --agents 24 \
    --agents-per-process 8 --lease-s "$lease" -- "${instance[@]}" ||
    fail "the fleet across 3 hosts failed"
  cmp "$work/run.rec" "$work/fleet/run.rec" || fail "the fleet's record differs from corca run's"
  local summary
  summary=$(same_outcome "$work/fleet/result.json" "$work/run.json") ||
    fail "the fleet's result differs from corca run's"
  say "3 hosts, the record and result of corca run ($summary; $((SECONDS - begin)) s)"
  grep -qx "coordinator@h0" "$work/fleet/placement.txt" &&
    grep -qx "simhost@h1" "$work/fleet/placement.txt" &&
    [ "$(grep -c '^agent-.*@h2$' "$work/fleet/placement.txt")" = 3 ] ||
    fail "placement: $(tr '\n' ' ' <"$work/fleet/placement.txt")"

  # Loopback only: every host can talk to itself and to no other, so the fleet must not meet.
  local only='<interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>'
  sed "s|<type>UDPv4</type>|<type>UDPv4</type>$only|" "$src/deploy/fastdds-network.xml" \
    >"$work/loopback.xml"
  grep -q interfaceWhiteList "$work/loopback.xml" || fail "could not write the loopback profile"
  if "$tb/fleet.sh" --testbed "$name" --bin "$bin" --out "$work/apart" --agents 24 \
    --agents-per-process 8 --wait-s 3 --profile "$work/loopback.xml" -- "${instance[@]}" \
    2>/dev/null; then
    fail "hosts restricted to their loopback still ran a fleet together"
  fi
  grep -q "no coordinator published a setup" "$work"/apart/simhost.log ||
    fail "the hosts kept apart failed otherwise: $(tail -n 1 "$work/apart/simhost.log")"
  say "a loopback-only profile keeps the hosts apart"
}

wall() {
  "$tb/testbed.sh" up "$name" 4 >/dev/null
  local begin=$SECONDS
  "$tb/fleet.sh" --testbed "$name" --bin "$bin" --out "$work/fleet" --agents 6 \
    --agents-per-process 3 --lease-s "$lease" --clock wall --speed 5 -- \
    --map "$src/data/maps/gap-64-64.map" --scen "$src/tests/data/gap-crossing.scenario" \
    --algo corca || fail "the wall-clock fleet failed"
  python3 - "$work/fleet/result.json" <<'PY' || fail "the wall-clock fleet's result"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["success"] and r["arrived"] == 6 and r["processes"] == 2, r
assert r["collisions_agent"] == 0 and r["collisions_obstacle"] == 0, r
assert r["corridor_conflicts"] == 0, r
t = r["realtime"]
assert t["contacts"] == 0 and t["min_separation"] > 0.6, t
print(f"solved in {r['steps']} steps, closest centres {t['min_separation']:.3f} m")
PY
  grep -qx "agent-0-2@h2" "$work/fleet/placement.txt" &&
    grep -qx "agent-3-5@h3" "$work/fleet/placement.txt" || fail "the agents are not on two hosts"
  say "wall clock across 4 hosts: solved, 0 contacts ($((SECONDS - begin)) s)"

  # The same fleet with the kernel's faults between the agent hosts: 10% loss, and 20 ms +- 6 ms
  # of real time, which at 5x is 100 ms +- 30 ms of the run's (issue 22's wall-clock target).
  "$tb/netfault.sh" on "$name" --loss 10 --latency 20 --jitter 6 --bin "$bin" >/dev/null
  begin=$SECONDS
  "$tb/fleet.sh" --testbed "$name" --bin "$bin" --out "$work/faults" --agents 6 \
    --agents-per-process 3 --lease-s "$lease" --clock wall --speed 5 -- \
    --map "$src/data/maps/gap-64-64.map" --scen "$src/tests/data/gap-crossing.scenario" \
    --algo corca || fail "the wall-clock fleet under kernel faults failed"
  acted "$work/faults"
  python3 - "$work/faults/result.json" <<'PY' || fail "the wall-clock fleet's result under faults"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["success"] and r["arrived"] == 6, r
assert r["collisions_agent"] == 0 and r["collisions_obstacle"] == 0, r
assert r["corridor_conflicts"] == 0, r
t = r["realtime"]
assert t["contacts"] == 0, t
# The bundles between processes, which here cross hosts, are a cycle (100 ms) plus the 70-130 ms
# of the run's that the kernel held them old, whatever the load adds; without faults the oldest
# state a decision used was one cycle old (p99 101 ms).
assert t["state_age_p99_ms"] >= 150, t
print(f"solved in {r['steps']} steps, neighbour states {t['state_age_p99_ms']:.0f} ms old (p99)")
PY
  say "the same under 10% loss and 20 ms +- 6 ms in the kernel (100 ms +- 30 ms at 5x):" \
    "solved, 0 contacts, states $(python3 -c 'import json, sys
print(json.load(open(sys.argv[1]))["realtime"]["state_age_p99_ms"])' "$work/faults/result.json") ms old (p99)" \
    "($((SECONDS - begin)) s)"
}

netfault() {
  "$src/deploy/testbed/netfault.sh" check >"$work/check.txt" || fail "$(cat "$work/check.txt")"
  say "kernel: $(tr '\n' ';' <"$work/check.txt")"
  "$tb/testbed.sh" up "$name" 4 >/dev/null
  local to
  to=$("$tb/testbed.sh" addr "$name" 3)
  # 9161: a user-data port of domain 7 (odd, in 9161-9399); 9160 a discovery one (even). The
  # echoes outlive any case (down stops them).
  "$tb/testbed.sh" exec "$name" 3 python3 "$tb/udp_probe.py" echo 9161 600 &
  "$tb/testbed.sh" exec "$name" 3 python3 "$tb/udp_probe.py" echo 9160 600 &
  sleep 0.5
  probe() { "$tb/testbed.sh" exec "$name" 2 python3 "$tb/udp_probe.py" ping "$to" "$1" "$2" 0.005; }
  expect() { # LABEL JSON PYTHON-CONDITION
    python3 -c "import json, sys; p = json.loads(sys.argv[1]); assert $3, p" "$2" ||
      fail "$1: $2"
    say "$1: $2"
  }
  # Round trips are judged by the fastest of them: a loaded machine delays many, but a packet
  # held for the latency can never come back sooner.
  expect "clean" "$(probe 9161 100)" 'p["loss"] == 0 and p["rtt_ms_min"] < 20'
  "$tb/netfault.sh" on "$name" --loss 20 --bin "$bin" >/dev/null
  # 400 datagrams at 20% loss (one way: the replies go to the probe's own port): 80 lost
  # expected, a standard deviation of 8; 48-112 is four of them either side.
  expect "loss 20%" "$(probe 9161 400)" '0.12 <= p["loss"] <= 0.28'
  expect "loss 20%, discovery port" "$(probe 9160 100)" 'p["loss"] == 0'
  "$tb/netfault.sh" on "$name" --latency 50 --bin "$bin" >/dev/null
  expect "latency 50 ms" "$(probe 9161 100)" \
    'p["loss"] == 0 and p["rtt_ms_min"] >= 50'
  "$tb/netfault.sh" off "$name"
  expect "off" "$(probe 9161 100)" 'p["loss"] == 0 and p["rtt_ms_min"] < 20'

  # A lock-step fleet, agents on hosts 2 and 3, through 10% loss and 5 ms: reliable topics turn
  # loss into delay and lock-step waits for it, so the run is corca run's, byte for byte.
  local instance=(--map "$src/data/maps/random-64-64-10.map"
    --scen "$src/data/scens/random-64-64-10-random-1.scen" --algo corca)
  "$bin/corca" run "${instance[@]}" --agents 12 --record "$work/run.rec" --json >"$work/run.json" ||
    fail "corca run failed"
  "$tb/netfault.sh" on "$name" --loss 10 --latency 5 --bin "$bin" >/dev/null
  local begin=$SECONDS
  "$tb/fleet.sh" --testbed "$name" --bin "$bin" --out "$work/fleet" --agents 12 \
    --agents-per-process 3 --lease-s "$lease" -- "${instance[@]}" ||
    fail "the lock-step fleet under kernel faults failed"
  acted "$work/fleet"
  cmp "$work/run.rec" "$work/fleet/run.rec" || fail "under kernel faults the record differs"
  same_outcome "$work/fleet/result.json" "$work/run.json" >/dev/null ||
    fail "under kernel faults the result differs"
  say "lock-step under 10% loss and 5 ms in the kernel: corca run's record" \
    "($((SECONDS - begin)) s; $(tr '\n' ';' <"$work/fleet/faults.txt"))"
}

case "$case" in
lockstep | wall | netfault) "$case" ;;
*) fail "unknown case '$case' (lockstep, wall, netfault)" ;;
esac
echo "testbed_test $case: 1 passed, 0 failed"
