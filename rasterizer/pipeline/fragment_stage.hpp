// The fragment stage: from one rasterized pixel (process_fragment) or one 4x2 block of them
// (process_block) to the colour written. Both run the same steps in the same order, the
// interpolation and the shader being one source written over the lane type (interpolate.hpp,
// shader.hpp): screen barycentrics, depth, the depth test, the perspective weights, the
// varyings, the shader, the write. process_fragment is the specification and the code a
// student steps through; process_block gives each of its lanes process_fragment's bits.
#pragma once

#include <bit>
#include <cstdint>
#include <optional>

#include "../wide.hpp"
#include "counters.hpp"
#include "debug_break.hpp"
#include "depth.hpp"
#include "inline.hpp"
#include "interpolate.hpp"
#include "options.hpp"
#include "rasterize_quads.hpp"
#include "render_target.hpp"
#include "shader.hpp"
#include "stats.hpp"
#include "trace.hpp"
#include "trace_record.hpp"
#include "wide_fragment.hpp"

namespace glass {

// An optimisation barrier for one float (it stays a scalar in a register; no instruction).
inline void keep_scalar(float& v) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  asm("" : "+x"(v));
#elif defined(__GNUC__)
  asm("" : "+r"(v));
#else
  (void)v;
#endif
}

// Depth test, fragment shader, write: one covered pixel. The depth test runs first; the
// depth is written only for fragments the shader keeps, so testing early gives exactly
// GL's late-test result (a Glass shader cannot write depth). `trace` is null except for
// the traced pixel (trace.hpp), whose fragment is recorded step by step.
template <class Shader>
GLASS_INLINE_FRAGMENT inline void process_fragment(RenderTarget& target, const Shader& shader,
                                                  const Triangle<varying_count<varyings_of<Shader>>>& t, int x, int y,
                                                  const EdgeValues& e, const DrawOptions& options, bool depth_test,
                                                  std::uint32_t primitive_id, DrawStats& stats, FragmentTrace* trace) {
  ++stats.fragments_generated;
  const vec3 lambda = screen_barycentrics(t, e);
  const float depth = interpolate_depth(t, lambda);
  if (trace) [[unlikely]] {
    trace_coverage(*trace, t, e, lambda, depth, depth_test ? std::optional<float>(target.depth(x, y)) : std::nullopt,
                   options.interpolation);
    trace->quad = quad_coverage(t, x, y);
  }
  if (depth_test && !depth_passes(options.depth_compare, depth, target.depth(x, y))) {
    if (trace) [[unlikely]]
      trace->depth_passed = false;
    return;
  }
  ++stats.fragments_depth_passed;
  Fragment<varyings_of<Shader>> fragment;  // built in place (shader.hpp's fill_fragment says why)
  fill_fragment(fragment, t, x, y, depth, lambda, options.interpolation, primitive_id);
  ++stats.fragments_shaded;
  if (trace) [[unlikely]]
    trace_varyings(*trace, fragment);
  break_if_requested(x, y);  // GLASS_BREAK_AT=x,y: the debugger stops here, the shader one step on
  const std::optional<vec4> color = shade_fragment(shader, fragment, trace);
  if (!color) {
    ++stats.fragments_discarded;
    return;
  }
  // Component by component, each through an empty asm the compiler cannot see into, so it
  // cannot merge the four into one 16-byte load: a shader that is not inlined stores its
  // colour in pieces (an optional<vec4> returned in memory), and a 16-byte reload of those
  // stores waits for them to retire (a store-forwarding stall). perf showed it as most of a
  // flat-shaded fragment's time, and, once GCC had merged four plain component copies, as a
  // third of a student shader's fragment. An inlined shader's colour stays in registers.
  // The write: the floats as they are, or (an 8-bit target) encoded once (render_target.hpp).
  float r = color->r, g = color->g, b = color->b, a = color->a;
  keep_scalar(r), keep_scalar(g), keep_scalar(b), keep_scalar(a);
  if (target.color_format() == ColorFormat::rgba32f) [[likely]] {
    vec4& out = target.color_unchecked(x, y);
    out.r = r, out.g = g, out.b = b, out.a = a;
  } else {
    target.write_color(x, y, r, g, b, a);
  }
  if (depth_test && options.depth_write) target.depth(x, y) = depth;
  if (trace) [[unlikely]]
    trace->written = true;
}

// E_i at the 8 lanes, each converted int64 to float as screen_barycentrics converts it.
GLASS_INLINE_FRAGMENT inline WFloat edge_lanes(const QuadBlock& b, int i) {
  return WFloat([&](auto lane) { return float(b.edge[std::size_t(i)][lane]); });
}

