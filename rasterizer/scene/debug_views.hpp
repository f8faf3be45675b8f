// The debug views (scene.hpp's View): one shader that shows what a fragment sees instead of
// what it reflects, and the colour ramps that turn counts and levels into pictures.
// Not a teaching shader and not on a fast path: its mode is a uniform.
#pragma once

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "../mesh.hpp"
#include "../geometry/tangents.hpp"
#include "../pipeline/shader.hpp"
#include "../shading/normal_map.hpp"
#include "../shading/reflectance.hpp"
#include "../texture/sampler.hpp"
#include "scene.hpp"

namespace glass {

// A ramp through blue, cyan, green, yellow, red for t in [0, 1] (clamped): overdraw, mip levels.
inline vec3 heat_ramp(float t) {
  static constexpr vec3 stops[] = {{0, 0, 0.5f}, {0, 0.6f, 1}, {0, 0.8f, 0.2f}, {1, 0.9f, 0}, {1, 0.1f, 0}};
  t = std::clamp(std::isfinite(t) ? t : 1.0f, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(int(t), 3);
  return glm::mix(stops[i], stops[i + 1], t - float(i));
}

// A colour per integer, spread over hue (triangle ids): a fixed hash, so the same everywhere.
// ++x, atomically (relaxed): std::atomic_ref, or where the standard library has none (libc++
// before 19) the compilers' builtin that std::atomic_ref is made of.
inline void add_one_atomically(std::uint32_t& x) {
#if defined(__cpp_lib_atomic_ref)
  std::atomic_ref<std::uint32_t>(x).fetch_add(1, std::memory_order_relaxed);
#else
  __atomic_fetch_add(&x, 1u, __ATOMIC_RELAXED);
#endif
}

inline vec3 id_color(std::uint32_t id) {
  std::uint32_t h = id * 0x9E3779B1u;
  h ^= h >> 15, h *= 0x85EBCA77u, h ^= h >> 13;
  return vec3(float(h & 0xFF), float((h >> 8) & 0xFF), float((h >> 16) & 0xFF)) / 255.0f * 0.8f + 0.2f;
}

struct DebugViewShader {
  struct Varyings {
    vec3 world_position;
    vec3 normal;
    vec4 tangent;
    vec2 uv;
    static constexpr const char* names[] = {"world_position", "normal", "tangent", "uv"};
  };
  View view = View::normals;
  mat4 model{1}, view_projection{1};
  mat3 normals{1};
  float mirror = 1;
  std::uint32_t id_base = 0;              // triangle_ids: added to the primitive id
  std::optional<Sampler2D> lod_texture;   // mip_level: the texture whose level is shown
  std::optional<Sampler2D> normal_map;    // normals: the mapped normal, for a normal-mapped material
  NormalMapConvention convention = NormalMapConvention::opengl;
  std::vector<std::uint32_t>* overdraw = nullptr;  // overdraw: fragments per pixel; quads: lanes per pixel
  int overdraw_width = 0, overdraw_height = 0;

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 world = model * vec4(in.position, 1.0f);
    const vec3 t = safe_normalize(mat3(model) * vec3(in.tangent), vec3(0));
    return {view_projection * world, {vec3(world), normals * in.normal, vec4(t, in.tangent.w * mirror), in.uv}};
  }

  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    const Varyings& in = f.varyings;
    const bool has_tangent = glm::dot(vec3(in.tangent), vec3(in.tangent)) > 0;
    const mat3 tbn = tangent_frame(in.normal, vec3(in.tangent), in.tangent.w);
    switch (view) {
      case View::depth: return vec4(f.depth, f.depth, f.depth, 1);
      case View::normals: {
        vec3 n = safe_normalize(in.normal);
        if (normal_map && has_tangent)
          n = tbn * decode_normal(texture_grad(*normal_map, in.uv, f.dFdx().uv, f.dFdy().uv), convention, vec3(0, 0, 1));
        return vec4(n * 0.5f + 0.5f, 1);
      }
      case View::tangents: return has_tangent ? vec4(tbn[0] * 0.5f + 0.5f, 1) : vec4(0, 0, 0, 1);
      case View::bitangents: return has_tangent ? vec4(tbn[1] * 0.5f + 0.5f, 1) : vec4(0, 0, 0, 1);
      case View::handedness:
        return !has_tangent ? vec4(0, 0, 0, 1) : in.tangent.w < 0 ? vec4(1, 0, 0, 1) : vec4(0, 1, 0, 1);
      case View::uvs: return vec4(in.uv - glm::floor(in.uv), 0, 1);
      case View::mip_level: {
        if (!lod_texture) return vec4(0.3f, 0.3f, 0.3f, 1);
        const float lod = texture_lod(*lod_texture->texture, lod_texture->state, f.dFdx().uv, f.dFdy().uv);
        const float levels = float(std::max(lod_texture->texture->level_count() - 1, 1));
        return vec4(heat_ramp(std::max(lod, 0.0f) / levels), 1);
      }
      case View::overdraw:
        ++(*overdraw)[std::size_t(f.pixel.y) * std::size_t(overdraw_width) + std::size_t(f.pixel.x)];
        return std::nullopt;
      case View::quads: {
        // A GPU shades each 2x2 quad a triangle touches as four lanes, helpers included: the
        // quad's first covered pixel (in the target) counts one lane on each of its four pixels.
        // Atomic: with an odd tile size a quad's pixels may be another thread's.
        const int x0 = f.pixel.x & ~1, y0 = f.pixel.y & ~1;
        unsigned in_target = 0;
        for (int k = 0; k < 4; ++k)
          in_target |= unsigned(x0 + k % 2 < overdraw_width && y0 + k / 2 < overdraw_height) << k;
        const unsigned covered = f.quad_coverage() & in_target;
        if (std::countr_zero(covered) == (f.pixel.x & 1) + 2 * (f.pixel.y & 1))
          for (int k = 0; k < 4; ++k)
            if ((in_target >> k) & 1u)
              add_one_atomically(
                  (*overdraw)[std::size_t(y0 + k / 2) * std::size_t(overdraw_width) + std::size_t(x0 + k % 2)]);
        return std::nullopt;
      }
      case View::triangle_ids: return vec4(id_color(id_base + f.primitive_id), 1);
      case View::wireframe:  // the overlay pass: the edges, over the colour already drawn
        if (f.edge_distance() < 0.75f) return vec4(1, 1, 1, 1);
        return std::nullopt;
      case View::color: break;
    }
    return vec4(1, 0, 1, 1);
  }
};

}  // namespace glass
