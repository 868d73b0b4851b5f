#!/usr/bin/env bash
# Builds the Debian packages for one board from its preset: coop-hub,
# coop-robot and libcoop-dev into build/<preset>/packages/.
#   scripts/package.sh aarch64   # Raspberry Pi, 64-bit OS (arm64)
#   scripts/package.sh armhf     # Raspberry Pi 2/3, 32-bit OS (armhf)
#   scripts/package.sh host      # this PC (amd64)
# Installs what the preset needs (scripts/deps/presets.txt), configures and
# builds it (without running the tests: scripts/test.sh does), then runs cpack.
set -euo pipefail
cd "$(dirname "$0")/.."
case "${1:-}" in
  host | aarch64 | armhf) preset=$1 ;;
  -h | --help) sed -n '2,/^set -euo/p' "$0" | sed -e '$d' -e 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "package: expected one preset: host, aarch64 or armhf" >&2; exit 2 ;;
esac
scripts/install-deps.sh --preset "$preset"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
(cd "build/$preset" && cpack -G DEB -B packages)
ls -l "build/$preset"/packages/*.deb
