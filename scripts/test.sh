#!/usr/bin/env bash
# The test command: installs what is missing, then configures, builds and runs
# every test of every preset (host Release, host with sanitizers, and the
# cross targets under emulation). Usage: scripts/test.sh [PRESET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
presets=("$@")
# The cross presets (aarch64 armhf cortex-m7 cortex-m4f) run when named:
# scripts/test.sh aarch64 cortex-m7. They are not in the default set yet (see
# the README's "Cross-compiling" section for their state).
[ ${#presets[@]} -gt 0 ] || presets=(host host-debug)
groups=(host laser net bench)
for p in "${presets[@]}"; do
  case "$p" in host | host-debug) ;; *) groups+=(cross) ;; esac
done
scripts/install-deps.sh "${groups[@]}"
for p in "${presets[@]}"; do
  echo "=== preset $p ==="
  cmake --workflow --preset "$p"
done
echo "=== all presets passed: ${presets[*]} ==="
