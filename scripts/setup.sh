#!/usr/bin/env bash
# Installs what corca needs on Debian 12 when it is missing, then configures and builds Release
# into build/. Safe to run again: it installs nothing that is already there.
# CORCA_SETUP_BUILD=0 installs only (scripts/test.sh builds a tree of its own).
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libspdlog-dev libfmt-dev libprotobuf-dev protobuf-compiler libgtest-dev
  libcli11-dev libcairo2-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libssl-dev
  cyclonedds-dev cyclonedds-tools
  python3 python3-matplotlib
  chromium
  debootstrap systemd systemd-container
  iproute2 nftables iptables libnetfilter-queue-dev
)
# Node drives the browser test; a node from elsewhere (nodesource) already brings npm, and
# Debian's npm package would conflict with it, so these are only asked for when node is absent.
if ! command -v npm >/dev/null 2>&1; then PACKAGES+=(nodejs npm); fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# puppeteer-core for the browser test (tests/browser), exactly as locked; it drives the system
# chromium and downloads no browser of its own.
if [ ! -d tests/browser/node_modules/puppeteer-core ]; then
  (cd tests/browser && npm ci --no-audit --no-fund --loglevel=error)
fi

if [ "${CORCA_SETUP_BUILD:-1}" = "0" ]; then exit 0; fi
BUILD_DIR=${CORCA_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
