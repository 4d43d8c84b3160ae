#!/usr/bin/env bash
# Interoperation with another DDS (issue 21 item 5; docs/robot-interface.md "Another DDS"): a
# robot base on Cyclone DDS (corca-cyclone-base) and a corca RobotLink on Fast DDS
# (corca-ros-interop-check) on one DDS domain, real processes on loopback. Loopback has no
# multicast here, so Cyclone is told to use 127.0.0.1 and unicast peers.
# Usage: run_cyclone_interop.sh BASE_BIN CHECK_BIN DOMAIN
set -euo pipefail
base_bin=$1
check_bin=$2
domain=$3
ns=robot_interop

export CYCLONEDDS_URI='<CycloneDDS><Domain Id="any"><General><Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>40</MaxAutoParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>'

"$base_bin" --ns "$ns" --domain "$domain" --seconds 90 &
base_pid=$!
trap 'kill "$base_pid" 2>/dev/null || true; wait "$base_pid" 2>/dev/null || true' EXIT

status=0
"$check_bin" --ns "$ns" --domain "$domain" --odom-origin "3,-2,0.5" || status=$?
kill "$base_pid" 2>/dev/null || true
wait "$base_pid" 2>/dev/null || true
trap - EXIT
exit "$status"
