#!/usr/bin/env bash
# Quick start, command 1: set up, build, and render the default showcase into out/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# Only what it draws: the library, the examples (the showcase target runs each) and the glass
# command, not the tests or benchmarks (docs/instructors.md has each step's time).
bash scripts/setup.sh glass_cli showcase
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
