// The shader contract. A shader is a plain struct (no virtual functions):
//
//   struct MyShader {
//     struct Varyings { glm::vec2 uv; };                                  // float/vec2/vec3/vec4 members
//     glm::mat4 model_view_projection;                                     // uniforms are members
//     glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const;
//     std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const;  // nullopt: discard
//   };
//
// draw<Shader> is a template on the shader, so both stages inline into the pipeline.
#pragma once

#include <optional>
#include <type_traits>

#include "interpolate.hpp"
#include "varyings.hpp"

namespace glass {

// What the vertex stage returns: the clip-space position (GLSL's gl_Position) and the
// varyings to interpolate.
template <class V>
struct VertexOut {
  vec4 clip_position;
  V varyings;
};

// What the fragment stage receives for one covered pixel.
template <class V>
struct Fragment {
  ivec2 pixel;        // window coordinates of the pixel; row 0 is the top row
  vec2 position;      // its centre, pixel + 0.5 (GLSL's gl_FragCoord.xy, but y down)
  float depth;        // window depth in [0, 1] (gl_FragCoord.z)
  bool front_facing;  // gl_FrontFacing
  V varyings;

  // The exact screen-space derivatives of the varyings at this pixel, per pixel to the
  // right (dFdx) and per row down (dFdy): computed only when called.
  V dFdx() const { return from_floats<V>(varying_derivatives(*triangle_, lambda_, mu_, mode_, 0)); }
  V dFdy() const { return from_floats<V>(varying_derivatives(*triangle_, lambda_, mu_, mode_, 1)); }
  // The same as a GPU computes them: differences between the pixels of the 2x2 quad this
  // pixel belongs to (GLSL's dFdxFine, dFdyFine), the neighbours interpolated whether or
  // not the triangle covers them.
  V dFdx_quad() const { return from_floats<V>(quad_derivatives(*triangle_, pixel.x, pixel.y, mode_, 0)); }
  V dFdy_quad() const { return from_floats<V>(quad_derivatives(*triangle_, pixel.x, pixel.y, mode_, 1)); }

  // Built by the pipeline (make_fragment), not by shaders.
  const Triangle<varying_count<V>>* triangle_ = nullptr;
  vec3 lambda_{}, mu_{};
  Interpolation mode_ = Interpolation::perspective;
};

template <class V>
Fragment<V> make_fragment(const Triangle<varying_count<V>>& t, int x, int y, float depth, const vec3& lambda,
                          Interpolation mode) {
  const vec3 mu = varying_weights(t, lambda, mode);
  return Fragment<V>{{x, y},  {float(x) + 0.5f, float(y) + 0.5f}, depth, t.front_facing,
                     from_floats<V>(interpolate_varyings(t, mu, mode)), &t, lambda, mu, mode};
}

// The varyings type of a shader, checked (see varyings.hpp).
template <class Shader>
using varyings_of = typename Shader::Varyings;

}  // namespace glass
