#!/usr/bin/env bash
# Line coverage of the pure safety/ logic by safety_tests; fails below 100 %.
# Only safety/*.cpp is compiled again (--coverage -O0, into OUT_DIR, a folder of its own) and linked with the test
# objects of an existing build (tests/safety/safety_relink.py): no tree of its own to configure
# and build (CI time, issue 16). Uses gcovr when installed (Debian package gcovr), else gcov.
# usage: tests/safety/coverage.sh [BUILD_DIR] [OUT_DIR]   (defaults build, build-cov)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
out=${2:-build-cov}
binary=$(python3 tests/safety/safety_relink.py --build-dir "$build" --out "$out" --flags=--coverage)
"$binary" --gtest_brief=1 >/dev/null
if command -v gcovr >/dev/null; then
  gcovr --root . --filter 'safety/[^/]*\.cpp$' --fail-under-line 100 "$out"
  exit
fi
echo "(gcovr not installed: using gcov directly)"
summary=$(cd "$out" && gcov -n ./*.gcno 2>/dev/null)
status=0
while read -r file; do
  pct=$(grep -A1 "File '$PWD/$file'" <<<"$summary" | sed -n "s/Lines executed:\([0-9.]*\)% of \([0-9]*\)/\1 \2/p")
  printf '%-32s %s%% of %s lines\n' "$file" ${pct:-"? ?"}
  [[ "${pct%% *}" == "100.00" ]] || status=1
done < <(ls safety/*.cpp)
[[ $status == 0 ]] && echo "safety/: 100 % line coverage" || echo "safety/: below 100 % line coverage"
exit $status
