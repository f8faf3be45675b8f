#!/usr/bin/env bash
# Gradescope's setup script (their "Manual Docker configuration": an autograder zip holding
# setup.sh and run_autograder at its top level). Make the zip with make_bundle.sh: it holds these
# two files, the assignment's name, and glass/ with only what grading needs (the library's
# sources, the course kit's grader and the assignment's folder; no reference solutions, no tests).
#
# This installs what grading needs and nothing else (a C++20 compiler, CMake, the library's
# dependencies; not clang, mkdocs, Xvfb or test models), installs Glass's library alone, and
# builds the assignment's grader once, so that grading a hand-in compiles only the student's file.
# Base images: Ubuntu 22.04 and 24.04 (Gradescope's), Debian 12 (Glass's own). Anything that
# fails stops it with a non-zero status and its reason, kept in /autograder/setup_failed.txt, which
# run_autograder then puts in every hand-in's results.json instead of a silent 0.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
root="${AUTOGRADER_ROOT:-/autograder}"
fail() {
  echo "setup.sh: $*" >&2
  mkdir -p "$root" && echo "setup.sh: $*" >"$root/setup_failed.txt"
  exit 1
}
[ -r /etc/os-release ] || fail "no /etc/os-release: which base image is this?"
. /etc/os-release
# Each image's own g++ and CMake: GCC 11 builds Glass and its graders and grades as GCC 12 does
# (Debian's g++-11, scripts/course_compilers.sh), and the library and the graders ask CMake 3.22,
# 22.04's (the presets ask more, and grading does not use them).
case "${ID}:${VERSION_ID}" in
  debian:12)    compiler=g++ ;;  # GCC 12, CMake 3.25
  ubuntu:22.04) compiler=g++ ;;  # GCC 11, CMake 3.22
  ubuntu:24.04) compiler=g++ ;;  # GCC 13, CMake 3.28
  *) fail "base image ${PRETTY_NAME:-unknown} is not one this setup knows (Ubuntu 22.04 or 24.04, Debian 12)" ;;
esac
packages=("$compiler" cmake make pkg-config python3 ca-certificates
          libglm-dev libopenimageio-dev libtinyobjloader-dev libtinygltf-dev libmeshoptimizer-dev nlohmann-json3-dev)
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq || fail "apt-get update failed"
missing=()
for p in "${packages[@]}"; do apt-cache show "$p" >/dev/null 2>&1 || missing+=("$p"); done
((${#missing[@]} == 0)) || fail "${PRETTY_NAME} has no package named: ${missing[*]}"
apt-get install -y -qq --no-install-recommends "${packages[@]}" || fail "apt-get install ${packages[*]} failed"
echo "export CXX=\"$(command -v "$compiler")\"" >grader.env  # run_autograder reads it
# The hidden checks' secret (make_bundle.sh's): root's alone; the student's code runs as nobody.
if [ -f hidden_seed ]; then chmod 600 hidden_seed || fail "cannot make hidden_seed root's alone"; fi
. ./grader.env
cmake --version | head -1
"$CXX" --version | head -1
bash ./run_autograder --setup-only || fail "run_autograder --setup-only failed (see above)"
