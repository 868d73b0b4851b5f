#!/usr/bin/env bash
# cli.convention: every program follows the one command-line convention
# (firmware/targets/linux/cli/include/coop/cli/cli.hpp). For each PROGRAM, run in an empty folder:
#   --version          exit 0, one line "PROGRAM X.Y.Z (git COMMIT)" on stdout
#   --help             exit 0, "Usage: PROGRAM" on stdout
#   --no-such-option   exit 2, one line on stderr that names --no-such-option
#   OPTION (no value)  exit 2, one line on stderr that names OPTION
#   -x, -- -y          exit 2 (arguments that look like options, also as a
#                      file name after --)
# and the folder stays empty: no file is ever made from such an argument
# (coop-keygen --version once wrote a key file named --version).
# usage: cli_convention.sh [--emulator 'CMD ARGS'] NAME PATH OPTION [NAME PATH OPTION ...]
#   OPTION: an option that takes a value (given without one), or a required
#   positional's name (given nothing at all) when the program has none, or -
#   (neither: coop-plan reads stdin without arguments).
set -uo pipefail
emulator=()
if [ "${1:-}" = --emulator ]; then
  read -r -a emulator <<<"$2"
  shift 2
fi
work=$(mktemp -d /tmp/coop-cli.XXXXXX)
trap 'rm -rf "$work"' EXIT
failed=0
checked=0
fail() { echo "FAIL: $*"; failed=1; }

# run PATH ARGS...: runs in the empty folder; sets rc, out, err.
run() {
  local path=$1
  shift
  (cd "$work" && "${emulator[@]}" "$path" "$@" >"$work.out" 2>"$work.err")
  rc=$?
  out=$(cat "$work.out")
  err=$(cat "$work.err")
  if [ -n "$(ls -A "$work")" ]; then
    fail "$(basename "$path") $*: left files behind: $(ls -A "$work")"
    rm -rf "${work:?}"/* "$work"/.[!.]* 2>/dev/null
  fi
}
lines() { if [ -z "$1" ]; then echo 0; else printf '%s\n' "$1" | wc -l; fi; }
misuse() {  # misuse NAME WHAT ARGS...: exit 2 and one line naming WHAT
  local name=$1 what=$2 path=$3
  shift 3
  run "$path" "$@"
  if [ "$rc" -ne 2 ] || [ "$(lines "$err")" -ne 1 ] || ! grep -qF -- "$what" <<<"$err"; then
    fail "$name $*: exit $rc, stderr: $err"
  else
    echo "ok: $name $* -> exit 2: $err"
  fi
}

while [ $# -ge 3 ]; do
  name=$1 path=$2 option=$3
  shift 3
  checked=$((checked + 1))
  run "$path" --version
  if [ "$rc" -ne 0 ] || [ "$(lines "$out")" -ne 1 ] ||
     ! grep -qE "^$name [0-9]+\.[0-9]+\.[0-9]+ \(git ([0-9a-f]{7,}(\+dirty)?|unknown)\)$" <<<"$out"; then
    fail "$name --version: exit $rc, stdout: $out"
  else
    echo "ok: $name --version -> $out"
  fi
  run "$path" --help
  if [ "$rc" -ne 0 ] || ! grep -q "^Usage: $name" <<<"$out" || ! grep -q -- "--version" <<<"$out"; then
    fail "$name --help: exit $rc, stdout: $(head -n 3 <<<"$out")"
  else
    echo "ok: $name --help"
  fi
  misuse "$name" --no-such-option "$path" --no-such-option
  misuse "$name" -x "$path" -x
  misuse "$name" -y "$path" -- -y
  if [ "$option" = - ]; then
    :
  elif [[ $option == -* ]]; then
    misuse "$name" "$option" "$path" "$option"
  else
    misuse "$name" "$option" "$path"
  fi
done
[ "$checked" -gt 0 ] || { echo "no program given"; exit 1; }
[ "$failed" -eq 0 ] && echo "all $checked programs follow the convention"
exit $failed
