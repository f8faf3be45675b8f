#!/usr/bin/env bash
# The picture of glass view's window in docs/glass-view.md: the showcase at 960x540, a pixel of the Phong
# sphere's highlight clicked, the Pixel tab with its magnifier and history beside the image, read
# back from the window under Xvfb (the script's `grab_window`, tools/glass/view.hpp).
#   bash scripts/view_screenshot.sh      (after scripts/setup.sh; writes docs/images/view_window.png)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cmake --build --preset release --target glass_cli
script=$(mktemp)
trap 'rm -f "$script"' EXIT
# The window is 960 + 420 (the panel) wide: a virtual screen larger than xvfb-run's 1280x1024.
printf '%s\n' "click ${GLASS_VIEW_PIXEL:-637 236}" "grab_window docs/images/view_window.png" "quit" >"$script"
xvfb-run -a -s "-screen 0 1600x1200x24" build/release/tools/glass view --size 960x540 --script "$script"
