#!/usr/bin/env bash
# systemd-analyze verify on every unit of deploy/systemd/, with the installed program paths
# mapped to this build (verify checks that ExecStart's program exists and is executable).
# Fails on any message: verify itself exits 0 on warnings such as an unknown key.
#   verify_units.sh SOURCE_DIR BIN_DIR [--plant-typo]
set -euo pipefail
src=$1 bin=$2
if ! command -v systemd-analyze >/dev/null; then
  echo "verify_units: SKIPPED: systemd-analyze is not installed (apt-get install systemd)"
  exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for unit in "$src"/deploy/systemd/*.service; do
  sed "s|/usr/bin/|$bin/|g" "$unit" >"$tmp/$(basename "$unit")"
done
if [ "${3:-}" = "--plant-typo" ]; then
  sed -i 's/^WatchdogSec=/WatchdogSecs=/' "$tmp/fsae-control.service"
fi
# verify reads User= but does not need the user; network-online.target comes from the host.
out=$(cd "$tmp" && SYSTEMD_LOG_COLOR=0 systemd-analyze verify --man=no ./*.service 2>&1) || {
  echo "$out"
  echo "verify_units: systemd-analyze verify failed"
  exit 1
}
if [ -n "$out" ]; then
  echo "$out"
  echo "verify_units: systemd-analyze verify printed warnings"
  exit 1
fi
echo "verify_units: $(ls "$tmp" | wc -l) units verified: $(ls "$tmp" | tr '\n' ' ')"
