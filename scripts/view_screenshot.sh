#!/usr/bin/env bash
# The README's picture of glass view's window: the showcase at 960x540, orbited and switched
# to Gouraud shading, read back from the window under Xvfb (the script's `grab`, tools/glass/view.hpp).
#   bash scripts/view_screenshot.sh      (after scripts/setup.sh; writes images/readme/view_window.png)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cmake --build --preset release --target glass_cli
script=$(mktemp)
trap 'rm -f "$script"' EXIT
printf '%s\n' "drag -35 12" "key m" "key m" "key m" "grab images/readme/view_window.png" "quit" >"$script"
xvfb-run -a build/release/tools/glass view --size 960x540 --script "$script"
