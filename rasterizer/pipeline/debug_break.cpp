#include "debug_break.hpp"

#include <charconv>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string_view>

namespace glass::detail {

namespace {

// One non-negative decimal integer, the whole of `s`: no sign, no spaces, no other text.
bool parse_coordinate(std::string_view s, int& out) {
  if (s.empty() || s.size() > 9) return false;  // 9 digits: no overflow, far beyond any viewport
  for (const char c : s)
    if (c < '0' || c > '9') return false;
  std::from_chars(s.data(), s.data() + s.size(), out);
  return true;
}

// GLASS_BREAK_AT="X,Y", strictly: "160,120" breaks at pixel (160, 120); anything else is
// reported once and leaves breaking off, so a typo never silently stops at the wrong pixel.
BreakAt read_break_at() {
  const char* value = std::getenv("GLASS_BREAK_AT");
  if (!value) return {};
  const std::string_view s(value);
  const std::size_t comma = s.find(',');
  BreakAt at;
  if (comma != std::string_view::npos && parse_coordinate(s.substr(0, comma), at.x) &&
      parse_coordinate(s.substr(comma + 1), at.y))
    return at;
  std::string message = "glass: warning: GLASS_BREAK_AT='";
  message += s;
  message += "' is not X,Y (two non-negative integers, e.g. GLASS_BREAK_AT=160,120): not breaking\n";
  std::cerr << message;
  return {};
}

}  // namespace

const BreakAt break_at = read_break_at();

// On x86-64 an int3 instruction here, so the debugger stops in this frame (not three frames
// deep in libc's raise); continuing runs on after it. Elsewhere, raise() does the same job.
// Not inlined: a place to stop, and the frame `up` starts from.
[[gnu::noinline]] void break_here(int, int) {
#if defined(__x86_64__) || defined(__i386__)
  __asm__ volatile("int3");
#else
  std::raise(SIGTRAP);
#endif
}

}  // namespace glass::detail
