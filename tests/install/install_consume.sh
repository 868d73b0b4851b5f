#!/usr/bin/env bash
# install.consume: cmake --install of this build into a temporary prefix
# holds what a user needs (headers, coop::planner, the CMake package, the
# programs, units, configuration, docs), and a project of the user's own
# (tests/install/consumer) finds it with find_package(coop REQUIRED) and
# builds; on the host it runs one LocalOptim and checks its status.
# usage: install_consume.sh BUILD_DIR SOURCE_DIR [TOOLCHAIN_FILE]
#   with a toolchain (bare metal): configure and build only.
set -euo pipefail
build=$1
src=$2
toolchain=${3:-}
work=$(mktemp -d /tmp/coop-install.XXXXXX)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"

failed=0
need() {
  for f in "$@"; do
    if [ -e "$prefix/$f" ]; then echo "ok: installed $f"; else echo "FAIL: $f not installed"; failed=1; fi
  done
}
need include/coop/kinematics.hpp include/coop/planner.hpp include/coop/wire.hpp \
  include/coop/node/robot_node.hpp lib/cmake/coop/coopConfig.cmake \
  lib/cmake/coop/coopConfigVersion.cmake lib/cmake/coop/coopTargets.cmake \
  share/doc/coop/README.md
if [ -z "$toolchain" ]; then
  need lib/libcoop_planner.a bin/coop-plan
  if [ -e "$build/bin/coop-hub" ]; then
    need bin/coop-hub bin/coop-keygen lib/systemd/system/coop-hub.service etc/coop/hub.conf \
      share/doc/coop-hub/README.md
    # The unit names this install's paths, not /usr/local.
    grep -qx "ExecStart=$prefix/bin/coop-hub --config $prefix/etc/coop/hub.conf" \
      "$prefix/lib/systemd/system/coop-hub.service" ||
      { echo "FAIL: coop-hub.service: $(grep ExecStart "$prefix/lib/systemd/system/coop-hub.service")"; failed=1; }
  fi
  [ -e "$build/bin/coop-robot" ] && need bin/coop-robot lib/systemd/system/coop-robot.service etc/coop/robot.env
fi
# Nothing from the source or build tree leaks into the package's paths.
if grep -rq -e "$src" -e "$build" "$prefix/lib/cmake/coop"; then
  echo "FAIL: the CMake package names the source or build folder:"
  grep -rl -e "$src" -e "$build" "$prefix/lib/cmake/coop"
  failed=1
fi

args=(-S "$src/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release
      -Dcoop_DIR="$prefix/lib/cmake/coop")
# A cross toolchain's find root hides the prefix from CMAKE_PREFIX_PATH: coop_DIR
# names the package folder directly (as the toolchains do for Eigen).
[ -n "$toolchain" ] && args+=(--toolchain "$toolchain")
cmake "${args[@]}" >"$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" >"$work/build.log" || { cat "$work/build.log"; exit 1; }
if [ -z "$toolchain" ]; then
  "$work/consumer/consumer" || { echo "FAIL: the consumer's LocalOptim (exit $?)"; failed=1; }
else
  echo "ok: the consumer builds with $(basename "$toolchain") (configure and build only)"
fi
[ "$failed" -eq 0 ] && echo "install and find_package(coop) OK"
exit $failed
