#!/usr/bin/env bash
# The package's life in a Debian 12 root (scripts/package --check, root only): install (its
# dependencies from the Debian mirror), verify, remove (only the conffiles and keys stay),
# purge (nothing stays).
#   package-check.sh DEB          in a throwaway debootstrap chroot (minbase + systemd, cached
#                                 as DEB's folder/debian12-minbase.tar), or on this machine when
#                                 no chroot can be made (no debootstrap, no mirror), saying why
#   package-check.sh --here DEB   on this machine (what runs inside the chroot too); it is
#                                 left as found: refused when fsae-auto or a user fsae is there,
#                                 purged on any failure
set -euo pipefail
here=0
if [ "${1:-}" = "--here" ]; then
  here=1
  shift
fi
deb=$(readlink -f "$1")
say() { echo "package --check: $*"; }
fail() { say "FAIL: $*"; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "needs root"
# Outside the chroot: make (or unpack) it, run this script inside with --here, throw it away.
if [ "$here" = 0 ]; then
  cache="$(dirname "$deb")/debian12-minbase.tar"
  mirror=$(sed -n 's/^URIs: *\(http[^ ]*debian\)$/\1/p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -1)
  mirror=${mirror:-http://deb.debian.org/debian}
  root=$(mktemp -d /tmp/fsae-package-root.XXXXXX)
  # Nothing is mounted in it, so removing it touches nothing outside.
  trap 'rm -rf "$root"' EXIT
  made=0
  if [ -f "$cache" ]; then
    tar -xf "$cache" -C "$root" && made=1
  elif command -v debootstrap >/dev/null; then
    say "making a Debian 12 root with debootstrap from $mirror (cached in $cache)"
    if debootstrap --variant=minbase bookworm "$root" "$mirror" >"$root.log" 2>&1 &&
      chroot "$root" sh -c 'apt-get update -q && apt-get install -y -q --no-install-recommends systemd' \
        >>"$root.log" 2>&1; then
      tar -cf "$cache" -C "$root" . && made=1
    else
      say "debootstrap failed ($(tail -1 "$root.log")): using this machine"
    fi
    rm -f "$root.log"
  else
    say "no debootstrap (scripts/setup installs it): using this machine"
  fi
  if [ "$made" = 1 ]; then
    chmod 0755 "$root"  # apt in the chroot downloads as _apt (a cached tar keeps mktemp's 0700)
    cp "$deb" "$0" "$root/tmp/"
    chroot "$root" sh -c 'apt-get update -q >/dev/null' || fail "apt-get update in the chroot"
    chroot "$root" /bin/bash "/tmp/$(basename "$0")" --here "/tmp/$(basename "$deb")"
    say "in a fresh Debian 12 root: passed"
    exit 0
  fi
  trap - EXIT
  rm -rf "$root"
fi

if dpkg-query -W -f='${Status}' fsae-auto 2>/dev/null | grep -q "installed\|config-files"; then
  fail "fsae-auto is already on this machine: not touching it"
fi
getent passwd fsae >/dev/null && fail "a user fsae exists already: not touching it"
[ -e /etc/fsae-auto ] && fail "/etc/fsae-auto exists already: not touching it"
[ -e /var/lib/fsae-auto ] && fail "/var/lib/fsae-auto exists already: not touching it"
cleanup() { dpkg --purge fsae-auto >/dev/null 2>&1 || true; }
trap cleanup EXIT
export DEBIAN_FRONTEND=noninteractive

apt-get install -y -q -o Dpkg::Use-Pty=0 --no-install-recommends "$deb" >/dev/null || fail "apt-get install $deb"
dpkg-query -W -f='${Status}' fsae-auto | grep -q "install ok installed" || fail "not installed"
for p in fsae-control fsae-watchdog fsae-operator fsae-basestation; do
  [ -x "/usr/bin/$p" ] || fail "/usr/bin/$p missing"
  "/usr/bin/$p" --help >/dev/null || fail "/usr/bin/$p --help failed"
  # The installed defaults load in the installed program (its own --print-config check).
  if [ -f "/etc/fsae-auto/$p.toml" ]; then
    "/usr/bin/$p" --config "/etc/fsae-auto/$p.toml" --print-config >/dev/null ||
      fail "/etc/fsae-auto/$p.toml does not load in /usr/bin/$p"
  fi
done
getent passwd fsae >/dev/null || fail "no user fsae"
id -nG fsae | grep -qw dialout || fail "fsae is not in dialout"
[ "$(stat -c '%a %U' /etc/fsae-auto/keys)" = "700 fsae" ] || fail "/etc/fsae-auto/keys is not 0700 fsae"
if command -v systemd-analyze >/dev/null; then
  out=$(SYSTEMD_LOG_COLOR=0 systemd-analyze verify --man=no /lib/systemd/system/fsae-*.service 2>&1) ||
    fail "systemd-analyze verify: $out"
  [ -z "$out" ] || fail "systemd-analyze verify: $out"
fi
say "installed: programs, user fsae (groups $(id -nG fsae | tr ' ' ',')), keys 0700, units verified"

# A local edit of a conffile and a key must survive remove.
echo "# local edit" >>/etc/fsae-auto/fsae-control.toml
head -c 32 /dev/urandom >/etc/fsae-auto/keys/heartbeat.key
apt-get remove -y -q -o Dpkg::Use-Pty=0 fsae-auto >/dev/null || fail "apt-get remove"
dpkg-query -W -f='${Status}' fsae-auto | grep -q "config-files" || fail "not in config-files state after remove"
[ ! -e /usr/bin/fsae-control ] || fail "/usr/bin/fsae-control left after remove"
[ ! -e /lib/systemd/system/fsae-control.service ] || fail "unit left after remove"
grep -q "# local edit" /etc/fsae-auto/fsae-control.toml || fail "conffile edit lost on remove"
[ -f /etc/fsae-auto/keys/heartbeat.key ] || fail "key lost on remove"
say "removed: conffiles and keys kept"

apt-get purge -y -q -o Dpkg::Use-Pty=0 fsae-auto >/dev/null || fail "apt-get purge"
if dpkg-query -W -f='${Status}' fsae-auto 2>/dev/null | grep -q "installed\|config-files"; then
  fail "still known to dpkg after purge"
fi
for p in /etc/fsae-auto /var/lib/fsae-auto /lib/udev/rules.d/70-fsae-auto.rules; do
  [ ! -e "$p" ] || fail "$p left after purge"
done
getent passwd fsae >/dev/null && fail "user fsae left after purge"
getent group fsae >/dev/null && fail "group fsae left after purge"
trap - EXIT
say "purged: nothing left"
