#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (the asan preset,
# -O1 -g1, into build/asan): every test program run once with all its tests, two at a time.
# `cmake --workflow --preset asan` runs the same tests through ctest, one process per test;
# under ASan each process start (OpenImageIO brings 260 shared libraries) costs about a second,
# which for 500 tests is most of the step, so this runs one process per program instead.
# Any sanitizer report fails the program (-fno-sanitize-recover=all) and so the script.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cmake --preset asan >/dev/null
cmake --build --preset asan
export ASAN_OPTIONS=fast_unwind_on_malloc=0
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
cd build/asan/tests  # where ctest runs them
programs=()
for p in ./*_test; do [ -x "$p" ] && programs+=("$p"); done
echo "asan: ${#programs[@]} test programs"
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
# Two at a time; each program's output kept, and printed only if it fails.
printf '%s\n' "${programs[@]}" | xargs -P 2 -I{} sh -c \
  '"$1" --gtest_brief=1 >"$2/$(basename "$1").log" 2>&1 || { echo "asan: $1 FAILED"; cat "$2/$(basename "$1").log"; exit 255; }' \
  sh {} "$log" || { echo "asan: a test program failed under the sanitizers" >&2; exit 1; }
tests=$(cat "$log"/*.log | grep -o '\[  PASSED  \] [0-9]* test' | awk '{s += $4} END {print s}')
echo "asan: ${#programs[@]} programs, $tests tests passed under ASan + UBSan, no sanitizer report"
