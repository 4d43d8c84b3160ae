#!/usr/bin/env bash
# The .deb in a clean Debian 12 (issue 23, "Tests CI runs"): installs corca_<version>_amd64.deb
# with `apt-get install ./corca_*.deb` into a fresh bookworm root made by debootstrap, then checks
# what the package promises there: the service user and state directory its maintainer script
# makes, the programs load (every shared library resolved), `corca run` solves a shipped map,
# `corca report` draws its result with the matplotlib the package depends on,
# `systemd-analyze verify` accepts the installed units, and the root booted as a container runs a
# small fleet as those units (systemd-nspawn), with the in-process result.
#
# usage: deb_test.sh DEB [CACHE]
# CACHE (default /var/cache/corca-testroot) keeps the debootstrapped root and the packages apt
# downloaded, so that a machine pays for them once: each run installs into an overlay of the
# cached root, thrown away afterwards, so every run starts from the same clean root. The mirror
# is the first one this machine's apt uses (CORCA_DEBIAN_MIRROR overrides it). Needs root,
# debootstrap, systemd-nspawn and overlayfs; fails (never skips) when one is missing.
set -euo pipefail
deb=$(realpath "$1")
cache=${2:-/var/cache/corca-testroot}
start=$SECONDS
say() { printf 'deb_test: %-44s %4d s\n' "$1" $((SECONDS - start)); }
fail() {
  echo "deb_test: FAIL: $*" >&2
  exit 1
}

[ "$(id -u)" = 0 ] || fail "needs root (debootstrap, mount, chroot)"
command -v debootstrap >/dev/null || fail "debootstrap is not installed (scripts/setup.sh)"
[ -f "$deb" ] || fail "no package $deb (cmake --build BUILD --target package)"

