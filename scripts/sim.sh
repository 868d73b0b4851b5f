#!/usr/bin/env bash
# The main job: the paper's experiment in physics (host_sim/sim/README.md).
#
# Two Pandas in MuJoCo carry the rigid steel stud while a stick is taken to
# four positions around them (the paper's one-minute routine), once with and
# once without coordination. Live mode: the real coop-hub process over UDP
# on loopback with a fresh key, the virtual Hokuyo served over SCIP 2.0 to
# the hub's laser path, every robot's firmware node in the loop, real time.
# It prints the summary (internal force and moment, contacts, planner times)
# and where the run folder with the CSVs and the plots is.
#
# Installs what the host preset needs (scripts/deps/presets.txt) and builds
# coop-sim and coop-hub first.
# usage: scripts/sim.sh [coop-sim options]   (default: --live; e.g. --object tube,
#        --routine host_sim/sim/routines/short.json, --scalar float; --help lists them)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --preset host
cmake --preset host >/dev/null
cmake --build --preset host --target coop-sim coop-hub
args=("$@")
[ ${#args[@]} -gt 0 ] || args=(--live)
exec build/host/bin/coop-sim "${args[@]}"
