#!/usr/bin/env bash
# The constant-time proof on the bare-metal image: exact instruction counts
# of each phase of the coordinated cycle, per scenario, under
# qemu-system-arm -singlestep -d exec,nochain (every executed instruction is
# one "Trace" line). Only the lines between the image's markers
# coopMeasureBegin/coopMeasureEnd are counted, in a pipe: no log file.
# The image prints "segment SCENARIO PHASE" for each measured phase, in order.
#
# usage: count_instructions.sh MAX_SPREAD_PERCENT COUNTED_SCENARIOS QEMU [ARGS...] IMAGE
#   COUNTED_SCENARIOS: comma-separated scenario names whose cycles must agree
#   to MAX_SPREAD_PERCENT (max/min - 1).
set -euo pipefail
max_spread=$1
counted=$2
shift 2
messages=$(mktemp)
trap 'rm -f "$messages"' EXIT

start=$(date +%s)
counts=$("$@" -singlestep -d exec,nochain -D /dev/stdout 2>"$messages" | awk '
  $1 == "Trace" {
    if ($NF == "coopMeasureBegin") { on = 1; n = 0; next }
    if ($NF == "coopMeasureEnd") { if (on) print n; on = 0; next }
    if (on) n++
  }')  # set -o pipefail: a failing image fails the script here
elapsed=$(( $(date +%s) - start ))
grep -v '^segment ' "$messages" || true
mapfile -t segments < <(grep '^segment ' "$messages" | cut -d' ' -f2-)
mapfile -t numbers <<<"$counts"
if [ "${#segments[@]}" -eq 0 ] || [ "${#segments[@]}" -ne "${#numbers[@]}" ]; then
  echo "count_instructions: ${#segments[@]} segments announced, ${#numbers[@]} counted" >&2
  exit 1
fi

awk -v max_spread="$max_spread" -v counted="$counted" -v elapsed="$elapsed" '
  BEGIN { n = split(counted, names, ","); for (i = 1; i <= n; ++i) want[names[i]] = 1 }
  {
    scenario = $1; phase = $2; count = $3
    if (!(scenario in seen)) { seen[scenario] = 1; order[++ns] = scenario }
    c[scenario, phase] += count; cycle[scenario] += count
  }
  END {
    printf "%-24s %12s %10s %12s %12s\n", "scenario", "local_optim", "agreement", "group_optim", "cycle"
    for (i = 1; i <= ns; ++i) {
      s = order[i]
      printf "%-24s %12d %10d %12d %12d\n", s, c[s, "local"], c[s, "agree"], c[s, "group"], cycle[s]
      if (s in want) {
        if (min == "" || cycle[s] < min) min = cycle[s]
        if (max == "" || cycle[s] > max) max = cycle[s]
      }
    }
    spread = 100.0 * (max / min - 1.0)
    printf "cycle spread over {%s}: %.4f %% (limit %s %%), emulation %d s\n", counted, spread, max_spread, elapsed
    if (spread >= max_spread) { print "CONSTANT TIME VIOLATED"; exit 1 }
    print "CONSTANT TIME OK"
  }' < <(paste -d' ' <(printf '%s\n' "${segments[@]}") <(printf '%s\n' "${numbers[@]}"))
