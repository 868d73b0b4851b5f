#!/usr/bin/env bash
# Installs the Debian packages the build needs, and only those that are missing.
# Usage: scripts/install-deps.sh [GROUP ...]   (default: every list in scripts/deps/)
# Each scripts/deps/GROUP.txt lists Debian 12 package names, one per line;
# "name:arch" entries (e.g. libsodium-dev:arm64) enable that dpkg architecture first.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
groups=("$@")
if [ ${#groups[@]} -eq 0 ]; then
  for f in "$here"/deps/*.txt; do groups+=("$(basename "$f" .txt)"); done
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
