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
#      lane type (scripts/libcxx_check.sh); and that type's golden images under g++, identical;
#   8. aarch64: the library and the golden programs cross-built (g++-aarch64-linux-gnu, against
#      Debian's arm64 packages unpacked by scripts/arm64_sysroot.sh) and run under qemu-user,
#      every golden image identical byte for byte.
# `bash scripts/test.sh --quick` runs step 1 only (the edit-compile-test loop).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
step() { echo "== $1 (after ${SECONDS} s)"; }
step "1/8 tests (Release)"
ctest --preset release
[ "${1:-}" = "--quick" ] && exit 0
step "2/8 the installed package and a consumer project"
bash scripts/consumer.sh build/release  # installs the tree step 1 tested
step "3/8 Debug equals Release"
bash scripts/debug_equals_release.sh --release-rendered  # step 1 rendered the Release golden scenes
step "4/8 tests under AddressSanitizer + UBSan"
bash scripts/asan.sh  # the asan preset's build, each test program run once (ctest's one process a test is slow under ASan)
step "5/8 fuzzing"
if [ -f scripts/fuzz.sh ]; then bash scripts/fuzz.sh "${GLASS_FUZZ_SECONDS:-12}"; else echo "(no fuzzers yet)"; fi
step "6/8 GCC 11: the golden images, and the course kit's grading"
bash scripts/golden_build.sh gcc11 -DCMAKE_CXX_COMPILER=g++-11
cmake --install build/gcc11 --prefix build/gcc11/install >/dev/null
GLASS_PREFIX=build/gcc11/install bash scripts/course_compilers.sh g++-11
step "7/8 clang + libc++, and the portable lane type's golden images"
bash scripts/libcxx_check.sh
bash scripts/golden_build.sh portable -DGLASS_LANES=portable
step "8/8 aarch64 under qemu-user: the golden images"
if [ "$(uname -m)" = x86_64 ]; then
  sysroot=$(bash scripts/arm64_sysroot.sh)
  GLASS_RUN="qemu-aarch64 -L $sysroot" bash scripts/golden_build.sh aarch64 -DCMAKE_TOOLCHAIN_FILE="$PWD/cmake/aarch64-linux-gnu.cmake" \
    -DGLASS_ARM64_SYSROOT="$sysroot" -DGLASS_MESHOPTIMIZER_SOURCE="$(bash scripts/debian_source.sh meshoptimizer)"
else
  echo "(not x86-64: step 1 ran every test on this machine itself)"
fi
echo "== whole suite passed in ${SECONDS} s"
