#!/usr/bin/env bash
# The test command: installs what is missing, then configures, builds and runs
# every test of the default presets: host (Release), host-debug (ASan+UBSan),
# and the bare-metal cortex-m7 and cortex-m4f images under qemu-system-arm.
# The Linux targets run on request (scripts/test.sh armhf aarch64): with them
# the run takes 25-27 minutes here, too close to CI's 30 (README, "Cross-compiling").
# Usage: scripts/test.sh [PRESET ...]   (e.g. scripts/test.sh host: one preset)
set -euo pipefail
cd "$(dirname "$0")/.."
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(host host-debug cortex-m7 cortex-m4f)
# The package groups each preset needs: scripts/deps/presets.txt.
preset_args=()
for p in "${presets[@]}"; do preset_args+=(--preset "$p"); done
scripts/install-deps.sh "${preset_args[@]}"
for p in "${presets[@]}"; do
  echo "=== preset $p ==="
  cmake --workflow --preset "$p"
done
echo "=== all presets passed: ${presets[*]} ==="
