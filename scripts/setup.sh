#!/usr/bin/env bash
# Installs what a fresh Debian 12 machine is missing, then configures and builds Glass
# (Release) into build/release. Called by showcase.sh and test.sh; safe to run again.
#   bash scripts/setup.sh                  # everything: the library, tools, examples, tests, benchmarks
#   bash scripts/setup.sh TARGET...        # only those targets (showcase.sh builds what it draws)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(g++ cmake make pkg-config libglm-dev libopenimageio-dev libgtest-dev libbenchmark-dev libtinyobjloader-dev libtinygltf-dev libmeshoptimizer-dev nlohmann-json3-dev libcli11-dev gdb
          fonts-dejavu-core clang libclang-rt-14-dev
          g++-11 libc++-dev libc++abi-dev  # the suite's GCC 11 build and its clang + libc++ check (steps 6 and 7)
          dpkg-dev  # apt-get source (scripts/debian_source.sh)
          libegl-dev libopengl-dev libgl1-mesa-dri libegl-mesa0  # Mesa's llvmpipe, for benchmarks/llvmpipe_compare
          libsdl2-dev libimgui-dev xvfb xauth  # glass view's window (tools/glass/view.hpp), and a virtual display for its test
          mkdocs  # the documentation site (docs/, mkdocs.yml), built --strict by the test suite
          assimp-testmodels  # the gallery's real assets (examples/gallery/, credited in images/README.md)
          python3)  # course/grade.sh and the suite's checks of the course kit's graders (tests/course/)
# The suite's aarch64 build, cross-compiled and run under qemu (step 8), from x86-64.
if [ "$(uname -m)" = x86_64 ]; then packages+=(g++-aarch64-linux-gnu qemu-user); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# CI treats warnings as errors; so may you: GLASS_WERROR=ON bash scripts/test.sh
if [ "${CI:-}" = "true" ]; then export GLASS_WERROR=ON; fi
# Where Debian's libmeshoptimizer may hold fused multiply-adds (every machine but x86-64, whose
# baseline has no FMA: aarch64's has 130, which change an image), its simplifier is compiled from
# Debian's source package under Glass's float rules instead (CMakeLists.txt, GLASS_MESHOPTIMIZER_SOURCE).
cmake_args=()
[ "$(uname -m)" = x86_64 ] || cmake_args+=(-DGLASS_MESHOPTIMIZER_SOURCE="$(bash scripts/debian_source.sh meshoptimizer)")
cmake --preset release "${cmake_args[@]}" >/dev/null
if (($#)); then
  cmake --build --preset release --target "$@"
else
  cmake --build --preset release
fi
