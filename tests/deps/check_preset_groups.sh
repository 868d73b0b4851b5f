#!/usr/bin/env bash
# deps.preset_groups: every package this build's configure found comes from
# the package groups that scripts/deps/presets.txt gives its preset, so the
# preset's command (scripts/test.sh, demo.sh, ...), which installs exactly
# those groups, configures on a fresh Debian 12 machine.
#
# "Found" is what CMakeCache.txt names: each <Pkg>_DIR (its config file), each
# FILEPATH (compilers, programs, pkg-config's libraries) and the tools CMake
# runs, resolved through symlinks and asked of dpkg. A package passes when a
# listed package is it or depends on it (recursively), or it is Essential. Files no package owns
# (the build's own, /usr/local) are skipped.
# usage: check_preset_groups.sh PRESET CMakeCache.txt
set -euo pipefail
preset=$1
cache=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
groups=$("$root/scripts/install-deps.sh" --print-groups --preset "$preset")
native=$(dpkg --print-architecture)
norm() { sed -e "s/:$native\$//" -e 's/:all$//'; }

listed=()
for g in $groups; do
  while read -r pkg _; do
    case "$pkg" in ''|'#'*) continue ;; esac
    listed+=("$pkg")
  done <"$root/scripts/deps/$g.txt"
done
# Everything the listed packages bring with them (installed on this machine).
allowed=$(apt-cache depends --recurse --installed --no-recommends --no-suggests --no-conflicts \
  --no-breaks --no-replaces --no-enhances "${listed[@]}" 2>/dev/null | grep -v '^ ' | norm | sort -u)

paths=()
while IFS= read -r line; do
  case "$line" in '#'* | '//'* | '') continue ;; esac
  name=${line%%:*}
  rest=${line#*:}
  type=${rest%%=*}
  value=${rest#*=}
  case "$value" in /*) ;; *) continue ;; esac
  case "$type" in
    PATH) [[ $name == *_DIR ]] || continue ;;
    FILEPATH) ;;
    INTERNAL) [[ $name == CMAKE_COMMAND || $name == CMAKE_CTEST_COMMAND ]] || continue ;;
    *) continue ;;
  esac
  for v in $value; do  # CMAKE_CROSSCOMPILING_EMULATOR-like lists: first word only
    paths+=("$name=$v"); break
  done
done <"$cache"
# The emulator is a STRING (program and arguments).
emu=$(sed -n 's/^CMAKE_CROSSCOMPILING_EMULATOR:[A-Z]*=\([^;]*\).*/\1/p' "$cache")
[ -n "$emu" ] && paths+=("CMAKE_CROSSCOMPILING_EMULATOR=$(command -v "$emu" || echo "$emu")")

checked=0
bad=0
for entry in "${paths[@]}"; do
  name=${entry%%=*}
  path=${entry#*=}
  [ -e "$path" ] || continue
  if [ -d "$path" ]; then  # a config folder: ask about its config file
    cfg=$(find "$path" -maxdepth 1 \( -name '*Config.cmake' -o -name '*-config.cmake' \) | head -n 1)
    [ -n "$cfg" ] || continue
    path=$cfg
  fi
  real=$(readlink -f "$path")
  owners=$(dpkg -S "$real" 2>/dev/null | sed -n 's/^\([^ ]*\): .*/\1/p' | tr ',' '\n' | tr -d ' ' | norm || true)
  [ -n "$owners" ] || continue  # not from a package: the build's own file, /usr/local
  checked=$((checked + 1))
  ok=0
  for o in $owners; do
    grep -qx -- "$o" <<<"$allowed" && ok=1
    # Essential packages (dpkg, coreutils) are on every Debian machine.
    [ "$(dpkg-query -W -f='${Essential}' "$o" 2>/dev/null)" = yes ] && ok=1
  done
  if [ "$ok" -eq 0 ]; then
    echo "preset $preset: $name ($real) comes from $(echo $owners), which none of its groups ($groups) installs"
    bad=1
  fi
done
[ "$checked" -gt 0 ] || { echo "preset $preset: no packaged file found in $cache"; exit 1; }
[ "$bad" -eq 0 ] || exit 1
echo "preset $preset: all $checked packaged files the configure found come from its groups ($groups)"
