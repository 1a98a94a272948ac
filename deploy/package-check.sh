#!/usr/bin/env bash
# The package's life on this machine (scripts/package --check, root only): install, verify,
# remove (only the conffiles stay), purge (nothing stays). No debootstrap chroot: it needs a
# mirror, and this CI machine has none, so the machine itself is the Debian 12 root; it is
# left as found: refused when fsae-auto or a user fsae is present, purged on any failure.
set -euo pipefail
deb=$(readlink -f "$1")
say() { echo "package --check: $*"; }
fail() { say "FAIL: $*"; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "needs root"
if dpkg-query -W -f='${Status}' fsae-auto 2>/dev/null | grep -q "installed\|config-files"; then
  fail "fsae-auto is already on this machine: not touching it"
fi
getent passwd fsae >/dev/null && fail "a user fsae exists already: not touching it"
[ -e /etc/fsae-auto ] && fail "/etc/fsae-auto exists already: not touching it"
[ -e /var/lib/fsae-auto ] && fail "/var/lib/fsae-auto exists already: not touching it"
cleanup() { dpkg --purge fsae-auto >/dev/null 2>&1 || true; }
trap cleanup EXIT
export DEBIAN_FRONTEND=noninteractive

apt-get install -y -q --no-install-recommends "$deb" >/dev/null || fail "apt-get install $deb"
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
apt-get remove -y -q fsae-auto >/dev/null || fail "apt-get remove"
dpkg-query -W -f='${Status}' fsae-auto | grep -q "config-files" || fail "not in config-files state after remove"
[ ! -e /usr/bin/fsae-control ] || fail "/usr/bin/fsae-control left after remove"
[ ! -e /lib/systemd/system/fsae-control.service ] || fail "unit left after remove"
grep -q "# local edit" /etc/fsae-auto/fsae-control.toml || fail "conffile edit lost on remove"
[ -f /etc/fsae-auto/keys/heartbeat.key ] || fail "key lost on remove"
say "removed: conffiles and keys kept"

apt-get purge -y -q fsae-auto >/dev/null || fail "apt-get purge"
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
