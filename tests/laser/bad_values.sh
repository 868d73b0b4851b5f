#!/usr/bin/env bash
# The laser tools refuse bad option values before they open anything: exit
# status 2 and a message that names the option.
set -uo pipefail
bin=$1
failed=0
expect_rejected() {
  local option=$1
  shift
  local err status
  err=$("$@" 2>&1 >/dev/null)
  status=$?
  if [ "$status" -ne 2 ] || ! grep -q -- "$option" <<<"$err"; then
    echo "FAIL: '$*' gave status $status and: $err"
    failed=1
  else
    echo "ok: $* -> $err"
  fi
}
expect_rejected --mount-origin "$bin/coop-laser-watch" --mount-origin 1,2,3x
expect_rejected --mount-normal "$bin/coop-laser-watch" --mount-normal 0,nan,0
expect_rejected --roi "$bin/coop-laser-watch" --roi 0,0,0,1,1
expect_rejected --background "$bin/coop-laser-watch" --background 2.5
expect_rejected --duration "$bin/coop-laser-watch" --duration -1
expect_rejected --noise "$bin/coop-scip-sim" --noise inf
expect_rejected --period-ms "$bin/coop-scip-sim" --period-ms 0
expect_rejected --truncate-every "$bin/coop-scip-sim" --truncate-every 3x
expect_rejected "--listen port" "$bin/coop-scip-sim" --listen 127.0.0.1:70000
exit $failed
