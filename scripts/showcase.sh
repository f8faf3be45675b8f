#!/usr/bin/env bash
# Quick start, command 1: set up, build, and render the default showcase into out/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cmake --build --preset release --target showcase
# The glass command's built-in showcase (every shading model in one scene), and the example scene files.
build/release/tools/glass render -o out/showcase.png
for scene in examples/scenes/*.json; do
  build/release/tools/glass render "$scene" -o "out/scene_$(basename "${scene%.json}").png" --quiet
done
# The gallery: real assets from Debian's assimp-testmodels, as their authors made them (each scene
# writes out/gallery/<name>.png).
for scene in examples/gallery/*.json; do
  build/release/tools/glass render "$scene" --quiet
done
echo "showcase: images in $(pwd)/out/"
