// The hard-case scene the tiles and wide-path tests share: random triangles through the whole
// clip volume, depth ties, intersecting pairs, tiny triangles, and a shader that takes every
// path a fragment can (varyings, primitive id, facing, exact and quad derivatives, discard),
// with a scalar and a wide fragment().
#pragma once

#include <random>
#include <vector>

#include <glass.hpp>

namespace hard_cases_scene {

using glass::vec2;
using glass::vec3;
using glass::vec4;

struct Vertex {
  vec4 clip;
  vec3 color;
  vec2 uv;
};

// Colour from the varyings and the primitive, derivatives (exact and quad) in the alpha
// channel, and a discard that cuts triangles in two: every path a fragment can take.
struct HardCaseShader {
  struct Varyings {
    vec3 color;
    vec2 uv;
  };
  glass::VertexOut<Varyings> vertex(const Vertex& v) const { return {v.clip, {v.color, v.uv}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const {
    if (f.varyings.uv.x + f.varyings.uv.y > 1.7f) return std::nullopt;  // discard
    const vec2 d = f.dFdx().uv, q = f.dFdy_quad().uv;
    return vec4(f.varyings.color * (f.front_facing ? 1.0f : 0.5f), float(f.primitive_id % 13) / 13.0f +
                                                                        std::abs(d.x) + std::abs(q.y));
  }
  // The same over 8 lanes (pipeline/wide_fragment.hpp); the derivatives of the lanes kept
  // only, as the scalar path takes them only after the discard.
  struct WideVaryings {
    glass::WVec3 color;
    glass::WVec2 uv;
  };
  glass::WideColor fragment(const glass::WideFragment<Varyings, WideVaryings>& f) const {
    const glass::WMask discarded = f.varyings.uv.x + f.varyings.uv.y > 1.7f;
    const glass::WMask kept = f.active && !discarded;
    const glass::WVec2 d = f.dFdx(kept).uv, q = f.dFdy_quad(kept).uv;
    const glass::WFloat alpha = float(f.primitive_id % 13) / 13.0f + glass::abs(d.x) + glass::abs(q.y);
    return {glass::WVec4(f.varyings.color * glass::WFloat(f.front_facing ? 1.0f : 0.5f), alpha), discarded};
  }
};

// A scene of hard cases, from a fixed seed: random triangles through the whole clip volume
// (many cross the near plane or lie behind the eye), pairs that intersect in depth, exact
// duplicates with other colours (coplanar: depth ties every pixel), a big quad that the
// others cut through, and a field of tiny triangles. More than kChunkTriangles, so several
// chunks bin into the same tiles.
struct Scene {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
};

inline Scene hard_cases(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(-1.3f, 1.3f), z(-0.2f, 1.2f), w(0.3f, 2.0f), unit(0, 1);
  Scene s;
  const auto add = [&](const Vertex& a, const Vertex& b, const Vertex& c) {
    for (const Vertex& v : {a, b, c}) {
      s.indices.push_back(std::uint32_t(s.vertices.size()));
      s.vertices.push_back(v);
    }
  };
  // Drawn one call at a time, each constructor's arguments and add's last first (GCC's order), so
  // a seed names the same scene under GCC and clang.
  const auto random_vertex = [&](float scale) {
    const float ww = w(rng), cz = z(rng) * ww, cy = xy(rng) * ww * scale, cx = xy(rng) * ww * scale;
    Vertex v{vec4(cx, cy, cz, ww), vec3(0), vec2(0)};
    for (int k = 2; k >= 0; --k) v.color[k] = unit(rng);
    for (int k = 1; k >= 0; --k) v.uv[k] = unit(rng);
    return v;
  };
  // The big quad at constant depth 0.5, cut by what follows.
  const Vertex q[4] = {{{-1, -1, 0.5f, 1}, {0.2f, 0.2f, 0.2f}, {0, 0}}, {{1, -1, 0.5f, 1}, {0.3f, 0.2f, 0.2f}, {1, 0}},
                       {{1, 1, 0.5f, 1}, {0.2f, 0.3f, 0.2f}, {1, 1}}, {{-1, 1, 0.5f, 1}, {0.2f, 0.2f, 0.3f}, {0, 1}}};
  add(q[0], q[1], q[2]), add(q[0], q[2], q[3]);
  for (int i = 0; i < 400; ++i) {
    const Vertex c = random_vertex(1), b = random_vertex(1), a = random_vertex(1);
    add(a, b, c);
  }
  for (int i = 0; i < 300; ++i) {  // intersecting pairs: the same footprint, depths crossing
    Vertex a = random_vertex(0.6f), b = random_vertex(0.6f), c = random_vertex(0.6f);
    add(a, b, c);
    std::swap(a.clip.z, c.clip.z);
    a.color = vec3(1) - a.color;
    add(a, b, c);
  }
  for (std::size_t i = 2; i < 2 * 300; i += 2) {  // coplanar duplicates, other colours and both windings
    Vertex a = s.vertices[3 * i], b = s.vertices[3 * i + 1], c = s.vertices[3 * i + 2];
    a.color = vec3(0, 1, 0);
    if (i % 4 == 0) std::swap(b, c);
    add(a, b, c);
  }
  for (int i = 0; i < 3600; ++i) {  // tiny triangles, many covering no pixel centre
    const Vertex a = random_vertex(1);
    Vertex b = a, c = a;
    b.clip.x += 0.01f * unit(rng) * a.clip.w, c.clip.y += 0.01f * unit(rng) * a.clip.w;
    add(a, b, c);
  }
  return s;
}

}  // namespace hard_cases_scene
