#!/usr/bin/env bash
# The test command: installs what is missing, then configures, builds and runs
# every test of the default presets: host (Release), host-debug (ASan+UBSan),
# the Linux boards armhf and aarch64 (tests under qemu-user, and their Debian
# packages), and the bare-metal cortex-m7 and cortex-m4f images under
# qemu-system-arm, plus the cortex-m7 images built for the KUKA iiwa 14
# (cortex-m7-iiwa14: two images and their five model-dependent tests). CI's
# limit is 90 minutes; the whole run must stay under 45 on 2 cores (README,
# "Cross-compiling", has the measured times).
# Usage: scripts/test.sh [PRESET ...]   (e.g. scripts/test.sh host: one preset)
set -euo pipefail
cd "$(dirname "$0")/.."
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(host host-debug armhf aarch64 cortex-m7 cortex-m7-iiwa14 cortex-m4f)
# The package groups each preset needs: scripts/deps/presets.txt.
preset_args=()
for p in "${presets[@]}"; do preset_args+=(--preset "$p"); done
scripts/install-deps.sh "${preset_args[@]}"
for p in "${presets[@]}"; do
  echo "=== preset $p ==="
  cmake --workflow --preset "$p"
done
echo "=== all presets passed: ${presets[*]} ==="
