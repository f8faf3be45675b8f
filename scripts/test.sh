#!/usr/bin/env bash
# Quick start, command 2: set up, build, and run the whole test suite:
#   1. the tests, Release build (ctest --preset release);
#   2. the installed package: the library installed (cmake --install) and examples/autograder,
#      a course's own project, built against it with find_package(glass) and tested
#      (scripts/consumer.sh, installing the build step 1 tested);
#   3. Debug equals Release: the golden scenes rendered by a Debug (-O0) build, byte for byte
#      the Release renders (scripts/debug_equals_release.sh);
#   4. the tests again under AddressSanitizer + UndefinedBehaviorSanitizer (the asan preset; scripts/asan.sh);
#   5. each libFuzzer target for a bounded time (scripts/fuzz.sh; clang).
# `bash scripts/test.sh --quick` runs step 1 only (the edit-compile-test loop).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
step() { echo "== $1 (after ${SECONDS} s)"; }
step "1/5 tests (Release)"
ctest --preset release
[ "${1:-}" = "--quick" ] && exit 0
step "2/5 the installed package and a consumer project"
bash scripts/consumer.sh build/release  # installs the tree step 1 tested
step "3/5 Debug equals Release"
bash scripts/debug_equals_release.sh --release-rendered  # step 1 rendered the Release golden scenes
step "4/5 tests under AddressSanitizer + UBSan"
bash scripts/asan.sh  # the asan preset's build, each test program run once (ctest's one process a test is slow under ASan)
step "5/5 fuzzing"
if [ -f scripts/fuzz.sh ]; then bash scripts/fuzz.sh "${GLASS_FUZZ_SECONDS:-12}"; else echo "(no fuzzers yet)"; fi
echo "== whole suite passed in ${SECONDS} s"
