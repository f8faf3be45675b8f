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
# The jobs, longest first, so that two at a time finish together: under ASan wide_fragment_test
# took 177 to 372 s (two runs) and tiles_test 94 s, the next 35 s or less (2026-12-18, one at a time, this
# 2-core machine); in alphabetical order the longest started last and ran alone for minutes.
# wide_fragment_test runs as two gtest shards (GTEST_TOTAL_SHARDS): its hard-case scene test alone
# took 163 s of it, and the shards let its other tests run beside that one.
slow=(wide_fragment_test:2 tiles_test:1 rasterize_scanline_test:1 property_test:1 texture_filtering_test:1)
jobs=()
for s in "${slow[@]}"; do
  name=${s%%:*} shards=${s##*:}
  [ -x "./$name" ] || continue
  for ((i = 0; i < shards; ++i)); do jobs+=("./$name $i $shards"); done
done
for p in "${programs[@]}"; do
  case " ${slow[*]} " in *" ${p#./}:"*) ;; *) jobs+=("$p 0 1") ;; esac
done
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
# Two at a time; each job's output kept, and printed only if it fails.
printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 sh -c \
  'GTEST_SHARD_INDEX=$2 GTEST_TOTAL_SHARDS=$3 "$1" --gtest_brief=1 >"$0/$(basename "$1").$2.log" 2>&1 ||
   { echo "asan: $1 (shard $2 of $3) FAILED"; cat "$0/$(basename "$1").$2.log"; exit 255; }' \
  "$log" || { echo "asan: a test program failed under the sanitizers" >&2; exit 1; }
tests=$(cat "$log"/*.log | grep -o '\[  PASSED  \] [0-9]* test' | awk '{s += $4} END {print s}')
echo "asan: ${#programs[@]} programs, $tests tests passed under ASan + UBSan, no sanitizer report"
