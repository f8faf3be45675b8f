#!/usr/bin/env bash
# Debug equals Release: renders every golden scene with a Debug (-O0) build and with the
# Release build, and checks that the two renders of each scene are the same file, byte for
# byte (and that each equals its golden image, which the tests themselves check).
# Run after scripts/setup.sh (which builds build/release). Called by scripts/test.sh.
#
#   bash scripts/debug_equals_release.sh                    # renders both builds' golden scenes
#   bash scripts/debug_equals_release.sh --release-rendered # the Release renders are already in
#                                                           # build/release/tests/test_output (test.sh's step 1 wrote them)
#
# The Debug build here is build/debug-check: -O0 -g0 and only the test programs. -g changes no
# generated code (GCC and clang guarantee it), so -O0 -g0 computes what the debug preset's -O0 -g
# computes, and skipping the debug information and the examples, tools, benchmarks and course
# kit makes it a shorter build (docs/instructors.md has its time). build/debug, the build to
# step through, is left alone.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

source scripts/golden_programs.sh  # programs=(...): the test programs that render the golden scenes

release_rendered=false
[ "${1:-}" = "--release-rendered" ] && release_rendered=true
werror="${GLASS_WERROR:-OFF}"
[ -n "$werror" ] || werror=OFF
cmake -S . -B build/debug-check -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g0" -DGLASS_WERROR="$werror" \
      -DGLASS_BUILD_EXAMPLES=OFF -DGLASS_BUILD_BENCHMARKS=OFF -DGLASS_BUILD_TOOLS=OFF -DGLASS_BUILD_COURSE=OFF >/dev/null
cmake --build build/debug-check -j 2 --target "${programs[@]}"
builds=(debug-check)
$release_rendered || builds=(release debug-check)
for build in "${builds[@]}"; do
  [ "$build" = release ] && cmake --build --preset release --target "${programs[@]}" >/dev/null
  for p in "${programs[@]}"; do
    # Only the golden comparisons: they write the renders this script compares.
    "build/$build/tests/$p" --gtest_filter='*Golden*' --gtest_brief=1 >/dev/null ||
      { echo "debug_equals_release: $p failed in the $build build" >&2; exit 1; }
  done
done

status=0 count=0
for golden in images/golden/*.png; do
  name=$(basename "$golden")
  r=build/release/tests/test_output/$name d=build/debug-check/tests/test_output/$name
  if [ ! -f "$r" ] || [ ! -f "$d" ]; then
    echo "debug_equals_release: no render of $name in both builds (is its test filtered out?)" >&2; status=1; continue
  fi
  if cmp -s "$r" "$d"; then count=$((count + 1)); else echo "debug_equals_release: $name differs: $r vs $d" >&2; status=1; fi
done
[ $status -eq 0 ] && echo "debug_equals_release: all $count golden scenes identical in Debug (-O0) and Release"
exit $status
