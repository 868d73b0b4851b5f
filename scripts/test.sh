#!/usr/bin/env bash
# The test command: installs what is missing, then configures, builds and runs
# every test of every preset: host (Release), host-debug (ASan+UBSan), the
# bare-metal cortex-m7 and cortex-m4f images under qemu-system-arm, and the
# Linux targets armhf and aarch64 under qemu-user.
# Usage: scripts/test.sh [PRESET ...]   (e.g. scripts/test.sh host: one preset)
set -euo pipefail
cd "$(dirname "$0")/.."
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(host host-debug cortex-m7 cortex-m4f armhf aarch64)
groups=(host laser net bench)
for p in "${presets[@]}"; do
  case "$p" in
    host | host-debug) ;;
    cortex-m*) groups+=(baremetal) ;;
    *) groups+=(cross) ;;
  esac
done
scripts/install-deps.sh "${groups[@]}"
for p in "${presets[@]}"; do
  echo "=== preset $p ==="
  cmake --workflow --preset "$p"
done
echo "=== all presets passed: ${presets[*]} ==="
