#!/usr/bin/env bash
# A fleet across the hosts of a namespace testbed (testbed.sh; docs/deploy.md, "The namespace
# testbed"): the coordinator on host 0, the sim host on host 1, the agent processes dealt in turn
# to hosts 2 and up, each started with `ip netns exec` and the arguments `corca launch` gives its
# children. The bus is the profile a real network gets, deploy/fastdds-network.xml: UDP on every
# interface, which in a host is its eth0 (and lo), and multicast discovery, which the bridge
# floods to every host.
#
#   fleet.sh --testbed NAME --bin DIR --out DIR --agents N [--agents-per-process K]
#            [--clock lockstep|wall] [--speed F] [--domain D] [--wait-s S] [--lease-s S]
#            [--profile FILE]
#            -- ARGS...
#
# ARGS go to the coordinator (--map, --scen, --algo and the run's parameters); --agents is given
# to it too. The sim host writes OUT/result.json and OUT/run.rec, every process logs to
# OUT/<process>.log. Exits with the sim host's code, or 1 when a process failed or hung.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)

die() {
  echo "fleet: $*" >&2
  exit 2
}

testbed="" bin="" out="" agents="" per=1 clock=lockstep speed=1 domain=7 wait_s=60 lease_s=2
profile=$here/../fastdds-network.xml
while [ $# -gt 0 ]; do
  case "$1" in
  --testbed) testbed=$2 ;;
  --bin) bin=$2 ;;
  --out) out=$2 ;;
  --agents) agents=$2 ;;
  --agents-per-process) per=$2 ;;
  --clock) clock=$2 ;;
  --speed) speed=$2 ;;
  --domain) domain=$2 ;;
  --wait-s) wait_s=$2 ;;
  --lease-s) lease_s=$2 ;;
  --profile) profile=$2 ;;
  --)
    shift
    break
    ;;
  *) die "unknown option '$1'" ;;
  esac
  shift 2
done
[ -n "$testbed" ] && [ -n "$bin" ] && [ -n "$out" ] && [ -n "$agents" ] ||
  die "--testbed, --bin, --out and --agents are required"
mapfile -t hosts < <(ip netns list | awk -v p="$testbed-h" 'index($1, p) == 1 {print $1}' | sort -V)
((${#hosts[@]} >= 3)) || die "testbed '$testbed' has ${#hosts[@]} hosts; a fleet needs 3 or more"
mkdir -p "$out"

bus=(--domain "$domain" --transport profile --dds-profile "$profile" --wait-s "$wait_s"
  --lease-s "$lease_s")
wall=()
[ "$clock" = wall ] && wall=(--clock wall --speed "$speed")
pids=() names=()
start() { # HOST NAME PROGRAM ARGS...
  local host=$1 name=$2
  shift 2
  ip netns exec "$host" "$@" "${bus[@]}" >"$out/$name.out" 2>"$out/$name.log" &
  pids+=($!)
  names+=("$name@${host##*-}")
}
stop_all() {
  local p
  for p in "${pids[@]}"; do [ "$p" = 0 ] || kill -TERM "$p" 2>/dev/null || true; done
}
trap stop_all EXIT
trap 'exit 130' INT TERM

start "${hosts[0]}" coordinator "$bin/corca-coordinator" --agents "$agents" "$@"
start "${hosts[1]}" simhost "$bin/corca-simhost" --result "$out/result.json" \
  --record "$out/run.rec" "${wall[@]}"
agent_hosts=("${hosts[@]:2}")
for ((first = 0, k = 0; first < agents; first += per, k++)); do
  last=$((first + per - 1 < agents - 1 ? first + per - 1 : agents - 1))
  block=$first-$last
  ids=(--ids "$block")
  [ "$first" = "$last" ] && ids=(--id "$first")
  start "${agent_hosts[k % ${#agent_hosts[@]}]}" "agent-$block" "$bin/corca-agent" "${ids[@]}" \
    "${wall[@]}"
done

# The sim host ends the run; the agents leave once they have seen its last tick, the
# coordinator once every agent acknowledged the plan. A process that fails first ends the fleet.
status="" failed=""
while [ -z "$status" ]; do
  sleep 0.2
  for i in "${!pids[@]}"; do
    kill -0 "${pids[i]}" 2>/dev/null && continue
    code=0
    wait "${pids[i]}" || code=$?
    pids[i]=0
    if [ "$i" = 1 ]; then
      status=$code
    elif [ "$code" != 0 ]; then
      failed="${names[i]} failed: $(tail -n 1 "$out/${names[i]%@*}.log")"
      status=1
    fi
  done
done
for i in "${!pids[@]}"; do
  for _ in $(seq 1 50); do
    [ "${pids[i]}" = 0 ] || ! kill -0 "${pids[i]}" 2>/dev/null && break
    sleep 0.1
  done
  [ "${pids[i]}" = 0 ] && continue
  if kill -0 "${pids[i]}" 2>/dev/null; then
    failed=${failed:-"${names[i]} still running 5 s after the sim host ended"}
  elif ! wait "${pids[i]}"; then
    failed=${failed:-"${names[i]} failed: $(tail -n 1 "$out/${names[i]%@*}.log")"}
  fi
done
printf '%s\n' "${names[@]}" >"$out/placement.txt"
if [ -n "$failed" ]; then
  echo "fleet: $failed" >&2
  [ "$status" != 0 ] || status=1
fi
exit "$status"
