#!/usr/bin/env bash
# Glass as a course's repository uses it: build the library alone (Release; no tests, examples,
# benchmarks or tools), cmake --install it into a fresh prefix, then configure, build and test
# examples/autograder, a standalone project that finds it with find_package(glass) through
# CMAKE_PREFIX_PATH. Proves the installed package is complete: headers, glass::glass and its
# dependencies, GLM_FORCE_DEPTH_ZERO_TO_ONE and -ffp-contract=off. Then grades hand-ins of the
# course kit's assignment 1 against the same install, as an instructor would: with
# course/grade.sh and through Gradescope's entry point, course/gradescope/run_autograder, both in
# the layout of the zip course/gradescope/make_bundle.sh makes (which must hold no reference):
# the reference (full marks), the stub copied over it with an older timestamp (regraded: 0), a
# file that does not compile, a misspelled function (the linker's message names it), the
# reference #included as the submission (not in the zip), and a setup without a compiler (fails,
# and says so in every later results.json).
#
#   bash scripts/consumer.sh [built-tree]   # needs what scripts/setup.sh installs; about a minute on 2 cores
#   (with a tree already built, e.g. build/release, it installs that instead of building the library again)
#
# Everything goes under build/consumer/ (GLASS_CONSUMER_DIR to change it): glass/ (the library's
# build), install/ (the prefix), autograder/ (the consumer's build), grades/ (the autograder zip,
# its layout with the graders' build, and the reports). Exits non-zero on any failure.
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
export GLASS_PREFIX="$dir/install"
rm -rf "${dir:?}/course" "${dir:?}/grades"
mkdir -p "$dir/grades"
grades="$dir/grades"
# expect WHAT STATUS command...: the command must exit STATUS (its output in $grades/last.log).
expect() {
  local what="$1" want="$2" got=0
  shift 2
  "$@" >"$grades/last.log" 2>&1 || got=$?
  [ "$got" = "$want" ] || { cat "$grades/last.log"; echo "consumer: $what: exit $got, not $want"; exit 1; }
}
says() { grep -qF -- "$2" "$grades/last.log" || { cat "$grades/last.log"; echo "consumer: $1: the report does not say '$2'"; exit 1; }; }
# The autograder zip: no reference solution, no suite. Everything below grades in its layout,
# with its own grade.sh and one graders' build (Gradescope's: $auto/course-build).
expect "make_bundle.sh" 0 bash course/gradescope/make_bundle.sh 01_coverage "$grades/autograder.zip"
auto="$grades/autograder"
mkdir -p "$auto/source" "$auto/submission"
python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' "$grades/autograder.zip" "$auto/source"
if (cd "$auto/source" && find . -name '*_solution*' -o -path '*/tests/*' -o -path '*/examples/*' | grep .); then
  echo "consumer: the autograder zip holds the answer key or the suite"; exit 1
fi
grade="$auto/source/glass/course/grade.sh"
export COURSE_BUILD="$auto/course-build"
AUTOGRADER_ROOT="$auto" expect "run_autograder --setup-only in the zip's layout" 0 bash "$auto/source/run_autograder" --setup-only
cp tests/course/01_coverage_solution.cpp "$auto/submission/student.cpp"
# Gradescope copies run_autograder to /autograder/run_autograder: the zip's files are then in source/.
cp "$auto/source/run_autograder" "$auto/run_autograder"
AUTOGRADER_ROOT="$auto" expect "run_autograder, the reference" 0 bash "$auto/run_autograder"
cp "$auto/results/results.json" "$grades/gradescope.json"
cp "$grades/last.log" "$grades/gradescope.log"
# An older file copied over a graded one (an older timestamp too) is graded, not the old object.
cp course/01_coverage/student.cpp "$auto/submission/student.cpp"
touch -d '2001-01-01' "$auto/submission/student.cpp"
expect "grade.sh, the stub copied over the graded reference with an older timestamp" 1 \
  bash "$grade" 01_coverage "$auto/submission/student.cpp" --out "$grades/stale"