// An 8-bit target's block write (RenderTarget::write_srgb8_block: 8 lanes encoded at once, each
// as process_fragment's write), and the depths. Never inlined: process_block is flattened, and
// the float path's block stays as it was without this code in it (its colours go from registers
// straight into the target; perf measured the flat quad 12 % slower with it inlined).
[[gnu::noinline]] inline void write_block_srgb8(RenderTarget& target, const QuadBlock& b, const WideColor& out,
                                                const WFloat& depth, std::uint32_t written, bool write_depth) {
  alignas(32) float c[4][kBlockLanes];
  store_lanes(out.color.x, c[0]), store_lanes(out.color.y, c[1]), store_lanes(out.color.z, c[2]),
      store_lanes(out.color.w, c[3]);
  target.write_srgb8_block(b.quad, written, c);
  if (!write_depth) return;
  alignas(32) float z[kBlockLanes];
  store_lanes(depth, z);
  for (int lane = 0; lane < kBlockLanes; ++lane)
    if ((written >> lane) & 1u) target.depth(b.x(lane), b.y(lane)) = z[lane];
}

// One block through the wide path: per lane exactly process_fragment's steps and values
// (screen_barycentrics, interpolate_depth, the depth test, varying_weights,
// interpolate_varyings, the shader, the write), eight at a time.
template <class Shader>
GLASS_FLATTEN_BLOCK inline void process_block(RenderTarget& target, const Shader& shader,
                                               const Triangle<varying_count<varyings_of<Shader>>>& t,
                                               const QuadBlock& b, const DrawOptions& options, bool depth_test,
                                               std::uint32_t primitive_id, DrawStats& stats) {
  using V = varyings_of<Shader>;
  using WV = wide_varyings_of<Shader>;
  constexpr int N = varying_count<V>;
  stats.fragments_generated += std::uint64_t(std::popcount(b.covered));
  const WVec3 lambda(edge_lanes(b, 0) * t.inv_area2, edge_lanes(b, 1) * t.inv_area2, edge_lanes(b, 2) * t.inv_area2);
  const WFloat depth = interpolate_depth(t, lambda);
  std::uint32_t passed = b.covered;
  if (depth_test) {
    // Read lane by lane, not through an array: a 32-byte load of eight 4-byte stores waits
    // for them (store forwarding fails), which perf showed as a fifth of the block's time.
    // Only covered lanes are read: a helper's pixel may be another tile's, another thread's.
    const WFloat stored([&](auto lane) {
      return (b.covered >> int(lane)) & 1u ? target.depth(b.x(int(lane)), b.y(int(lane))) : 0.0f;
    });
    passed &= bits_of(depth_passes(options.depth_compare, depth, stored));
  }
  if (!passed) return;
  const int count = std::popcount(passed);
  stats.fragments_depth_passed += std::uint64_t(count);
  stats.fragments_shaded += std::uint64_t(count);

  // varying_weights and interpolate_varyings, the same templates as process_fragment's at 8 lanes
  WideFragment<V, WV> f;
  f.lambda_ = lambda;
  f.mode_ = options.interpolation;
  auto& floats = f.floats_;
  if (options.interpolation == Interpolation::flat) {
    for (int k = 0; k < N; ++k) floats[std::size_t(k)] = WFloat(t.provoking[std::size_t(k)]);
  } else {
    if (options.interpolation == Interpolation::perspective) {
      const WFloat sum = perspective_denominator(t, lambda);
      f.regular_ = all_of(isfinite(1.0f / sum) && sum > 0.0f);
    }
    f.mu_ = varying_weights(t, lambda, options.interpolation, lanes_of(passed));
    interpolate_varyings_into(t, f.mu_, floats);
  }
  f.quad = b.quad;
  f.active = lanes_of(passed);
  f.position.x = WFloat([&](auto i) { return float(b.x(int(i))) + 0.5f; });
  f.position.y = WFloat([&](auto i) { return float(b.y(int(i))) + 0.5f; });
  f.depth = depth;
  f.front_facing = t.front_facing;
  f.varyings = detail::wide_from_floats<WV, N>(floats, std::make_index_sequence<detail::count_members<WV>()>{});
  f.primitive_id = primitive_id;
  f.triangle_ = &t;
  const WideColor out = shader.fragment(f);
  const std::uint32_t discarded = passed & bits_of(out.discarded);
  stats.fragments_discarded += std::uint64_t(std::popcount(discarded));
  const std::uint32_t written = passed & ~discarded;
  if (target.color_format() == ColorFormat::srgb8_alpha8) {
    write_block_srgb8(target, b, out, depth, written, depth_test && options.depth_write);
    return;
  }
  alignas(32) float c[4][kBlockLanes];
  store_lanes(out.color.x, c[0]), store_lanes(out.color.y, c[1]), store_lanes(out.color.z, c[2]),
      store_lanes(out.color.w, c[3]);
  alignas(32) float z[kBlockLanes];
  store_lanes(depth, z);
  for (int lane = 0; lane < kBlockLanes; ++lane) {
    if (!((written >> lane) & 1u)) continue;
    const int x = b.x(lane), y = b.y(lane);
    vec4& o = target.color_unchecked(x, y);
    o.r = c[0][lane], o.g = c[1][lane], o.b = c[2][lane], o.a = c[3][lane];
    if (depth_test && options.depth_write) target.depth(x, y) = z[lane];
  }
}

}  // namespace glass
