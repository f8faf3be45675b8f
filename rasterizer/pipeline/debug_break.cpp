#include "debug_break.hpp"

#include <csignal>

namespace glass::detail {

// Placeholder: the GLASS_BREAK_AT parser comes with the gdb recipe.
const BreakAt break_at{};

void break_here(int, int) { std::raise(SIGTRAP); }

}  // namespace glass::detail
