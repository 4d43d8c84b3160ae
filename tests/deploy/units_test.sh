#!/usr/bin/env bash
# `systemd-analyze verify` on the installed units (issue 23, "Tests CI runs"). This machine runs
# no systemd, but verify works offline on a root folder: the build installed into ROOT/usr (real
# programs at the paths ExecStart names), with this machine's own units beside it for the targets
# they need. Verify warns without failing, so any output fails the test; a unit broken on purpose
# must be caught, so that the check itself is known to work.
# usage: units_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$(realpath "$1")
work=$2
rm -rf "$work"
mkdir -p "$work"
root=$(realpath "$work")/root
fail() {
  echo "units_test: FAIL: $*" >&2
  exit 1
}
command -v systemd-analyze >/dev/null || fail "systemd-analyze is not installed (Debian systemd)"
[ -d /usr/lib/systemd/system ] || fail "no /usr/lib/systemd/system for the units' targets"

DESTDIR=$root cmake --install "$build" --prefix /usr >"$work/install.log" || fail "cmake --install failed"
units=$root/usr/lib/systemd/system
for unit in /usr/lib/systemd/system/*; do
  [ -e "$units/$(basename "$unit")" ] || cp -a "$unit" "$units/"
done

verify() { systemd-analyze verify --root="$root" "$@" 2>&1; }
out=$(verify corca-agent@7.service corca-simhost.service corca-coordinator.service) ||
  fail "systemd-analyze verify failed: $out"
[ -z "$out" ] || fail "systemd-analyze verify warned: $out"

sed 's/^ProtectSystem=strict$/ProtectSystem=everything/' "$units/corca-simhost.service" \
  >"$units/corca-broken.service"
out=$(verify corca-broken.service) || true
[ -n "$out" ] || fail "systemd-analyze verify did not notice a broken unit"
echo "units_test: 1 passed, 0 failed"
