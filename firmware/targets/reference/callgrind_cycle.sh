#!/usr/bin/env bash
# The constant-time proof on the host: callgrind's instruction count (Ir) of
# one coordinated cycle per scenario (exact and repeatable), and their spread.
# usage: callgrind_cycle.sh MAX_SPREAD_PERCENT VALGRIND PROBE [--model MODEL] [--preset P] SCENARIO...
set -euo pipefail
max_spread=$1
valgrind=$2
probe=$3
shift 3
options=()  # the probe's --model and --preset, passed on
while [ "${1:-}" = --model ] || [ "${1:-}" = --preset ]; do
  options+=("$1" "$2")
  shift 2
done
min=""
max=""
printf '%-24s %14s\n' scenario host_instructions
for scenario in "$@"; do
  out=$("$valgrind" --tool=callgrind --callgrind-out-file=/dev/null \
        --toggle-collect=coopHostCycle "$probe" "${options[@]}" "$scenario" 2>&1)
  n=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' <<<"$out" | tail -1)
  if [ -z "$n" ] || ! grep -q ": ok," <<<"$out"; then
    echo "$out" >&2
    echo "callgrind_cycle: no count for $scenario" >&2
    exit 1
  fi
  printf '%-24s %14d\n' "$scenario" "$n"
  if [ -z "$min" ] || [ "$n" -lt "$min" ]; then min=$n; fi
  if [ -z "$max" ] || [ "$n" -gt "$max" ]; then max=$n; fi
done
awk -v min="$min" -v max="$max" -v limit="$max_spread" 'BEGIN {
  spread = 100.0 * (max / min - 1.0)
  printf "host cycle spread: %.4f %% (limit %s %%)\n", spread, limit
  if (spread >= limit) { print "CONSTANT TIME VIOLATED"; exit 1 }
  print "CONSTANT TIME OK"
}'
