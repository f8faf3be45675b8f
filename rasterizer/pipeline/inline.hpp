// GLASS_INLINE_FRAGMENT: the per-fragment path (process_fragment, make_fragment, the
// interpolation, shade_fragment and the rasterizer's call into them) inlined into the
// rasterizer's pixel loop in optimised builds: the edge values, barycentrics, depth and the
// shader's colour then stay in registers instead of being stored in pieces and reloaded whole
// (a store-forwarding stall per fragment), and what a shader does not read (a varying, the
// perspective weights) is not computed at all. Inlining changes no arithmetic
// (-ffp-contract=off). Unoptimised builds keep the calls, so a debugger sees process_fragment
// and make_fragment as frames of their own (the gdb recipe's glass-fragment).
#pragma once

#if defined(__OPTIMIZE__) && defined(__GNUC__)
#define GLASS_INLINE_FRAGMENT __attribute__((always_inline))
#else
#define GLASS_INLINE_FRAGMENT
#endif
