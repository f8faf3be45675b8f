#!/usr/bin/env bash
# Makes the autograder zip a course uploads to Gradescope for one assignment:
#
#   bash course/gradescope/make_bundle.sh 01_coverage autograder_01_coverage.zip [--hidden-seed N]
#
# The zip holds setup.sh and run_autograder at its top level, `assignment` (the folder's name),
# `hidden_seed` (the hidden checks' secret: N, or 64 bits this script draws from /dev/urandom; keep
# the zip from students, and make a new one for another term: after the due date Gradescope shows
# the hidden checks' failing cases) and glass/: the library's sources (CMakeLists.txt, cmake/, rasterizer/), the course kit's
# grader (course/CMakeLists.txt, course/grade.sh, course/grader/) and that assignment's folder.
# Nothing else of the repository: no reference solutions, no suite, no examples or images. It
# lists what it put in, and fails if any of it is a reference solution or a test.
set -euo pipefail
course="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
root="$(dirname "$course")"
usage() { echo "usage: bash course/gradescope/make_bundle.sh NN_name out.zip [--hidden-seed N]" >&2; exit 2; }
[ $# -eq 2 ] || [ $# -eq 4 ] || usage
assignment="$1"
if [ $# -eq 4 ]; then
  [ "$3" = "--hidden-seed" ] || usage
  # A number, as the grader reads it (decimal or 0x hex).
  [[ "$4" =~ ^([0-9]+|0[xX][0-9a-fA-F]+)$ ]] || { echo "make_bundle.sh: '$4' is not a hidden seed (a number, decimal or 0x hex)" >&2; exit 2; }
  seed="$4"
else
  seed="$(od -An -N8 -tu8 /dev/urandom | tr -d ' ')"
fi
[ -f "$course/$assignment/grader.cpp" ] || { echo "make_bundle.sh: no assignment '$assignment'" >&2; exit 2; }
out="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"
stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT
paths=(CMakeLists.txt cmake rasterizer course/CMakeLists.txt course/grade.sh course/grader "course/$assignment")
mkdir -p "$stage/glass"
(cd "$root" && tar cf - --exclude='*.orig' --exclude='*~' "${paths[@]}") | (cd "$stage/glass" && tar xf -)
cp "$course/gradescope/setup.sh" "$course/gradescope/run_autograder" "$stage/"
echo "$assignment" >"$stage/assignment"
(umask 077 && echo "$seed" >"$stage/hidden_seed")
if found="$(cd "$stage" && find . -name '*_solution*' -o -path '*/tests/*' -o -name 'check_grader.py' | head -5)" && [ -n "$found" ]; then
  echo "make_bundle.sh: refusing to ship the answer key: $found" >&2
  exit 1
fi
rm -f "$out"
(cd "$stage" && python3 -c 'import os, sys, zipfile
with zipfile.ZipFile(sys.argv[1], "w", zipfile.ZIP_DEFLATED) as z:
    for d, _, files in os.walk("."):
        for f in sorted(files):
            p = os.path.join(d, f)
            z.write(p, os.path.relpath(p, "."))' "$out")
echo "make_bundle.sh: $out: $(cd "$stage" && find . -type f | wc -l) files (setup.sh, run_autograder, assignment, hidden_seed, glass/: ${paths[*]})"
