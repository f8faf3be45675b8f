// GLASS_INLINE_FRAGMENT: the per-fragment path (process_fragment, fill_fragment, the
// interpolation, shade_fragment and the rasterizer's call into them) inlined into the
// rasterizer's pixel loop in optimised builds: the edge values, barycentrics, depth and the
// shader's colour then stay in registers instead of being stored in pieces and reloaded whole
// (a store-forwarding stall per fragment), and what a shader does not read (a varying, the
// perspective weights) is not computed at all. Inlining changes no arithmetic
// (-ffp-contract=off). Unoptimised builds keep the calls, so a debugger sees process_fragment
// and fill_fragment as frames of their own (the gdb recipe's glass-fragment).
#pragma once

//
// GLASS_FLATTEN_BLOCK: the wide path's block (process_block, wide_fragment.hpp) with every call
// inside it inlined, the shader's wide fragment() and its helpers included. GCC 12 leaves
// std::experimental::simd's fixed_size operators (an add, a multiply) as calls once a function
// grows past its inlining limits, and perf showed those calls as 40 % of a Blinn-Phong block.
#if defined(__OPTIMIZE__) && defined(__GNUC__)
#define GLASS_INLINE_FRAGMENT __attribute__((always_inline))
#define GLASS_FLATTEN_BLOCK __attribute__((flatten))
#else
#define GLASS_INLINE_FRAGMENT
#define GLASS_FLATTEN_BLOCK
#endif
