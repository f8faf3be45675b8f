#!/usr/bin/env bash
# Grades one hand-in with one command:
#
#   bash course/grade.sh 01_coverage path/to/student.cpp [--json results.json] [--out DIR] [--time-limit S]
#                        [--hidden-seed-file FILE]
#   bash course/grade.sh --build-only 01_coverage     # install Glass and build the grader (Gradescope's setup)
#
# builds the assignment's grader and, from that file, the student's program, and runs the grader
# (the report on stdout; with --json, Gradescope's results.json too). The student's code runs only
# in the grader's child processes (course/grader/grader.hpp), with the Glass tree, the install and
# the build covered for it where the grader may (root). The exit status: 0 for full marks, 1
# otherwise (a file that does not compile or link gets 0 points, the compiler's or the linker's
# messages, and with --json a results.json that says so), 2 for a bad command line, 3 when the
# grader itself cannot be built (Glass's install, the compiler, CMake: not the student's fault).
#
# The hidden checks' cases come from the number in FILE (the autograder zip's hidden_seed), else
# from one the grader draws for this run; this report says only whether each hidden check passed.
#
# The graders build against an installed Glass: GLASS_PREFIX (default build/glass-install in
# this repository, installed here from this tree the first time, about 5 minutes on 2 cores,
# built in GLASS_LIBRARY_BUILD, default build/glass-library, with CXX if set).
# The graders' build goes to COURSE_BUILD (default build/course); later hand-ins take seconds.
# The student's file is copied into the build (only when its content changed, whatever its
# timestamp), so an older file copied over a graded one is compiled again.
set -euo pipefail
course="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$course")"
usage() { echo "usage: bash course/grade.sh NN_name student.cpp [--json results.json] [--out DIR] [--time-limit S] [--hidden-seed-file FILE]" >&2
          echo "       bash course/grade.sh --build-only NN_name" >&2; exit 2; }
build_only=""
if [ "${1:-}" = "--build-only" ]; then build_only=1; shift; fi
[ $# -ge 1 ] || usage
assignment="$1"
[ -f "$course/$assignment/grader.cpp" ] || { echo "grade.sh: no assignment '$assignment' (one of: $(cd "$course" && ls -d [0-9]*_* | tr '\n' ' '))" >&2; exit 2; }
if [ -n "$build_only" ]; then
  submission="$course/$assignment/student.cpp"
  shift
else
  [ $# -ge 2 ] || usage
  [ -f "$2" ] || { echo "grade.sh: $2: no such file" >&2; exit 2; }
  submission="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"
  shift 2
fi
json=""
args=("$@")
for ((i = 0; i < ${#args[@]}; ++i)); do [ "${args[i]}" = "--json" ] && json="${args[i + 1]:-}"; done

log="$(mktemp)"
trap 'rm -f "$log"' EXIT
# The grader cannot be built: say why (stderr, and results.json with --json), exit 3.
setup_failed() {
  echo "grade.sh: $1; the messages:" >&2
  tail -30 "$log" >&2
  if [ -n "$json" ]; then
    mkdir -p "$(dirname "$json")"
    python3 -c 'import json, sys; json.dump({"score": 0, "output": "The autograder could not be built (not your fault; tell your instructor): " + sys.argv[1] + "\n" + open(sys.argv[2]).read()[-4000:], "tests": []}, open(sys.argv[3], "w"), indent=2)' "$1" "$log" "$json"
  fi
  exit 3
}

prefix="${GLASS_PREFIX:-$root/build/glass-install}"
library="${GLASS_LIBRARY_BUILD:-$root/build/glass-library}"
if [ ! -f "$prefix/lib/cmake/glass/glassConfig.cmake" ]; then
  echo "grade.sh: installing Glass (the library alone) into $prefix, once" >&2
  { cmake -S "$root" -B "$library" -DCMAKE_BUILD_TYPE=Release -DGLASS_BUILD_TESTS=OFF \
      -DGLASS_BUILD_EXAMPLES=OFF -DGLASS_BUILD_BENCHMARKS=OFF -DGLASS_BUILD_TOOLS=OFF -DGLASS_BUILD_COURSE=OFF &&
    cmake --build "$library" --parallel 2 &&
    cmake --install "$library" --prefix "$prefix"; } >"$log" 2>&1 || setup_failed "Glass's library did not build or install"
fi

build="${COURSE_BUILD:-$root/build/course}"
cmake -S "$course" -B "$build" -DCMAKE_PREFIX_PATH="$prefix" "-DCOURSE_SUBMISSION_$assignment=$submission" >"$log" 2>&1 ||
  setup_failed "the graders' build did not configure (cmake -S $course -B $build)"
cmake --build "$build" --target "course_$assignment" --parallel 2 >"$log" 2>&1 ||
  setup_failed "assignment $assignment's grader did not compile"
if [ -n "$build_only" ]; then  # the grader, and the stub's program
  cmake --build "$build" --target "grade_$assignment" --parallel 2 >"$log" 2>&1 ||
    setup_failed "assignment $assignment's grader did not build with its stub"
  echo "grade.sh: $build/grade_$assignment is built"
  exit 0
fi

if ! cmake --build "$build" --target "grade_${assignment}_student" --parallel 2 >"$log" 2>&1; then
  # The compiler's and the linker's messages, with the copy's path as the student knows it.
  staged="$build/submissions/grade_${assignment}_student/student.cpp"
  sed -i "s|$staged|$(basename "$submission")|g" "$log"
  echo "grade.sh: $submission does not compile or link with assignment $assignment's grader: 0 points. The messages:"
  grep -E "error|warning: |note: |undefined reference|multiple definition|ld returned" "$log" | head -40 || tail -40 "$log"
  if [ -n "$json" ]; then
    mkdir -p "$(dirname "$json")"
    python3 -c 'import json, sys; json.dump({"score": 0, "output": "Your file does not compile or link:\n" + open(sys.argv[1]).read()[-6000:], "stdout_visibility": "hidden", "tests": []}, open(sys.argv[2], "w"), indent=2)' "$log" "$json"
  fi
  exit 1
fi
cmake --build "$build" --target "grade_$assignment" --parallel 2 >"$log" 2>&1 ||
  setup_failed "assignment $assignment's grader did not link"
exec "$build/grade_$assignment" --student "$build/grade_${assignment}_student" --hide "$root" --hide "$prefix" --hide "$build" "$@"
