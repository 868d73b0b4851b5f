#!/usr/bin/env bash
# The two tools together on loopback, as a user runs them: coop-scip-sim with
# a scene file, coop-laser-watch against it; the stick must be reported where
# the scene puts it. Bounded: the emulator stops itself after 8 s.
set -euo pipefail
bin=$1
scene=$2
out=$(mktemp -d)
trap 'kill "$sim_pid" 2>/dev/null || true; rm -rf "$out"' EXIT
"$bin/coop-scip-sim" --listen 127.0.0.1:0 --scene "$scene" --duration 8 >"$out/sim.txt" &
sim_pid=$!
for _ in $(seq 100); do
  grep -q "serving SCIP 2.0 on" "$out/sim.txt" && break
  sleep 0.05
done
port=$(sed -n 's/.*serving SCIP 2.0 on 127.0.0.1:\([0-9]*\).*/\1/p' "$out/sim.txt")
[ -n "$port" ] || { echo "emulator did not start"; cat "$out/sim.txt"; exit 1; }
"$bin/coop-laser-watch" --sensor "tcp:127.0.0.1:$port" --paper-robots --duration 3 | tee "$out/watch.txt"
grep -q "sensor UTM-30LX: DMIN 23 DMAX 60000 ARES 1440 AMIN 0 AMAX 1080 AFRT 540 SCAN 2400" "$out/watch.txt"
# The scene's stick at (0.4, 0, 0.9): reported to the millimetre.
grep -Eq "obstacle [0-9]+ at \(0\.(39[0-9]|40[0-9]), 0\.000, 0\.(89[0-9]|90[0-9])\)" "$out/watch.txt"
echo "sim_watch_smoke: ok"
