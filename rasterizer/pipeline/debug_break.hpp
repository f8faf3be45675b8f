// Stopping in a debugger at one pixel. Run a program with GLASS_BREAK_AT=X,Y and Glass raises
// SIGTRAP just before the fragment shader runs for pixel (X, Y): under gdb it stops there,
// two `up`s from process_fragment, the shader's caller (or `glass-fragment`, tools/gdb/glass_printers.py) (docs/debugging.md: "Stepping through a pixel in gdb").
// Without the variable the check is one load and compare per fragment.
#pragma once

namespace glass {
namespace detail {
struct BreakAt {
  int x = -1, y = -1;  // -1: off
};
extern const BreakAt break_at;  // read from GLASS_BREAK_AT once, at start-up
void break_here(int x, int y);  // raises SIGTRAP (defined out of line, so gdb has a place to stop)
}  // namespace detail

inline void break_if_requested(int x, int y) {
  if (detail::break_at.x >= 0) [[unlikely]]
    if (x == detail::break_at.x && y == detail::break_at.y) detail::break_here(x, y);
}

}  // namespace glass
