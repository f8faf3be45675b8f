#!/usr/bin/env bash
# Quick start, command 1: set up, build, and render the default showcase into out/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cmake --build --preset release --target showcase
echo "showcase: images in $(pwd)/out/"
