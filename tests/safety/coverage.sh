#!/usr/bin/env bash
# Line coverage of the pure safety/ logic by safety_tests; fails below 100 %.
# Uses gcovr when installed (Debian package gcovr), else gcov's own summary.
# usage: tests/safety/coverage.sh [BUILD_DIR]   (default build-safety-coverage)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build-safety-coverage}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS="--coverage -O0" -DCMAKE_EXE_LINKER_FLAGS=--coverage >/dev/null
cmake --build "$build" -j2 --target safety_tests >/dev/null
find "$build" -name '*.gcda' -delete
"$build/tests/safety_tests" --gtest_brief=1 >/dev/null
objdir="$build/safety/CMakeFiles/fsae_safety.dir"
if command -v gcovr >/dev/null; then
  gcovr --root . --filter 'safety/[^/]*\.cpp$' --fail-under-line 100 "$objdir"
  exit
fi
echo "(gcovr not installed: using gcov directly)"
summary=$(cd "$objdir" && gcov -n ./*.gcno 2>/dev/null)
status=0
while read -r file; do
  pct=$(grep -A1 "File '$PWD/$file'" <<<"$summary" | sed -n "s/Lines executed:\([0-9.]*\)% of \([0-9]*\)/\1 \2/p")
  printf '%-32s %s%% of %s lines\n' "$file" ${pct:-"? ?"}
  [[ "${pct%% *}" == "100.00" ]] || status=1
done < <(ls safety/*.cpp)
[[ $status == 0 ]] && echo "safety/: 100 % line coverage" || echo "safety/: below 100 % line coverage"
exit $status
