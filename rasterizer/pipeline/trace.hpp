// Seeing inside a pixel: a pixel's history, like a GPU debugger's. With
// DrawOptions::trace set, draw() records every fragment that touches the traced pixel, in
// order: the draw and triangle, clip and window coordinates, the snapped fixed-point
// vertices, the edge function values, both barycentrics, depth and the depth test's
// outcome, the interpolated varyings, what the shader reports with trace(), the colour.
//
// trace(name, value) in a shader (or in the sampler, the lighting) records a named value for
// the fragment being traced. When no pixel is traced it is one test of a thread_local
// pointer that is null: the shader's arithmetic is unchanged, so is the image.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "../math.hpp"

namespace glass {

struct TraceValue {
  std::string name{};
  std::vector<float> value{};  // 1 to 16 floats (a float, a vecN, a mat3 or mat4 column by column)
};

struct FragmentTrace {
  int draw = 0;                 // which draw of the trace (0, 1, ... in order)
  std::string draw_label{};       // what the caller called it (render(): the object's name)
  std::uint64_t triangle = 0;   // index of the triangle in the draw's index list (gl_PrimitiveID)
  int fan_triangle = 0;         // which triangle of the clipped polygon's fan (0 when not clipped)
  bool clipped = false;         // the clipper cut the triangle (its window vertices are the cut polygon's)
  std::array<vec4, 3> clip{};   // the triangle's clip-space positions, before clipping, as submitted
  std::array<std::array<std::int64_t, 2>, 3> fixed{};  // the snapped window vertices, in 1/256 pixel
  std::array<vec2, 3> window{};  // the same in pixels
  std::array<std::int64_t, 3> edges{};  // E0, E1, E2 at the pixel centre, in 1/256² pixel units
  unsigned quad = 0;  // the pixel's 2x2 quad: bit k set where the triangle covers pixel
                      // ((x & ~1) + k % 2, (y & ~1) + k / 2); the others are helper lanes
  vec3 screen_barycentrics{};           // λ: the edge values over twice the area
  vec3 perspective_barycentrics{};      // μ: λ weighted by 1/w (what varyings are interpolated with)
  float depth = 0;                      // the fragment's window depth
  std::optional<float> stored_depth{};    // the depth buffer before the test (none: no depth test)
  bool depth_passed = true;
  std::vector<TraceValue> varyings{};     // the interpolated varyings, member by member
  std::vector<TraceValue> shader{};       // trace() calls, in the order made
  std::optional<vec4> color{};            // what the shader returned (none: discarded or not shaded)
  bool written = false;                 // the colour reached the target
};

struct PixelTrace {
  ivec2 pixel{0, 0};
  std::vector<FragmentTrace> fragments{};
  int draws = 0;  // draws recorded into this trace so far

  std::string to_text() const;  // readable, one fragment after another
  std::string to_json() const;  // the same, as a JSON document
};

namespace detail {
inline thread_local FragmentTrace* active_fragment_trace = nullptr;
void record_trace(FragmentTrace& t, const char* name, const float* values, int count);
}  // namespace detail

inline bool tracing() { return detail::active_fragment_trace != nullptr; }

// Records `value` under `name` for the fragment being traced; nothing when none is.
inline void trace(const char* name, float value) {
  if (detail::active_fragment_trace) [[unlikely]]
    detail::record_trace(*detail::active_fragment_trace, name, &value, 1);
}
template <int L>
void trace(const char* name, const glm::vec<L, float, glm::defaultp>& value) {
  if (detail::active_fragment_trace) [[unlikely]]
    detail::record_trace(*detail::active_fragment_trace, name, &value[0], L);
}
inline void trace(const char* name, const mat3& m) {
  if (detail::active_fragment_trace) [[unlikely]]
    detail::record_trace(*detail::active_fragment_trace, name, &m[0][0], 9);
}

}  // namespace glass
