#!/usr/bin/env bash
# scripts/demo.sh as a user runs it, shortened: 8 s of the whole team on
# loopback (emulator, hub with the laser, two robots). Its print-out must show
# both robots coordinated and the stick as an obstacle, and no child process
# may outlive it - neither at the normal end nor when it is stopped early.
# usage: demo_smoke.sh BIN_DIR PLANNER
set -euo pipefail
bin=$1
planner=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

children_gone() {  # children_gone WORKDIR: every pid the demo started has exited
  [ -f "$1/pids" ] || { echo "demo_smoke: no pid list in $1"; return 1; }
  while read -r pid; do
    if kill -0 "$pid" 2>/dev/null; then echo "demo_smoke: child $pid still running"; return 1; fi
  done <"$1/pids"
}

"$root/scripts/demo.sh" --bin "$bin" --seconds 8 --planner "$planner" --keep | tee "$out/demo.txt"
work=$(sed -n 's/^demo: logs kept in \(.*\)$/\1/p' "$out/demo.txt")
[ -n "$work" ] || { echo "demo_smoke: no work folder reported"; exit 1; }
children_gone "$work"
# The scene has one stick; the arms move (the emulator renders them where the
# robots report them) and the hub's self-filter must keep them out of every
# agreement: no round with more than one obstacle, and the stick in some.
awk -F, '{ n = ($12 == "") ? 0 : split($12, a, ";"); if (n > 1) bad++; if (n == 1) one++ }
         END { printf "demo_smoke: %d rounds with the stick, %d with more\n", one, bad;
               exit (bad > 0 || one == 0) }' "$work/rounds.csv" ||
  { echo "demo_smoke: a robot's body became an obstacle (or the stick never did)"; exit 1; }
rm -rf "$work"
grep -Eq "robot 1 coordinated .* robot 2 coordinated" "$out/demo.txt" ||
  { echo "demo_smoke: the robots were never both coordinated"; exit 1; }
grep -Eq "^\[[0-9]+ s\] agreed object p=\(" "$out/demo.txt" ||
  { echo "demo_smoke: no agreed object pose"; exit 1; }
grep -Eq "obstacles: stick at x=0\.[0-9]+ z=0\.8[12]" "$out/demo.txt" ||
  { echo "demo_smoke: the stick (z = 0.82 m) never showed up as an obstacle"; exit 1; }
grep -Eq "disagreement before agreement: [0-9.]+ mm" "$out/demo.txt" ||
  { echo "demo_smoke: no disagreement figure"; exit 1; }
grep -q "run it against a real Hokuyo" "$out/demo.txt" ||
  { echo "demo_smoke: no closing hint for a real sensor"; exit 1; }

# Stopped early (SIGTERM, as systemd or a terminal closing would): it cleans up too.
"$root/scripts/demo.sh" --bin "$bin" --seconds 60 --planner "$planner" --keep >"$out/early.txt" 2>&1 &
demo=$!
for _ in $(seq 100); do
  grep -q "^\[2 s\]" "$out/early.txt" && break
  sleep 0.1
done
kill -TERM "$demo"
wait "$demo" || true
work=$(sed -n 's/^demo: logs kept in \(.*\)$/\1/p' "$out/early.txt")
[ -n "$work" ] || { echo "demo_smoke: the stopped demo did not clean up"; cat "$out/early.txt"; exit 1; }
children_gone "$work"
rm -rf "$work"
echo "demo_smoke: ok"
