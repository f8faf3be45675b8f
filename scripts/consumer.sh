#!/usr/bin/env bash
# Glass as a course's repository uses it: build the library alone (Release; no tests, examples,
# benchmarks or tools), cmake --install it into a fresh prefix, then configure, build and test
# examples/autograder, a standalone project that finds it with find_package(glass) through
# CMAKE_PREFIX_PATH. Proves the installed package is complete: headers, glass::glass and its
# dependencies, GLM_FORCE_DEPTH_ZERO_TO_ONE and -ffp-contract=off. Then grades hand-ins of the
# course kit's assignment 1 against the same install, as an instructor would: with
# course/grade.sh, and through Gradescope's entry point, course/gradescope/run_autograder.
#
#   bash scripts/consumer.sh [built-tree]   # needs what scripts/setup.sh installs; about a minute on 2 cores
#   (with a tree already built, e.g. build/release, it installs that instead of building the library again)
#
# Everything goes under build/consumer/ (GLASS_CONSUMER_DIR to change it): glass/ (the library's
# build), install/ (the prefix), autograder/ (the consumer's build), course/ and grades/ (the
# graders' build and their reports). Exits non-zero on any failure.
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
      -DGLASS_BUILD_EXAMPLES=OFF -DGLASS_BUILD_BENCHMARKS=OFF -DGLASS_BUILD_TOOLS=OFF -DGLASS_BUILD_FUZZERS=OFF \
      -DGLASS_BUILD_COURSE=OFF >/dev/null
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

echo "consumer: 4. grade hand-ins of course/01_coverage with course/grade.sh against it, and through Gradescope's run_autograder"
export GLASS_PREFIX="$dir/install" COURSE_BUILD="$dir/course"
rm -rf "${dir:?}/course" "${dir:?}/grades"
run bash course/grade.sh 01_coverage tests/course/01_coverage_solution.cpp --json "$dir/grades/reference.json" \
    --out "$dir/grades/reference" >"$dir/grades.log" || { cat "$dir/grades.log"; echo "consumer: the reference lost points"; exit 1; }
if bash course/grade.sh 01_coverage course/01_coverage/student.cpp --out "$dir/grades/stub" >"$dir/grades.log"; then
  cat "$dir/grades.log"; echo "consumer: grade.sh gave the stub full marks"; exit 1
fi
printf '#include "coverage.hpp"\nnamespace student { int edge_function( }\n' >"$dir/grades/broken.cpp"
if bash course/grade.sh 01_coverage "$dir/grades/broken.cpp" --json "$dir/grades/broken.json" >"$dir/grades.log"; then
  echo "consumer: grade.sh passed a file that does not compile"; exit 1
fi
grep -q "does not compile" "$dir/grades.log" || { cat "$dir/grades.log"; echo "consumer: no compile error reported"; exit 1; }
mkdir -p "$dir/grades/autograder/submission"
cp tests/course/01_coverage_solution.cpp "$dir/grades/autograder/submission/student.cpp"
AUTOGRADER_ROOT="$dir/grades/autograder" GLASS_SOURCE="$PWD" ASSIGNMENT=01_coverage \
  run bash course/gradescope/run_autograder >"$dir/grades.log"
python3 - "$dir/grades/reference.json" "$dir/grades/broken.json" "$dir/grades/autograder/results/results.json" <<'PY'
import json, sys
reference, broken, gradescope = (json.load(open(p)) for p in sys.argv[1:])
full = sum(t["max_score"] for t in reference["tests"])
assert full > 0 and reference["score"] == full, f"grade.sh: the reference scored {reference['score']} of {full}"
assert broken["score"] == 0 and "does not compile" in broken["output"], "grade.sh: the broken file's results.json"
assert gradescope["score"] == full and all(t["status"] == "passed" for t in gradescope["tests"]), \
    f"run_autograder: the reference scored {gradescope['score']} of {full}"
print(f"consumer: grade.sh and run_autograder give the reference {full:g}/{full:g}, the stub less, a broken file 0")
PY
