#!/usr/bin/env bash
# package.deb: cpack -G DEB in this build makes coop-hub, coop-robot and
# libcoop-dev for ARCH, and each is what the README's deployment promises:
#   contents  (dpkg-deb -c) the programs in /usr/bin, units in
#             /lib/systemd/system, /etc/coop/*.conf as conffiles, headers,
#             library and CMake package in libcoop-dev
#   control   (dpkg-deb -I / -f) name, architecture, version, depends,
#             maintainer scripts that make the user coop
#   units     systemd-analyze verify, where systemd is installed
#   lintian   no errors (warnings are printed; hub/README.md says which remain and why)
# usage: check_packages.sh BUILD_DIR ARCH
set -uo pipefail
build=$1
arch=$2
work=$(mktemp -d /tmp/coop-deb.XXXXXX)
trap 'rm -rf "$work"' EXIT
failed=0
fail() { echo "FAIL: $*"; failed=1; }
ok() { echo "ok: $*"; }

(cd "$build" && cpack -G DEB -B "$work/out" >"$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log"; echo "FAIL: cpack"; exit 1; }
version=$(dpkg-deb -f "$(ls "$work"/out/libcoop-dev_*.deb)" Version 2>/dev/null)

check() {  # check PACKAGE FILE... : the package exists for ARCH and holds FILEs
  local pkg=$1
  shift
  local deb
  deb=$(ls "$work"/out/"${pkg}"_*_"${arch}".deb 2>/dev/null | head -n 1)
  [ -n "$deb" ] || { fail "no ${pkg}_*_${arch}.deb"; return 1; }
  echo "== $(basename "$deb") ($(du -k "$deb" | cut -f1) KB)"
  dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' >"$work/$pkg.files"
  for f in "$@"; do
    grep -qx -- "$f" "$work/$pkg.files" && ok "$pkg holds $f" || fail "$pkg lacks $f"
  done
  [ "$(dpkg-deb -f "$deb" Package)" = "$pkg" ] || fail "$pkg: Package field"
  [ "$(dpkg-deb -f "$deb" Architecture)" = "$arch" ] || fail "$pkg: Architecture $(dpkg-deb -f "$deb" Architecture)"
  [ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "$pkg: Version"
  [ -n "$(dpkg-deb -f "$deb" Description)" ] || fail "$pkg: no Description"
  [ -n "$(dpkg-deb -f "$deb" Maintainer)" ] || fail "$pkg: no Maintainer"
  mkdir -p "$work/$pkg/root" "$work/$pkg/control"
  dpkg-deb -x "$deb" "$work/$pkg/root"
  dpkg-deb -e "$deb" "$work/$pkg/control"
  echo "$deb" >"$work/$pkg.deb"
}

check coop-hub /usr/bin/coop-hub /usr/bin/coop-keygen /lib/systemd/system/coop-hub.service \
  /etc/coop/hub.conf /usr/share/doc/coop-hub/copyright /usr/share/doc/coop-hub/README.md
check coop-robot /usr/bin/coop-robot /lib/systemd/system/coop-robot.service /etc/coop/robot.env \
  /usr/share/doc/coop-robot/copyright
check libcoop-dev /usr/include/coop/planner.hpp /usr/include/coop/kinematics.hpp \
  /usr/lib/libcoop_planner.a /usr/lib/cmake/coop/coopConfig.cmake \
  /usr/lib/cmake/coop/coopConfigVersion.cmake /usr/lib/cmake/coop/coopTargets.cmake \
  /usr/share/doc/libcoop-dev/copyright

for pkg in coop-hub coop-robot; do
  c=$work/$pkg/control
  [ -f "$c/postinst" ] && grep -q "adduser --system" "$c/postinst" && ok "$pkg postinst makes the user coop" ||
    fail "$pkg: no postinst making the user coop"
  grep -q "^adduser" <<<"$(dpkg-deb -f "$(cat "$work/$pkg.deb")" Depends | tr ',' '\n' | sed 's/^ *//')" ||
    fail "$pkg: Depends lacks adduser"
  # Nothing under /etc that is not a conffile (dpkg would overwrite the admin's edits).
  while read -r f; do
    grep -qx "$f" "$c/conffiles" 2>/dev/null && ok "$pkg: $f is a conffile" || fail "$pkg: $f is not a conffile"
  done < <(grep '^/etc/.*[^/]$' "$work/$pkg.files")
done
grep -q "coop-keygen /etc/coop/coop.key" "$work/coop-hub/control/postinst" &&
  ok "coop-hub postinst prints the key command" || fail "coop-hub postinst does not print the key command"
dpkg-deb -f "$(cat "$work/coop-hub.deb")" Depends | grep -q libsodium || fail "coop-hub: Depends lacks libsodium"
grep -qx "ExecStart=/usr/bin/coop-hub --config /etc/coop/hub.conf" \
  "$work/coop-hub/root/lib/systemd/system/coop-hub.service" && ok "the hub's unit starts /usr/bin/coop-hub" ||
  fail "coop-hub.service: $(grep ExecStart "$work/coop-hub/root/lib/systemd/system/coop-hub.service")"

# The units, checked against the package's own tree (the programs it names are there).
if command -v systemd-analyze >/dev/null; then
  for pkg in coop-hub coop-robot; do
    unit=$work/$pkg/root/lib/systemd/system/$pkg.service
    # verify resolves ExecStart= in the host's tree: point it at the package's copy.
    sed -e "s|=/usr/bin/|=$work/$pkg/root/usr/bin/|" -e "s|=/etc/coop/|=$work/$pkg/root/etc/coop/|" \
      "$unit" >"$work/$pkg.service"
    if out=$(systemd-analyze verify "$work/$pkg.service" 2>&1); then
      ok "systemd-analyze verify $pkg.service"
    elif [ "$arch" != "$(dpkg --print-architecture)" ] && grep -q "not executable\|Exec format" <<<"$out" &&
         ! grep -v "not executable\|Exec format\|^$" <<<"$out" | grep -q .; then
      ok "systemd-analyze verify $pkg.service (only: the $arch binary does not run here)"
    else
      fail "systemd-analyze verify $pkg.service: $out"
    fi
  done
else
  echo "skipped: systemd-analyze is not installed here (the units are not verified)"
fi

if command -v lintian >/dev/null; then
  for pkg in coop-hub coop-robot libcoop-dev; do
    deb=$(cat "$work/$pkg.deb" 2>/dev/null) || continue
    out=$(lintian --no-tag-display-limit "$deb" 2>&1)
    if grep -q "^E: " <<<"$out"; then
      fail "lintian $pkg: $(grep '^E: ' <<<"$out")"
    else
      ok "lintian $pkg: no errors"
    fi
    grep "^[WI]: " <<<"$out" | sed 's/^/  lintian /'
  done
else
  echo "skipped: lintian is not installed here"
fi
[ "$failed" -eq 0 ] && echo "packages for $arch OK"
exit $failed
