#!/usr/bin/env bash
# Network faults in the kernel for the hosts of a namespace testbed (issue 22, item 2, "In the
# kernel"; docs/deploy.md, "Faults in the kernel").
#
#   netfault.sh on NAME [--loss PCT] [--latency MS] [--jitter MS] [--seed S] [--domain D]
#                       [--hosts "I J ..."] [--bin DIR]
#   netfault.sh off NAME [--hosts "I J ..."]
#   netfault.sh check     what this kernel offers: netem, nft numgen, nft queue, xt NFQUEUE
#
# The faulted packets are agent-to-agent DDS data: UDP arriving on a host's eth0 from another of
# the hosts (default: 2 and up, where fleet.sh puts the agents), to an RTPS user-data unicast port
# of domain D (default 7, fleet.sh's): the odd ports from 7400 + 250 D + 11 (RTPS's port mapping,
# 7411 + 250 D + 2 participant). Discovery (even ports, multicast), the sim host's and the
# coordinator's traffic, and processes of one host (over lo) are left alone.
#
# On each host an nftables chain at the input hook, ahead of the filter chains, takes those
# packets: `numgen random mod 10000 < 100 PCT drop` drops them, and the rest are marked. With a
# latency, iptables-nft sends the marked ones to NFQUEUE queue 0, where corca-netfault-delay
# (tools/netfault), started in the host, holds each for the latency and lets it go. nft's own
# `queue` statement needs the kernel's CONFIG_NFT_QUEUE, which this one lacks; the xtables NFQUEUE
# target reaches the same queue through nft_compat. Where the kernel has netem it is reported by
# `check`, but not used: the queue works on both, and one path is the one tested.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mark=0xc0ca

die() {
  echo "netfault: $*" >&2
  exit 2
}

hosts_of() { ip netns list | awk -v p="$1-h" 'index($1, p) == 1 {print $1}' | sort -V; }

check() {
  local ns=netfault-check-$$
  ip netns add "$ns"
  trap 'ip netns delete "$ns"' RETURN
  ip -n "$ns" link set lo up
  local netem=no numgen=no nftqueue=no xtqueue=no
  ip netns exec "$ns" tc qdisc add dev lo root netem delay 1ms 2>/dev/null && netem=yes
  ip netns exec "$ns" nft -f - 2>/dev/null <<'NFT' && numgen=yes
table inet probe {
  chain c {
    type filter hook input priority 0; numgen random mod 100 < 1 drop
  }
}
NFT
  ip netns exec "$ns" nft add rule inet probe c queue num 7 bypass 2>/dev/null && nftqueue=yes
  ip netns exec "$ns" iptables-nft -A INPUT -m mark --mark $mark -j NFQUEUE --queue-num 7 \
    --queue-bypass 2>/dev/null && xtqueue=yes
  echo "netem qdisc: $netem"
  echo "nft numgen random (loss): $numgen"
  echo "nft queue statement: $nftqueue"
  echo "xtables NFQUEUE target via iptables-nft (latency): $xtqueue"
  [ "$numgen" = yes ] && [ "$xtqueue" = yes ]
}

cmd=${1:-}
[ "$cmd" = check ] && {
  check
  exit
}
[ $# -ge 2 ] || die "usage: netfault.sh on|off NAME [options] | netfault.sh check"
name=$2
shift 2
loss=0 latency=0 jitter=0 seed=1 domain=7 only="" bin=""
while [ $# -gt 0 ]; do
  case "$1" in
  --loss) loss=${2%\%} ;;
  --latency) latency=${2%ms} ;;
  --jitter) jitter=${2%ms} ;;
  --seed) seed=$2 ;;
  --domain) domain=$2 ;;
  --hosts) only=$2 ;;
  --bin) bin=$2 ;;
  *) die "unknown option '$1'" ;;
  esac
  shift 2
done
[[ $loss =~ ^[0-9]+([.][0-9]{1,2})?$ ]] && awk "BEGIN{exit !($loss <= 100)}" ||
  die "--loss '$loss': a percentage, 0 to 100, at most two decimals"
