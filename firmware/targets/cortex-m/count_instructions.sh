#!/usr/bin/env bash
# The constant-time proof on the bare-metal image: exact instruction counts
# of each phase of the coordinated cycle, per scenario, from QEMU's exec log
# (-d in_asm,exec,nochain: every executed translation block is one "Trace"
# line; in_asm lists each block's instructions when it is translated, so the
# count is the sum of the executed blocks' lengths). With COOP_SINGLESTEP=1
# the script adds -singlestep (one instruction per block, one Trace line per
# instruction, as in issue 6); both give the same number (checked on the
# images), the block mode runs about 10x faster. Only the blocks between the
# image's markers coopMeasureBegin/coopMeasureEnd count, in a pipe: no log
# file. The image prints "segment SCENARIO PHASE" for each measured phase.
#
# usage: count_instructions.sh MAX_SPREAD_PERCENT COUNTED_SCENARIOS QEMU [ARGS...] IMAGE
#   COUNTED_SCENARIOS: comma-separated scenario names whose cycles must agree
#   to MAX_SPREAD_PERCENT (max/min - 1). MAX_SPREAD_PERCENT "-": only print
#   "SCENARIO PHASE COUNT" per segment.
#   COOP_CYCLE_CEILING (environment, optional): the largest counted cycle
#   must not exceed it (a regression guard).
set -euo pipefail
max_spread=$1
counted=$2
shift 2
messages=$(mktemp)
trap 'rm -f "$messages"' EXIT

start=$(date +%s)
step=()
[ "${COOP_SINGLESTEP:-0}" = 1 ] && step=(-singlestep)
# QEMU's options go right after the emulator's name: qemu-user (aarch64,
# armhf) wants them before the program, qemu-system takes them anywhere.
emulator=$1
shift
counts=$("$emulator" "${step[@]}" -d in_asm,exec,nochain -D /dev/stdout "$@" 2>"$messages" | awk '
  function key(hex) { sub(/^0x/, "", hex); sub(/:$/, "", hex); sub(/^0+/, "", hex); return hex }
  # "IN: func" then "0xADDR:  hex  insn" lines: a newly translated block.
  /^IN:/ { fresh = 1; next }
  /^0x[0-9a-f]+:/ { if (fresh) { tb = key($1); len[tb] = 0; fresh = 0 } len[tb]++; next }
  # "Trace 0: host [flags/PC/...] func": one execution of the block at PC.
  $1 == "Trace" {
    split($4, f, "/"); pc = key(f[2])
    if (!(pc in len)) { print "unknown block " pc > "/dev/stderr"; exit 1 }
    if ($NF == "coopMeasureBegin") { on = 1; n = 0; next }
    if ($NF == "coopMeasureEnd") { if (on) print n; on = 0; next }
    if (on) n += len[pc]
  }')  # set -o pipefail: a failing image fails the script here
elapsed=$(( $(date +%s) - start ))
grep -v '^segment ' "$messages" || true
mapfile -t segments < <(grep '^segment ' "$messages" | cut -d' ' -f2-)
mapfile -t numbers <<<"$counts"
if [ "${#segments[@]}" -eq 0 ] || [ "${#segments[@]}" -ne "${#numbers[@]}" ]; then
  echo "count_instructions: ${#segments[@]} segments announced, ${#numbers[@]} counted" >&2
  exit 1
fi

if [ "$max_spread" = "-" ]; then
  paste -d' ' <(printf '%s\n' "${segments[@]}") <(printf '%s\n' "${numbers[@]}")
  exit 0
fi
awk -v max_spread="$max_spread" -v counted="$counted" -v elapsed="$elapsed" \
  -v ceiling="${COOP_CYCLE_CEILING:-}" '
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
    if (ceiling != "") {
      printf "largest cycle %d instructions, ceiling %d\n", max, ceiling
      if (max > ceiling + 0) { print "CYCLE OVER ITS CEILING"; exit 1 }
    }
    print "CONSTANT TIME OK"
  }' < <(paste -d' ' <(printf '%s\n' "${segments[@]}") <(printf '%s\n' "${numbers[@]}"))
