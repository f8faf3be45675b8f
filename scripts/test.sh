#!/usr/bin/env bash
# Quick start, command 2: set up, build, and run the whole test suite:
#   1. the tests, Release build (ctest --preset release);
#   2. the installed package: the library installed (cmake --install) and examples/autograder,
#      a course's own project, built against it with find_package(glass) and tested
#      (scripts/consumer.sh, installing the build step 1 tested);
#   3. Debug equals Release: the golden scenes rendered by a Debug (-O0) build, byte for byte
#      the Release renders (scripts/debug_equals_release.sh);
#   4. the tests again under AddressSanitizer + UndefinedBehaviorSanitizer (the asan preset; scripts/asan.sh);
#   5. each libFuzzer target for a bounded time (scripts/fuzz.sh; clang);
#   6. GCC 11 (Ubuntu 22.04's compiler): the library and the golden programs built with g++-11,
#      every golden image identical byte for byte (scripts/golden_build.sh); and that library
#      installed, the course kit's graders built against it with g++-11 as grade.sh builds them on
#      Gradescope, grading every reference and stub as step 1's graders do (scripts/course_compilers.sh);
#   7. clang + libc++ (macOS's toolchain): the library compiled syntax only, on Glass's portable
#      lane type (scripts/libcxx_check.sh); and that type's golden images under g++, identical.
# `bash scripts/test.sh --quick` runs step 1 only (the edit-compile-test loop).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
step() { echo "== $1 (after ${SECONDS} s)"; }
step "1/7 tests (Release)"
ctest --preset release
[ "${1:-}" = "--quick" ] && exit 0
step "2/7 the installed package and a consumer project"
bash scripts/consumer.sh build/release  # installs the tree step 1 tested
step "3/7 Debug equals Release"
bash scripts/debug_equals_release.sh --release-rendered  # step 1 rendered the Release golden scenes
step "4/7 tests under AddressSanitizer + UBSan"
bash scripts/asan.sh  # the asan preset's build, each test program run once (ctest's one process a test is slow under ASan)
step "5/7 fuzzing"
if [ -f scripts/fuzz.sh ]; then bash scripts/fuzz.sh "${GLASS_FUZZ_SECONDS:-12}"; else echo "(no fuzzers yet)"; fi
step "6/7 GCC 11: the golden images, and the course kit's grading"
bash scripts/golden_build.sh gcc11 -DCMAKE_CXX_COMPILER=g++-11
cmake --install build/gcc11 --prefix build/gcc11/install >/dev/null
GLASS_PREFIX=build/gcc11/install bash scripts/course_compilers.sh g++-11
step "7/7 clang + libc++, and the portable lane type's golden images"
bash scripts/libcxx_check.sh
bash scripts/golden_build.sh portable -DGLASS_LANES=portable
echo "== whole suite passed in ${SECONDS} s"
