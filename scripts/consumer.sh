#!/usr/bin/env bash
# Glass as a course's repository uses it: build the library alone (Release; no tests, examples,
# benchmarks or tools), cmake --install it into a fresh prefix, then configure, build and test
# examples/autograder, a standalone project that finds it with find_package(glass) through
# CMAKE_PREFIX_PATH. Proves the installed package is complete: headers, glass::glass and its
# dependencies, GLM_FORCE_DEPTH_ZERO_TO_ONE and -ffp-contract=off.
#
#   bash scripts/consumer.sh [built-tree]   # needs what scripts/setup.sh installs; about a minute on 2 cores
#   (with a tree already built, e.g. build/release, it installs that instead of building the library again)
#
# Everything goes under build/consumer/ (GLASS_CONSUMER_DIR to change it): glass/ (the library's
# build), install/ (the prefix), autograder/ (the consumer's build). Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
dir="${GLASS_CONSUMER_DIR:-build/consumer}"
mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"
werror="${GLASS_WERROR:-OFF}"
[ -n "$werror" ] || werror=OFF
run() { echo "consumer: $*"; "$@"; }

built="${1:-}"  # an already-built Glass tree to install (scripts/test.sh passes build/release)
if [ -z "$built" ]; then
  echo "consumer: 1. build the glass library alone (Release) in $dir/glass"
  run cmake -S . -B "$dir/glass" -DCMAKE_BUILD_TYPE=Release -DGLASS_WERROR="$werror" -DGLASS_BUILD_TESTS=OFF \
      -DGLASS_BUILD_EXAMPLES=OFF -DGLASS_BUILD_BENCHMARKS=OFF -DGLASS_BUILD_TOOLS=OFF -DGLASS_BUILD_FUZZERS=OFF >/dev/null
  run cmake --build "$dir/glass" --parallel 2
  built="$dir/glass"
else
  echo "consumer: 1. use the Glass already built in $built"
fi

echo "consumer: 2. install it into $dir/install (emptied first)"
rm -rf "${dir:?}/install"
run cmake --install "$built" --prefix "$dir/install" >/dev/null
echo "consumer: installed $(find "$dir/install" -type f | wc -l) files: $(cd "$dir/install" && echo lib/*.a lib/cmake/glass/*.cmake)"

echo "consumer: 3. configure, build and test examples/autograder against it (find_package(glass))"
rm -rf "${dir:?}/autograder"
run cmake -S examples/autograder -B "$dir/autograder" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$dir/install" \
    -DAUTOGRADER_WERROR="$werror"
run cmake --build "$dir/autograder" --parallel 2
run ctest --test-dir "$dir/autograder" --output-on-failure
echo "consumer: the installed package builds and passes the autograder's tests"
