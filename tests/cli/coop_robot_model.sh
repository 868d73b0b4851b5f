#!/usr/bin/env bash
# cli.coop_robot_model: coop-robot --model names the arm: --help lists both
# models with the Panda as the default, and an unknown model is misuse (exit 2,
# one line on stderr that names --model) before anything starts. --preset
# (the planner's parameters) likewise: {default,paper}, anything else misuse.
# usage: coop_robot_model.sh [--emulator 'CMD ARGS'] PATH_TO_COOP_ROBOT
set -uo pipefail
emulator=()
if [ "${1:-}" = --emulator ]; then
  read -r -a emulator <<<"$2"
  shift 2
fi
robot=$1
failed=0
fail() { echo "FAIL: $*"; failed=1; }

help=$("${emulator[@]}" "$robot" --help)
grep -q -- "--model TEXT:{panda,iiwa14}" <<<"$help" || fail "--help does not list --model {panda,iiwa14}"
grep -q "panda (Franka Emika Panda, default)" <<<"$help" || fail "--help does not name the default"

# expectMisuse FLAG VALUE: exit 2 with one line on stderr that names FLAG.
expectMisuse() {
  local err rc
  err=$("${emulator[@]}" "$robot" --hub 127.0.0.1:9 --id 1 --key k "$1" "$2" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -ne 2 ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] || ! grep -qF -- "$1" <<<"$err"; then
    fail "$1 $2: exit $rc, stderr: $err"
  else
    echo "ok: $1 $2 -> exit 2: $err"
  fi
}
expectMisuse --model kuka
grep -q -- "--preset TEXT:{default,paper}" <<<"$help" || fail "--help does not list --preset {default,paper}"
expectMisuse --preset fast
[ "$failed" -eq 0 ] && echo "COOP ROBOT MODEL OK"
exit "$failed"
