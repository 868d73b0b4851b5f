#!/usr/bin/env bash
# Installs the Debian packages the build needs, and only those that are missing.
# Usage: scripts/install-deps.sh [--preset PRESET ...] [GROUP ...]
#        scripts/install-deps.sh --print-groups --preset PRESET ...
#   --preset P   the groups preset P needs, from scripts/deps/presets.txt (the
#                one table test.sh, demo.sh and every other script use)
#   GROUP        scripts/deps/GROUP.txt itself (e.g. sim for the simulator)
#   (nothing: every list in scripts/deps/)
# Each scripts/deps/GROUP.txt lists Debian 12 package names, one per line;
# "name:arch" entries (e.g. libsodium-dev:arm64) enable that dpkg architecture first.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)

# groups_of PRESET: the groups presets.txt lists for PRESET (exit 2 if none).
groups_of() {
  local line
  line=$(awk -v p="$1" '$1 == p { $1 = ""; print; found = 1 } END { exit !found }' \
    "$here/deps/presets.txt") || { echo "install-deps: no preset '$1' in $here/deps/presets.txt" >&2; exit 2; }
  echo "$line"
}

groups=()
print_only=0
any=0
while [ $# -gt 0 ]; do
  case "$1" in
    --preset)
      [ $# -ge 2 ] || { echo "install-deps: --preset needs a preset name" >&2; exit 2; }
      line=$(groups_of "$2")
      read -r -a more <<<"$line"
      groups+=("${more[@]}"); any=1; shift 2 ;;
    --print-groups) print_only=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed -e '$d' -e 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "install-deps: unknown option '$1'" >&2; exit 2 ;;
    *) groups+=("$1"); any=1; shift ;;
  esac
done
# One group once, in the order first asked for.
uniq_groups=()
for g in "${groups[@]}"; do
  [[ " ${uniq_groups[*]} " == *" $g "* ]] || uniq_groups+=("$g")
done
groups=("${uniq_groups[@]}")
if [ "$print_only" -eq 1 ]; then
  echo "${groups[*]}"
  exit 0
fi
if [ "$any" -eq 0 ]; then
  # presets.txt is the table of presets, not a package list.
  for f in "$here"/deps/*.txt; do
    [ "$(basename "$f")" = presets.txt ] || groups+=("$(basename "$f" .txt)")
  done
fi

wanted=()
for g in "${groups[@]}"; do
  list="$here/deps/$g.txt"
  [ -f "$list" ] || { echo "install-deps: no package list $list" >&2; exit 2; }
  while read -r pkg _; do
    case "$pkg" in ''|'#'*) continue ;; esac
    wanted+=("$pkg")
  done <"$list"
done

# A plain name asks for the native package: with libsodium-dev installed for
# several architectures, dpkg-query answers once per instance. Packages of
# architecture "all" have no native-arch name and are asked for by name.
native=$(dpkg --print-architecture)
missing=()
for pkg in "${wanted[@]}"; do
  query=$pkg
  [[ $pkg == *:* ]] || { dpkg-query -W "$pkg:$native" >/dev/null 2>&1 && query=$pkg:$native; }
  status=$(dpkg-query -W -f='${Status}' "$query" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$pkg")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
added_arch=0
for pkg in "${missing[@]}"; do
  case "$pkg" in
    *:*) arch=${pkg##*:}
      if ! dpkg --print-foreign-architectures | grep -qx "$arch" &&
         [ "$arch" != "$(dpkg --print-architecture)" ]; then
        $sudo dpkg --add-architecture "$arch"; added_arch=1
      fi ;;
  esac
done
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get -o DPkg::Lock::Timeout=600 update -qq
$sudo apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends --no-remove "${missing[@]}"
