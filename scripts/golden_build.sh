#!/usr/bin/env bash
# The golden images from another build of Glass: another compiler (GCC 11), the portable lane
# type (GLASS_LANES=portable), another machine (aarch64 under qemu-user). Configures build/NAME
# with the CMake options given (Release; GLASS_WERROR as the environment says, ON under CI; only
# the library and the test programs that render the golden scenes), builds those programs, runs
# their golden comparisons and checks that every render is images/golden's file, byte for byte.
# Called by scripts/test.sh (steps 6 to 8).
#
#   bash scripts/golden_build.sh gcc11 -DCMAKE_CXX_COMPILER=g++-11
#   bash scripts/golden_build.sh portable -DGLASS_LANES=portable
#   GLASS_RUN="qemu-aarch64 -L SYSROOT" bash scripts/golden_build.sh aarch64 -DCMAKE_TOOLCHAIN_FILE=...
#
# GLASS_RUN, when set, is the command each test program is run through (an emulator).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
name=${1:?usage: golden_build.sh NAME [CMAKE OPTION...]}
shift
source scripts/golden_programs.sh  # programs=(...): the test programs that render the golden scenes

werror="${GLASS_WERROR:-OFF}"
[ -n "$werror" ] || werror=OFF
[ "${CI:-}" = "true" ] && werror=ON  # as scripts/setup.sh's build: CI treats warnings as errors
start=$SECONDS
cmake -S . -B "build/$name" -DCMAKE_BUILD_TYPE=Release -DGLASS_WERROR="$werror" \
      -DGLASS_BUILD_EXAMPLES=OFF -DGLASS_BUILD_BENCHMARKS=OFF -DGLASS_BUILD_TOOLS=OFF -DGLASS_BUILD_COURSE=OFF "$@" |
  grep -E "^-- Glass" || true
cmake --build "build/$name" -j 2 --target "${programs[@]}"
built=$SECONDS
run=()
[ -n "${GLASS_RUN:-}" ] && read -r -a run <<<"$GLASS_RUN"
rm -f "build/$name"/tests/test_output/*.png
for p in "${programs[@]}"; do
  # Only the golden comparisons, run where the tests run (the images are found from there).
  (cd "build/$name/tests" && "${run[@]}" "./$p" --gtest_filter='*Golden*' --gtest_brief=1 >/dev/null) ||
    { echo "golden_build: $p failed in build/$name" >&2; exit 1; }
done

status=0 count=0
for golden in images/golden/*.png; do
  out=build/$name/tests/test_output/$(basename "$golden")
  if [ ! -f "$out" ]; then echo "golden_build: build/$name rendered no $(basename "$golden")" >&2; status=1
  elif cmp -s "$golden" "$out"; then count=$((count + 1))
  else echo "golden_build: $out is not $golden, byte for byte" >&2; status=1; fi
done
[ $status -eq 0 ] &&
  echo "golden_build: build/$name: all $count golden images identical (build $((built - start)) s, renders $((SECONDS - built)) s)"
exit $status
