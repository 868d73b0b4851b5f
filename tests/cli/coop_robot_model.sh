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

err=$("${emulator[@]}" "$robot" --hub 127.0.0.1:9 --id 1 --key k --model kuka 2>&1 >/dev/null)
rc=$?
if [ "$rc" -ne 2 ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] || ! grep -qF -- "--model" <<<"$err"; then
  fail "--model kuka: exit $rc, stderr: $err"
else
  echo "ok: --model kuka -> exit 2: $err"
fi
grep -q -- "--preset TEXT:{default,paper}" <<<"$help" || fail "--help does not list --preset {default,paper}"
err=$("${emulator[@]}" "$robot" --hub 127.0.0.1:9 --id 1 --key k --preset fast 2>&1 >/dev/null)
rc=$?
if [ "$rc" -ne 2 ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] || ! grep -qF -- "--preset" <<<"$err"; then
  fail "--preset fast: exit $rc, stderr: $err"
else
  echo "ok: --preset fast -> exit 2: $err"
fi
[ "$failed" -eq 0 ] && echo "COOP ROBOT MODEL OK"
exit "$failed"
