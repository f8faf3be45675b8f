#!/usr/bin/env bash
# The course kit's graders built by another compiler grade as the release build's do. Installs
# Glass with CXX the way grade.sh does on Gradescope (the library alone, then each assignment's
# grader and the hand-in), grades every assignment's reference solution and stub with one hidden
# seed, and compares each results.json with the one build/release's graders (the default compiler,
# GCC 12 on Debian 12) write for the same hand-in and seed: the same checks, scores, statuses and
# messages, first failing cases included; only the times may differ.
#
#   bash scripts/course_compilers.sh g++-11    (after building build/release's course targets)
#
# Writes into build/course-<compiler>/ (install, library, course: grade.sh's builds; the reports).
# GLASS_PREFIX, if set, is a Glass that compiler built and installed (scripts/test.sh's step 6
# installs build/gcc11's); otherwise grade.sh builds and installs the library there first.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cxx=${1:?usage: course_compilers.sh CXX}
dir="$PWD/build/course-$(basename "$cxx")"
release=build/release
prefix="$(realpath -m "${GLASS_PREFIX:-$dir/install}")"
mkdir -p "$dir"
seed="$dir/hidden_seed"
(umask 077 && echo 0x243f6a8885a308d3 >"$seed")
start=$SECONDS
assignments=(01_coverage 02_perspective 03_sampling 04_mipmaps 05_lighting 06_tangent_space)
for a in "${assignments[@]}"; do
  for who in reference stub; do
    if [ "$who" = reference ]; then file=tests/course/${a}_solution.cpp ours=$release/tests/grade_${a}_reference
    else file=course/$a/student.cpp ours=$release/course/grade_${a}_student; fi
    [ -x "$ours" ] || { echo "course_compilers: no $ours (build build/release's course targets first)" >&2; exit 1; }
    status=0
    CXX="$cxx" GLASS_PREFIX="$prefix" GLASS_LIBRARY_BUILD="$dir/library" COURSE_BUILD="$dir/course" \
      bash course/grade.sh "$a" "$file" --json "$dir/$a.$who.json" --out "$dir/out" --hidden-seed-file "$seed" \
      >"$dir/$a.$who.txt" 2>&1 || status=$?
    [ "$status" -le 1 ] || { cat "$dir/$a.$who.txt"; echo "course_compilers: grade.sh $a $file exited $status" >&2; exit 1; }
    status=0
    "$release/course/grade_$a" --student "$ours" --json "$dir/$a.$who.release.json" --out "$dir/out" \
      --hidden-seed-file "$seed" >"$dir/$a.$who.release.txt" 2>&1 || status=$?
    [ "$status" -le 1 ] || { cat "$dir/$a.$who.release.txt"; echo "course_compilers: $release's grade_$a exited $status" >&2; exit 1; }
  done
done
compiler="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$dir/course/CMakeCache.txt")"
python3 - "$dir" "$compiler" "$((SECONDS - start))" "${assignments[@]}" <<'PY'
import json, sys
dir, compiler, seconds, assignments = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
def load(path):  # all but the times
    doc = json.load(open(path))
    doc.pop("execution_time", None)
    for t in doc["tests"]:
        t.pop("execution_time", None)
    return doc
problems, summary = [], []
for a in assignments:
    for who in ("reference", "stub"):
        theirs, ours = load(f"{dir}/{a}.{who}.json"), load(f"{dir}/{a}.{who}.release.json")
        if theirs != ours:
            differ = [t["name"] for t, u in zip(theirs["tests"], ours["tests"]) if t != u]
            problems.append(f"{a} {who}: {compiler}'s results.json differs from build/release's (checks {differ or 'all'})")
        summary.append(f"{a} {who} {theirs['score']:g}/{sum(t['max_score'] for t in theirs['tests']):g}")
for p in problems:
    print("course_compilers: " + p, file=sys.stderr)
if problems:
    sys.exit(1)
print(f"course_compilers: {compiler} grades as build/release does, results.json for results.json "
      f"({len(summary)} hand-ins, times aside; {seconds} s): " + ", ".join(summary))
PY
