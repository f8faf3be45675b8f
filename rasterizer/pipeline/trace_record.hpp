// How draw() fills a PixelTrace (trace.hpp): called only for fragments at the traced pixel,
// so none of this runs, and nothing here changes a value, in an untraced draw.
#pragma once

#include "inline.hpp"

#include <array>
#include <optional>
#include <utility>
#include <string>

#include "clip.hpp"
#include "interpolate.hpp"
#include "options.hpp"
#include "rasterize_halfspace.hpp"
#include "setup.hpp"
#include "shader.hpp"
#include "trace.hpp"
#include "varyings.hpp"

namespace glass {

// Setup rasterizes every triangle with positive area, swapping vertices 1 and 2 of a
// front-facing one (setup.hpp); the trace undoes that swap, so that v0, v1, v2 (and edge i,
// opposite vertex i, and the barycentrics) are in the order the triangle was submitted.
template <int N>
FragmentTrace& begin_fragment_trace(PixelTrace& trace, const char* label, std::size_t triangle, int fan_triangle,
                                    bool clipped, const std::array<ClipVertex<N>, 3>& corners, const Triangle<N>& t) {
  FragmentTrace& f = trace.fragments.emplace_back();
  f.draw = trace.draws;
  f.draw_label = label ? label : "";
  f.triangle = triangle;
  f.fan_triangle = fan_triangle;
  f.clipped = clipped;
  for (std::size_t i = 0; i < 3; ++i) {
    f.clip[i] = corners[i].position;
    f.fixed[i] = t.window[i];
    f.window[i] = vec2(float(double(t.window[i][0]) / double(kSubpixelScale)),
                       float(double(t.window[i][1]) / double(kSubpixelScale)));
  }
  if (t.front_facing) std::swap(f.fixed[1], f.fixed[2]), std::swap(f.window[1], f.window[2]);
  return f;
}

template <int N>
void trace_coverage(FragmentTrace& f, const Triangle<N>& t, const EdgeValues& e, const vec3& lambda, float depth,
                    std::optional<float> stored_depth, Interpolation mode) {
  f.edges = {e[0], e[1], e[2]};
  f.screen_barycentrics = lambda;
  f.perspective_barycentrics = varying_weights(t, lambda, mode);  // also for a fragment the depth test rejects
  if (t.front_facing) {
    std::swap(f.edges[1], f.edges[2]);
    std::swap(f.screen_barycentrics[1], f.screen_barycentrics[2]);
    std::swap(f.perspective_barycentrics[1], f.perspective_barycentrics[2]);
  }
  f.depth = depth;
  f.stored_depth = stored_depth;
}

namespace detail {
// Varyings may name their members for traces: static constexpr const char* names[] = {"uv", ...};
template <class V>
concept named_varyings = requires { V::names[0]; };
}  // namespace detail

// The interpolated varyings, member by member (named when V::names exists, else "varying[i]").
template <class V>
void trace_varyings(FragmentTrace& f, const Fragment<V>& fragment) {
  if constexpr (varying_count<V> > 0) {
    const Floats<varying_count<V>> floats = to_floats(fragment.varyings);
    using Members = decltype(detail::member_types(std::declval<V&>()));
    std::size_t offset = 0;
    std::size_t member = 0;
    std::apply(
        [&](auto... m) {
          ((
               [&] {
                 constexpr std::size_t size = sizeof(std::remove_cvref_t<decltype(m)>) / sizeof(float);
                 std::string name;
                 if constexpr (detail::named_varyings<V>)
                   name = V::names[member];
                 else
                   name = "varying[" + std::to_string(member) + "]";
                 f.varyings.push_back({name, std::vector<float>(floats.begin() + std::ptrdiff_t(offset),
                                                                floats.begin() + std::ptrdiff_t(offset + size))});
                 offset += size;
                 ++member;
               }()),
           ...);
        },
        Members{});
  }
}

// The fragment shader, with trace() calls recorded into `trace` when it is set.
template <class Shader, class V>
GLASS_INLINE_FRAGMENT inline std::optional<vec4> shade_fragment(const Shader& shader, const Fragment<V>& fragment, FragmentTrace* trace) {
  if (!trace) [[likely]]
    return shader.fragment(fragment);
  detail::active_fragment_trace = trace;
  std::optional<vec4> color;
  try {
    color = shader.fragment(fragment);
  } catch (...) {
    detail::active_fragment_trace = nullptr;
    throw;
  }
  detail::active_fragment_trace = nullptr;
  trace->color = color;
  return color;
}

}  // namespace glass
