#!/usr/bin/env bash
# The Debian package (issue 23, item 1): cpack makes corca_<version>_amd64.deb from the built
# tree (what `cmake --build BUILD --target package` runs), with the dependencies shlibdeps finds
# and those it cannot see, the maintainer script, and the files the package promises.
# usage: package_test.sh BUILD_DIR WORK_DIR VERSION
set -euo pipefail
build=$(realpath "$1")
work=$2
version=$3
rm -rf "$work"
mkdir -p "$work"
work=$(realpath "$work")
fail() {
  echo "package_test: FAIL: $*" >&2
  exit 1
}
cpack --config "$build/CPackConfig.cmake" -B "$work" >"$work/cpack.log" 2>&1 || {
  cat "$work/cpack.log"
  fail "cpack failed"
}
deb=$work/corca_${version}_amd64.deb
[ -f "$deb" ] || fail "no $deb (made: $(ls "$work"))"

depends=$(dpkg-deb -f "$deb" Depends)
for dep in python3-matplotlib libfastrtps2.9 libprotobuf libcairo2 libspdlog passwd; do
  grep -q "$dep" <<<"$depends" || fail "Depends lacks $dep: $depends"
done
dpkg-deb -I "$deb" postinst >/dev/null || fail "no postinst"

files=$(dpkg-deb -c "$deb" | awk '{print $6}')
for path in ./usr/bin/corca ./usr/bin/corca-agent ./usr/bin/corca-simhost ./usr/bin/corca-coordinator \
  ./usr/share/corca/report.py ./usr/share/corca/summarize.py \
  ./usr/share/corca/deploy/fastdds-network.xml ./usr/share/corca/conf/agent.conf \
  ./usr/lib/systemd/system/corca-agent@.service ./usr/lib/systemd/system/corca-simhost.service \
  ./usr/lib/systemd/system/corca-coordinator.service ./usr/lib/sysusers.d/corca.conf \
  ./usr/lib/tmpfiles.d/corca.conf ./usr/share/corca/data/maps/random-64-64-10.map \
  ./usr/share/doc/corca/deploy.md ./usr/lib/cmake/corca/corca-config.cmake \
  ./usr/include/corca/common/map/grid.h ./usr/include/corca/io/proto/plan.pb.h; do
  grep -qxF "$path" <<<"$files" || fail "the package lacks $path"
done
echo "package_test: 1 passed, 0 failed"