mirror=${CORCA_DEBIAN_MIRROR:-}
if [ -z "$mirror" ]; then
  mirror=$(sed -n 's/^URIs: *\([^ ]*\).*/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -1)
fi
if [ -z "$mirror" ]; then
  mirror=$(sed -n 's/^deb \(\[[^]]*\] \)\?\([^ ]*\) .*/\2/p' /etc/apt/sources.list 2>/dev/null | head -1)
fi
[ -n "$mirror" ] || fail "no Debian mirror in this machine's apt sources (set CORCA_DEBIAN_MIRROR)"

# The clean root, once per machine. systemd is in it, as on any Debian 12 computer: the package's
# maintainer script then makes the user through sysusers.d, and the units can be verified there.
# dpkg in it skips fsync and man-db's index: a root thrown away after each run needs neither.
root=$cache/bookworm
mkdir -p "$cache/archives/partial"
if [ ! -f "$root/.corca-root-ready" ]; then
  rm -rf "$root.new"
  debootstrap --variant=minbase --include=systemd bookworm "$root.new" "$mirror" \
    >"$cache/debootstrap.log" 2>&1 || fail "debootstrap failed: see $cache/debootstrap.log"
  echo force-unsafe-io >"$root.new/etc/dpkg/dpkg.cfg.d/corca-test"
  rm -f "$root.new/var/lib/man-db/auto-update"
  chroot "$root.new" apt-get update -qq >>"$cache/debootstrap.log" 2>&1 ||
    fail "apt-get update in the new root failed: see $cache/debootstrap.log"
  chroot "$root.new" apt-get clean
  touch "$root.new/.corca-root-ready"
  rm -rf "$root" "$cache"/deps-*
  mv "$root.new" "$root"
  say "made the clean root ($cache)"
fi

work=$(mktemp -d /tmp/corca-deb-test.XXXXXX)
merged=$work/merged
mkdir -p "$merged"
cleanup() {
  for m in "$merged/var/cache/apt/archives" "$merged/dev" "$merged/proc" "$merged"; do
    if mountpoint -q "$m"; then umount -l "$m"; fi
  done
  rm -rf "$work"
}
trap cleanup EXIT
# mount_root LOWER UPPER: the root at $merged, its changes in UPPER.
mount_root() {
  mkdir -p "$2" "$2.work"
  mount -t overlay overlay -o "lowerdir=$1,upperdir=$2,workdir=$2.work" "$merged"
  mount -t proc proc "$merged/proc"
  mount --bind /dev "$merged/dev"
  # Downloads are kept in the cache: a machine fetches each package once.
  mount --bind "$cache/archives" "$merged/var/cache/apt/archives"
}
unmount_root() {
  for m in "$merged/var/cache/apt/archives" "$merged/dev" "$merged/proc" "$merged"; do
    umount "$m"
  done
}
in_root() { chroot "$merged" env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 "$@"; }
apt_in_root() { in_root env DEBIAN_FRONTEND=noninteractive apt-get -y -qq --no-install-recommends "$@"; }

# The package's dependencies, installed once per machine and per Depends line into a layer over
# the clean root (unpacking Python, matplotlib and Fast DDS is most of an install's time): each
# run's apt-get install ./corca_*.deb then resolves them against the root and unpacks corca.
depends=$(dpkg-deb -f "$deb" Depends)
layer=$cache/deps-$(sha256sum <<<"$depends" | cut -c1-16)
if [ ! -f "$layer.ready" ]; then
  rm -rf "$layer" "$layer.work"
  mount_root "$root" "$layer"
  if ! apt_in_root satisfy "$depends" >"$cache/deps.log" 2>&1; then
    apt_in_root update >>"$cache/deps.log" 2>&1 || true
    apt_in_root satisfy "$depends" >>"$cache/deps.log" 2>&1 || {
      unmount_root
      fail "the package's dependencies do not install in Debian 12: see $cache/deps.log"
    }
  fi
  unmount_root
  rm -rf "$layer.work"
  touch "$layer.ready"
  say "installed the package's dependencies (cached)"
fi
mount_root "$layer:$root" "$work/upper"

cp "$deb" "$merged/tmp/"
name=$(basename "$deb")
if ! apt_in_root install "./tmp/$name" >"$work/install.log" 2>&1; then
  # The root's package lists may be older than the mirror: once more after an update.
  apt_in_root update >>"$work/install.log" 2>&1 || true
  apt_in_root install "./tmp/$name" >>"$work/install.log" 2>&1 || {
    cat "$work/install.log" >&2
    fail "apt-get install ./$name failed"
  }
fi
say "apt-get install ./$name"

# The maintainer script's user and state directory.
in_root getent passwd corca >/dev/null || fail "no user corca after the install"
owner=$(in_root stat -c %U:%G /var/lib/corca) || fail "no /var/lib/corca"
[ "$owner" = corca:corca ] || fail "/var/lib/corca belongs to $owner, not corca:corca"
[ -d "$merged/etc/corca" ] || fail "no /etc/corca"

# Every program finds its shared libraries in the clean root.
for program in corca corca-agent corca-simhost corca-coordinator; do
  in_root "$program" --help >/dev/null || fail "$program --help failed in the clean root"
done

# A run on a shipped map, and its report.
data=/usr/share/corca/data
in_root corca run --map $data/maps/random-64-64-10.map \
  --scen $data/scens/random-64-64-10-random-1.scen --agents 10 --algo corca --json \
  >"$work/run.json" || fail "corca run on a shipped map failed"
grep -q '"success": *true' "$work/run.json" || fail "corca run did not solve: $(cat "$work/run.json")"
cp "$work/run.json" "$merged/tmp/results.jsonl"
in_root corca report /tmp/results.jsonl -o /tmp/report >"$work/report.log" 2>&1 || {
  cat "$work/report.log" >&2
  fail "corca report failed in the clean root"
}
ls "$merged/tmp/report" | grep -q '\.svg$' || fail "corca report drew no figure"
say "corca run and corca report"

# The installed units, against the root's own systemd.
verify=$(in_root systemd-analyze verify corca-agent@7.service corca-simhost.service \
  corca-coordinator.service 2>&1) || fail "systemd-analyze verify failed: $verify"
[ -z "$verify" ] || fail "systemd-analyze verify warned: $verify"
say "systemd-analyze verify"

# The units run a fleet: the root boots as a container (systemd-nspawn) with a conf per service,
# and a coordinator, a sim host and two agents, each its own hardened unit as the user corca,
# solve the shipped room instance over DDS, the lock-step result equal to the in-process one.
command -v systemd-nspawn >/dev/null || fail "systemd-nspawn is not installed (Debian systemd-container)"
instance="--map $data/maps/room-32-32-4.map --scen $data/scens/room-32-32-4-random-1.scen --agents 2"
in_root corca run $instance --algo corca --json >"$work/inprocess.json" || fail "corca run failed"
cat >"$merged/etc/corca/coordinator.conf" <<CONF
domain: 9
wait_s: 60
map: "$data/maps/room-32-32-4.map"
scen: "$data/scens/room-32-32-4-random-1.scen"
agents: 2
algo: "corca"
CONF
printf 'domain: 9\nwait_s: 60\nresult: "result.json"\n' >"$merged/etc/corca/simhost.conf"
for id in 0 1; do
  printf 'domain: 9\nwait_s: 60\nsetup_cache: "/var/lib/corca/agent-%s.setup"\n' $id \
    >"$merged/etc/corca/agent-$id.conf"
done
systemctl --root="$merged" enable corca-agent@0.service corca-agent@1.service \
  corca-simhost.service corca-coordinator.service >/dev/null 2>&1 || fail "systemctl enable failed"
mkdir -p "$merged/var/log/journal"
for m in "$merged/var/cache/apt/archives" "$merged/dev" "$merged/proc"; do umount "$m"; done
systemd-nspawn -D "$merged" -b --register=no --keep-unit --console=read-only \
  >"$work/boot.log" 2>&1 &
nspawn=$!
result=$merged/var/lib/corca/result.json
for _ in $(seq 1 180); do
  [ -s "$result" ] && break
  sleep 0.5
done
sleep 1
kill -TERM "$nspawn" 2>/dev/null || true
wait "$nspawn" || true
journal=$(journalctl -D "$merged/var/log/journal" --no-pager -o cat -u 'corca-*' 2>&1 | tail -20)
[ -s "$result" ] || fail "the fleet of units wrote no result; its journal: $journal"
python3 - "$result" "$work/inprocess.json" <<'PY' || fail "the fleet's result; its journal: $journal"
import json, sys
fleet, local = (json.load(open(p)) for p in sys.argv[1:3])
assert fleet["success"] and fleet["runtime"] == "dds", fleet
for key in ("steps", "flowtime", "makespan"):
    assert fleet[key] == local[key], (key, fleet[key], local[key])
PY
say "a fleet of units under systemd"
echo "deb_test: 1 passed, 0 failed"
