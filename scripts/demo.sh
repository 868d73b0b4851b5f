#!/usr/bin/env bash
# The demo (the project's main job): the whole team on loopback.
#
#   coop-scip-sim  a Hokuyo UTM-30LX emulator: the paper's two Pandas holding
#                  the object, and a stick that moves past it
#   coop-hub       averages the robots' proposals, reads the laser, puts the
#                  tracked stick into every agreement
#   coop-robot x2  the paper's set-up: robot 1 at the origin, robot 2 at
#                  (0.956, 0, 0) facing it, the object between the TCPs at the
#                  ready pose; each runs LocalOptim / GroupOptim every cycle
#
# Once a second it prints the agreed object pose, the obstacles the hub sees,
# each robot's state and the robots' disagreement before agreement, and stops
# by itself after --seconds (60). Installs what is missing and builds the
# host preset first, unless --bin DIR names ready binaries (ctest does).
#
# usage: scripts/demo.sh [--seconds S] [--period-ms P] [--planner coop|hold]
#                        [--sensor ENDPOINT] [--mount 'OX OY OZ FX FY FZ NX NY NZ']
#                        [--bin DIR] [--keep]
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=60
period_ms=10
planner=coop
sensor=""
mount="0.478 0 1.2  0 0 -1  0 1 0"
bin=""
keep=0
usage() { sed -n '2,/^set -euo/p' "$0" | sed -e '$d' -e 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --period-ms) period_ms=$2; shift 2 ;;
    --planner) planner=$2; shift 2 ;;
    --sensor) sensor=$2; shift 2 ;;
    --mount) mount=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "demo: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
case "$seconds" in ''|*[!0-9]*) echo "demo: --seconds takes whole seconds" >&2; exit 2 ;; esac
read -r mo_x mo_y mo_z mf_x mf_y mf_z mn_x mn_y mn_z extra <<<"$mount" || true
if [ -z "${mn_z:-}" ] || [ -n "${extra:-}" ]; then
  echo "demo: --mount takes 9 numbers: origin, forward, normal" >&2; exit 2
fi

if [ -z "$bin" ]; then
  scripts/install-deps.sh --preset host   # what `cmake --preset host` needs
  cmake --preset host >/dev/null
  cmake --build --preset host --target coop-hub coop-robot coop-scip-sim coop-keygen \
    coop-team-status
  bin=build/host/bin
fi
for tool in coop-hub coop-robot coop-scip-sim coop-keygen coop-team-status; do
  [ -x "$bin/$tool" ] || { echo "demo: $bin/$tool is missing" >&2; exit 1; }
done

work=$(mktemp -d /tmp/coop-demo.XXXXXX)
pids=()
cleaning=0
cleanup() {
  [ "$cleaning" -eq 1 ] && return
  cleaning=1
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  # Give them a moment to print their final counters, then make sure.
  for _ in $(seq 30); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  if [ "$keep" -eq 1 ]; then echo "demo: logs kept in $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
trap 'echo; echo "demo: interrupted"; exit 130' INT TERM

wait_for() {  # wait_for FILE PATTERN: up to 10 s for PATTERN to appear in FILE
  for _ in $(seq 200); do
    grep -q "$2" "$1" 2>/dev/null && return 0
    sleep 0.05
  done
  echo "demo: timed out waiting for '$2' in $1" >&2
  cat "$1" >&2 2>/dev/null || true
  return 1
}

"$bin/coop-keygen" "$work/coop.key" >/dev/null

if [ -z "$sensor" ]; then
  # The scene: the paper's robots (the emulator's default) and a stick that
  # appears after 3 s (the hub learns the empty scene as background first)
  # and sweeps past above the object, within reach of the arms' wrists.
  cat >"$work/scene.json" <<EOF
{"sticks": [{"from": [0.10, 0.0, 0.82], "to": [0.86, 0.0, 0.82], "period_s": 16,
             "phase_s": 0, "appear_s": 3.0, "radius": 0.015}]}
EOF
  # --robots-from: the emulated arms move as the robots report (the hub's status
  # file, rewritten every 20 ms), so the hub's self-filter has real moving
  # bodies to remove.
  "$bin/coop-scip-sim" --listen 127.0.0.1:0 --scene "$work/scene.json" \
    --robots-from "$work/hub.json" >"$work/sim.log" 2>&1 &
  pids+=($!)
  echo "$!" >>"$work/pids"
  wait_for "$work/sim.log" "serving SCIP 2.0 on"
  sim_port=$(sed -n 's/.*serving SCIP 2.0 on 127.0.0.1:\([0-9]*\).*/\1/p' "$work/sim.log")
  sensor="tcp:127.0.0.1:$sim_port"
fi

cat >"$work/hub.conf" <<EOF
listen_address = 127.0.0.1
listen_port = 0
port_file = hub.port
robots = 1, 2
key_file = coop.key
robot_timeout_ms = 100
stats_interval_s = 10
status_file = hub.json
status_interval_ms = 20
round_log = rounds.csv
laser_sensor = $sensor
laser_mount_origin = $mo_x $mo_y $mo_z
laser_mount_forward = $mf_x $mf_y $mf_z
laser_mount_normal = $mn_x $mn_y $mn_z
robot_base = 1 0 0 0
robot_base = 2 0.956 0 0
EOF
"$bin/coop-hub" --config "$work/hub.conf" >"$work/hub.log" 2>&1 &
pids+=($!)
echo "$!" >>"$work/pids"
wait_for "$work/hub.port" "[0-9]"
hub_port=$(cat "$work/hub.port")

for i in 0 1; do
  id=$((i + 1))
  "$bin/coop-robot" --hub "127.0.0.1:$hub_port" --id "$id" --key "$work/coop.key" \
    --team "2 $i" --period-ms "$period_ms" --planner "$planner" \
    --status "$work/robot$id.json" >"$work/robot$id.log" 2>&1 &
  pids+=($!)
  echo "$!" >>"$work/pids"
done

echo "coop demo: two robots, hub on 127.0.0.1:$hub_port, laser $sensor," \
  "planner $planner, cycle $period_ms ms, $seconds s (Ctrl-C stops it)"
for ((t = 1; t <= seconds; t++)); do
  sleep 1
  for pid in "${pids[@]}"; do
    if ! kill -0 "$pid" 2>/dev/null; then
      echo "demo: a process ended early; its log:" >&2
      tail -n 5 "$work"/*.log >&2
      exit 1
    fi
  done
  "$bin/coop-team-status" --label "$t s" "$work/hub.json" "$work/robot1.json" "$work/robot2.json"
done

echo
if [ "$keep" -eq 1 ]; then
  echo "coop demo: done after $seconds s."
else
  echo "coop demo: done after $seconds s (--keep keeps the logs of the hub, robots and emulator)."
fi
cat <<'EOF'
To run it against a real Hokuyo instead of the emulator (see README.md, "The laser"):
  UST-10LX / UTM-30LX-EW over Ethernet (factory address 192.168.0.10:10940):
    sudo ip addr add 192.168.0.20/24 dev eth0
    scripts/demo.sh --sensor tcp:192.168.0.10:10940 --mount 'OX OY OZ  FX FY FZ  NX NY NZ'
  URG-04LX (or UTM-30LX) over USB, user in group dialout:
    scripts/demo.sh --sensor serial:/dev/ttyACM0 --mount '...'
  --mount: the scan centre in the world [m], the world direction of the front
  beam, and the scan-plane normal (out of the sensor's top). Keep the scene
  still for the first half second (the background is learned), then move a stick.
  For the real hub: the same laser_* keys in /etc/coop/hub.conf (hub/README.md).
EOF
