#!/usr/bin/env bash
# What accuracy costs in time (examples/08_accuracy_cost): set up and build as the quick start
# does, then measure every accuracy knob and write out/accuracy/ (report.md, report.csv,
# tradeoff.png, and per knob the images, difference heat maps and a contact sheet).
# Arguments go to the program: --runs N (timed runs per setting, default 5), --size WxH
# (default 640x360), --fast (the test suite's small mode). About 4 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cmake --build --preset release --target accuracy_cost
build/release/examples/accuracy_cost out "$@"
