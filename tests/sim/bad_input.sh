#!/usr/bin/env bash
# coop-sim on bad input: exit status 2, one clear line naming the problem,
# and nothing left in the run folder's place.
set -u
sim=$1
routine=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
expect() {  # expect WORD... -- ARGS: exit 2 and stderr containing WORDS
  local want=$1; shift
  local err
  err=$("$sim" --out "$work/run" --no-plots --quiet "$@" 2>&1 >/dev/null)
  local rc=$?
  if [ "$rc" -ne 2 ] || [[ "$err" != *"$want"* ]]; then
    echo "FAIL: coop-sim $* -> exit $rc, '$err' (wanted 2 and '$want')"; fail=1
  else
    echo "ok: coop-sim $* -> $err"
  fi
  if [ -e "$work/run" ] || [ -e "$work/run.partial" ]; then
    echo "FAIL: coop-sim $* left a run folder behind"; fail=1
  fi
}
expect "not expected: --bogus" --bogus
expect "--object: 1 required" --routine "$routine" --object
expect "--object: brick not in {stud,tube}" --object brick
expect "--period-ms: 0 is outside [1, 1000]" --period-ms 0
expect "--period-ms: 'nan' is not a finite number" --period-ms nan
expect "cannot open the routine file $work/none.json" --routine "$work/none.json"
printf '{"duration_s": 1, "stick": {"keyframes": [{"t": 0, "x": 0, "z": 1}]}, "speed": 3}' >"$work/extra.json"
expect ': speed: unknown key' --routine "$work/extra.json"
printf '{"duration_s": 1, "stick": {"keyframes": [' >"$work/cut.json"
expect 'not valid JSON' --routine "$work/cut.json"
expect "--kill-hub-at needs --live" --kill-hub-at 1
expect '--team: unknown robot model "ur5" (known: panda, iiwa14)' --team panda,ur5
expect "--team: a team has 2 to 8 robots" --team iiwa14
expect "the elastic tube is held by exactly two robots" --team panda,panda,iiwa14 --object tube
expect "the float firmware is built for the Panda only" --team panda,iiwa14 --scalar float
expect "not expected: extra" extra
expect "the hub program $work/no-hub is missing" --live --hub "$work/no-hub"
mkdir "$work/exists"
err=$("$sim" --out "$work/exists" --quiet 2>&1 >/dev/null); rc=$?
if [ "$rc" -ne 2 ] || [[ "$err" != *"exists already"* ]]; then echo "FAIL: existing run folder -> $rc '$err'"; fail=1; fi
"$sim" --version | grep -q '^coop-sim ' || { echo "FAIL: --version"; fail=1; }
"$sim" --help | grep -q -- '--routine' || { echo "FAIL: --help"; fail=1; }
[ "$fail" -eq 0 ] && echo "coop-sim bad input: all refused"
exit "$fail"
