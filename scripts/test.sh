#!/usr/bin/env bash
# The test command: installs what is missing, then configures, builds and runs
# every test of every preset (host Release, host with sanitizers, and the
# cross targets under emulation). Usage: scripts/test.sh [PRESET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(host host-debug aarch64 armhf cortex-m7 cortex-m4f)
scripts/install-deps.sh
for p in "${presets[@]}"; do
  echo "=== preset $p ==="
  cmake --workflow --preset "$p"
done
echo "=== all presets passed: ${presets[*]} ==="