[[ $latency =~ ^[0-9]+([.][0-9]+)?$ ]] || die "--latency '$latency': milliseconds, 0 or more"
[[ $jitter =~ ^[0-9]+([.][0-9]+)?$ ]] || die "--jitter '$jitter': milliseconds, 0 or more"
[[ $domain =~ ^[0-9]+$ ]] && ((domain <= 232)) || die "--domain '$domain': 0 to 232"

mapfile -t all < <(hosts_of "$name")
((${#all[@]} > 0)) || die "no testbed '$name' (testbed.sh up $name N)"
faulted=()
if [ -n "$only" ]; then
  for i in $only; do faulted+=("$name-h$i"); done
else
  faulted=("${all[@]:2}")
fi
((${#faulted[@]} > 0)) || die "no hosts to fault on testbed '$name'"

off() {
  local host=$1 pidfile=/run/corca-netfault/$1.pid
  if [ -f "$pidfile" ]; then
    local pid
    pid=$(cat "$pidfile")
    kill -TERM "$pid" 2>/dev/null || true
    # Gone before the next delayer binds the same queue.
    for _ in $(seq 1 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    rm -f "$pidfile"
  fi
  ip netns exec "$host" nft delete table inet corca_netfault 2>/dev/null || true
  ip netns exec "$host" iptables-nft -D INPUT -m mark --mark $mark -j NFQUEUE --queue-num 0 \
    --queue-bypass 2>/dev/null || true
}

if [ "$cmd" = off ]; then
  for host in "${faulted[@]}"; do off "$host"; done
  exit 0
fi
[ "$cmd" = on ] || die "unknown command '$cmd' (on, off, check)"

addresses=()
for host in "${faulted[@]}"; do
  addresses+=("$(ip -n "$host" -4 -o addr show dev eth0 | awk '{split($4, a, "/"); print a[1]}')")
done
peers=$(IFS=,; echo "${addresses[*]}")
first=$((7400 + 250 * domain + 11))
last=$((7400 + 250 * domain + 249))
threshold=$(awk "BEGIN{printf \"%d\", $loss * 100 + 0.5}")
delay=${bin:-$here/../../build/bin}/corca-netfault-delay
delaying=no
if awk "BEGIN{exit !($latency > 0 || $jitter > 0)}"; then
  delaying=yes
  [ -x "$delay" ] || die "$delay: not built (cmake --build build --target corca-netfault-delay)"
fi
mkdir -p /run/corca-netfault
for host in "${faulted[@]}"; do
  off "$host"
  ip netns exec "$host" nft -f - <<NFT
table inet corca_netfault {
  chain input {
    type filter hook input priority filter - 10; policy accept;
    iifname "eth0" ip saddr { $peers } udp dport $first-$last udp dport & 1 == 1 jump fault
  }
  chain fault {
    numgen random mod 10000 < $threshold counter drop
    counter meta mark set $mark
  }
}
NFT
  if [ "$delaying" = yes ]; then
    ip netns exec "$host" "$delay" --queue 0 --latency-ms "$latency" --jitter-ms "$jitter" \
      --seed "$seed" >/dev/null 2>"/run/corca-netfault/$host.log" &
    echo $! >"/run/corca-netfault/$host.pid"
    # The queue is bound before a rule sends packets to it; should the delayer stop, the rule's
    # --queue-bypass lets them through rather than dropping them.
    for _ in $(seq 1 50); do
      grep -q holding "/run/corca-netfault/$host.log" && break
      kill -0 "$(cat "/run/corca-netfault/$host.pid")" 2>/dev/null || break
      sleep 0.1
    done
    grep -q holding "/run/corca-netfault/$host.log" ||
      die "$host: corca-netfault-delay did not start: $(cat "/run/corca-netfault/$host.log")"
    ip netns exec "$host" iptables-nft -A INPUT -m mark --mark $mark -j NFQUEUE --queue-num 0 \
      --queue-bypass
  fi
done
echo "netfault: ${#faulted[@]} hosts, loss $loss%, latency $latency ms +- $jitter ms" \
  "on UDP $first-$last (odd)"