says "the stale stub" "Score: 0/17"
printf '#include "coverage.hpp"\nnamespace student { int edge_function( }\n' >"$grades/broken.cpp"
expect "grade.sh, a file that does not compile" 1 bash "$grade" 01_coverage "$grades/broken.cpp" --json "$grades/broken.json" --out "$grades/broken"
says "a file that does not compile" "does not compile"
# A link error (a misspelled function) names the missing function, not only ld's last line.
sed 's/bool is_top_left(Point a, Point b)/bool is_top_lefft(Point a, Point b)/' tests/course/01_coverage_solution.cpp >"$grades/misspelled.cpp"
expect "grade.sh, a misspelled function" 1 bash "$grade" 01_coverage "$grades/misspelled.cpp" --out "$grades/misspelled"
says "a misspelled function" "undefined reference to \`student::is_top_left"
# The reference included as the whole submission, as from a clone's course/01_coverage/: not there.
printf '#include "../../tests/course/01_coverage_solution.cpp"\n' >"$auto/submission/student.cpp"
AUTOGRADER_ROOT="$auto" expect "run_autograder, the reference included" 0 bash "$auto/source/run_autograder"
cp "$auto/results/results.json" "$grades/included.json"
# A failed setup (no working compiler) fails loudly: non-zero, and the grading runs say why.
mkdir -p "$grades/nocompiler/submission" && cp tests/course/01_coverage_solution.cpp "$grades/nocompiler/submission/student.cpp"
CXX=/usr/bin/false AUTOGRADER_ROOT="$grades/nocompiler" GLASS_SOURCE="$auto/source/glass" COURSE_BUILD="$grades/nocompiler/course-build" \
  expect "run_autograder --setup-only without a compiler" 1 bash "$auto/source/run_autograder" --setup-only
says "run_autograder --setup-only without a compiler" "the graders' build did not configure"
AUTOGRADER_ROOT="$grades/nocompiler" GLASS_SOURCE="$auto/source/glass" \
  expect "run_autograder after a failed setup" 1 bash "$auto/source/run_autograder"
python3 - "$grades/broken.json" "$grades/gradescope.json" "$grades/included.json" \
  "$grades/nocompiler/results/results.json" "$auto/source/hidden_seed" "$grades/gradescope.log" <<'PY'
import json, sys
broken, gradescope, included, nosetup = (json.load(open(p)) for p in sys.argv[1:5])
full = sum(t["max_score"] for t in gradescope["tests"])
assert broken["score"] == 0 and "does not compile" in broken["output"], "grade.sh: the broken file's results.json"
assert gradescope["score"] == full and all(t["status"] == "passed" for t in gradescope["tests"]), \
    f"run_autograder: the reference scored {gradescope['score']} of {full}"
assert gradescope["stdout_visibility"] == "hidden", "run_autograder: the student's output is visible"
assert all(t["visibility"] == ("after_due_date" if t["name"].endswith("_hidden") else "visible") and t["number"]
           and t["execution_time"] >= 0 for t in gradescope["tests"]), "run_autograder: the checks' visibility"
hidden = [t for t in gradescope["tests"] if t["name"].endswith("_hidden")]
assert hidden and all("the instructor's seed" in t["output"] for t in hidden), \
    "run_autograder: the hidden checks' cases do not come from the zip's hidden_seed"
seed = open(sys.argv[5]).read().strip()
assert seed not in json.dumps(gradescope) and seed not in open(sys.argv[6]).read(), "the zip's hidden seed was shown"
assert included["score"] == 0 and "No such file" in included["output"], \
    f"run_autograder: including the reference scored {included['score']}: {included['output'][:300]}"
assert nosetup["score"] == 0 and "not set up" in nosetup["output"] and "did not configure" in nosetup["output"], \
    "run_autograder after a failed setup: " + str(nosetup)
print(f"consumer: grade.sh and run_autograder give the reference {full:g}/{full:g}, the stub (older or not) 0, "
      "a broken or misspelled file 0 with the compiler's or linker's message; a failed setup exits 1 and says so; "
      "the zip holds no reference, and including it does not compile")
PY
