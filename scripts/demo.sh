#!/usr/bin/env bash
# The demo command: installs what is missing, builds the host preset and runs
# the project's main job. Extra arguments go to the demo program.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh host
cmake --preset host >/dev/null
cmake --build --preset host --target coop-kin
exec build/host/bin/coop-kin "$@"
