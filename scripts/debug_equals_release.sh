#!/usr/bin/env bash
# Debug equals Release: renders every golden scene with a Debug (-O0) build and with the
# Release build, and checks that the two renders of each scene are the same file, byte for
# byte (and that each equals its golden image, which the tests themselves check).
# Run after scripts/setup.sh (which builds build/release). Called by scripts/test.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# The test programs that render the golden scenes (each writes test_output/<scene>.png).
programs=(hello_texture_test photo_cube_test texture_filtering_test shading_models_test lit_texture_test
          normal_mapping_example_test lod_normal_map_test debug_views_test pbr_test file_materials_test)

cmake --preset debug >/dev/null
cmake --build --preset debug --target "${programs[@]}"
for build in release debug; do
  cmake --build --preset "$build" --target "${programs[@]}" >/dev/null
  for p in "${programs[@]}"; do
    # Only the golden comparisons: they write the renders this script compares.
    "build/$build/tests/$p" --gtest_filter='*Golden*' --gtest_brief=1 >/dev/null ||
      { echo "debug_equals_release: $p failed in the $build build" >&2; exit 1; }
  done
done

status=0 count=0
for golden in images/golden/*.png; do
  name=$(basename "$golden")
  r=build/release/tests/test_output/$name d=build/debug/tests/test_output/$name
  if [ ! -f "$r" ] || [ ! -f "$d" ]; then
    echo "debug_equals_release: no render of $name in both builds (is its test filtered out?)" >&2; status=1; continue
  fi
  if cmp -s "$r" "$d"; then count=$((count + 1)); else echo "debug_equals_release: $name differs: $r vs $d" >&2; status=1; fi
done
[ $status -eq 0 ] && echo "debug_equals_release: all $count golden scenes identical in Debug (-O0) and Release"
exit $status
