#!/usr/bin/env bash
# Peak resident memory of one Phong-shaded 1920x1080 draw of a UV sphere of 400,000 and of
# 4,000,000 triangles (benchmarks/peak_memory.cpp), each in its own process, at 1 and 2
# threads. Needs the Release build (bash scripts/setup.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
program=build/release/benchmarks/glass_peak_memory
[[ -x $program ]] || cmake --build build/release --target glass_peak_memory -j"$(nproc)"
for triangles in 400000 4000000; do
  for threads in 1 2; do
    "$program" --triangles "$triangles" --threads "$threads"
  done
done
