#!/usr/bin/env bash
# Hosts as network namespaces (issue 23, item 3; docs/deploy.md, "The namespace testbed").
#
#   testbed.sh up NAME N          N hosts NAME-h0 .. NAME-h<N-1>, joined by a bridge
#   testbed.sh down NAME          stops every process in them and removes them
#   testbed.sh exec NAME I CMD..  runs CMD on host I (ip netns exec)
#   testbed.sh addr NAME I        host I's address
#   testbed.sh with NAME N CMD..  up, CMD (with TESTBED=NAME), then down however CMD ends
#
# Each host is a namespace with a loopback and one interface, eth0, at 10.77.0.<I+1>/24, a veth
# whose other end is a port of the bridge br0 in a namespace of its own, NAME-br. The root
# namespace gets no interface, address or route, so nothing a testbed sends can leave it, and two
# testbeds never meet however their addresses repeat: a NAME unique to the run (a test puts its
# pid in it) is all that parallel runs need. Multicast (Fast DDS's discovery) is routed out of
# eth0 and flooded by the bridge, whose snooping is off: no IGMP querier runs here.
set -euo pipefail

die() {
  echo "testbed: $*" >&2
  exit 2
}

hosts_of() { ip netns list | awk -v p="$1-h" 'index($1, p) == 1 {print $1}'; }

addr_of() { echo "10.77.0.$(($2 + 1))"; }

down() {
  local name=$1 ns
  for ns in $(hosts_of "$name") "$name-br"; do
    ip netns list | awk '{print $1}' | grep -qx "$ns" || continue
    # The processes a run left in the namespace (ours: nothing else can enter it).
    local pids
    pids=$(ip netns pids "$ns" || true)
    if [ -n "$pids" ]; then
      kill -TERM $pids 2>/dev/null || true
      sleep 0.5
      pids=$(ip netns pids "$ns" 2>/dev/null || true)
      [ -z "$pids" ] || kill -KILL $pids 2>/dev/null || true
    fi
    # Another down of the same testbed (a cleanup beside this one) may have removed it first.
    ip netns delete "$ns" 2>/dev/null || [ ! -e "/run/netns/$ns" ]
    rm -f "/run/corca-netfault/$ns.pid" "/run/corca-netfault/$ns.log" # netfault.sh's delayer
  done
}

up() {
  local name=$1 n=$2 i
  [[ $name =~ ^[A-Za-z0-9_.-]{1,40}$ ]] || die "NAME '$name': letters, digits, '.', '_', '-' only"
  [[ $n =~ ^[0-9]+$ ]] && ((n >= 1 && n <= 200)) || die "N '$n': 1 to 200 hosts"
  [ -z "$(hosts_of "$name")" ] || die "testbed $name is up already (testbed.sh down $name)"
  ip netns add "$name-br"
  ip -n "$name-br" link set lo up
  ip -n "$name-br" link add br0 type bridge mcast_snooping 0
  ip -n "$name-br" link set br0 up
  for ((i = 0; i < n; i++)); do
    local host=$name-h$i
    ip netns add "$host"
    # Made in place in both namespaces: no name is ever taken in the root one.
    ip link add eth0 netns "$host" type veth peer name "h$i" netns "$name-br"
    ip -n "$name-br" link set "h$i" master br0 up
    ip -n "$host" link set lo up
    ip -n "$host" addr add "$(addr_of "$name" "$i")/24" dev eth0
    ip -n "$host" link set eth0 up
    ip -n "$host" route add 224.0.0.0/4 dev eth0
  done
}

cmd=${1:-}
shift || true
case "$cmd" in
up)
  [ $# = 2 ] || die "usage: testbed.sh up NAME N"
  up "$1" "$2" || {
    down "$1"
    die "could not make testbed $1"
  }
  for ((i = 0; i < $2; i++)); do echo "$1-h$i $(addr_of "$1" "$i")"; done
  ;;
down)
  [ $# = 1 ] || die "usage: testbed.sh down NAME"
  down "$1"
  ;;
exec)
  [ $# -ge 3 ] || die "usage: testbed.sh exec NAME I CMD..."
  ns=$1-h$2
  shift 2
  ip netns list | awk '{print $1}' | grep -qx "$ns" || die "no host $ns"
  exec ip netns exec "$ns" "$@"
  ;;
addr)
  [ $# = 2 ] || die "usage: testbed.sh addr NAME I"
  addr_of "$1" "$2"
  ;;
with)
  [ $# -ge 3 ] || die "usage: testbed.sh with NAME N CMD..."
  name=$1 n=$2
  shift 2
  trap 'down "$name"' EXIT
  trap 'exit 130' INT TERM
  up "$name" "$n"
  TESTBED=$name "$@"
  ;;
*)
  die "usage: testbed.sh up NAME N | down NAME | exec NAME I CMD... | addr NAME I" \
    "| with NAME N CMD..."
  ;;
esac
