// fuzz_rasterizer: one draw of random clip-space triangles (see fuzz_targets.hpp).
//
// Input layout (little-endian; bytes past the end read as zero):
//   byte 0, 1   target width, height: 1 + b % 64
//   byte 2      bit 0 depth buffer, bit 1 depth_test, bit 2 depth_write, bits 3-4 cull
//               (none, back, front, none), bits 5-6 interpolation (perspective, noperspective,
//               flat, perspective), bit 7 indexed
//   byte 3      bits 0-2 depth_compare, bits 3-4 fragment mode (colour, discard when uv.x < 0,
//               exact derivatives, 2x2-quad derivatives: colour = (d uv/dx, d uv/dy), which
//               must not be NaN but may be ±∞ where the true derivative overflows float),
//               bit 5 viewport, bit 6 scissor,
//               bit 7 depth cleared to 0.5 instead of 1
//   byte 4      threads of the mode under test: 1 + b % 16
//   byte 5, 6   uint16 tile size of the mode under test: 4 + v % 4093 (4 to 4096)
//   byte 7      bit 0 rasterizer of the mode under test (half-space, scanline), bits 1-2 its
//               shading path (automatic, scalar, wide, wide), bits 3-6 subpixel bits for both
//               draws (0: the default 8; else (v − 1) % 9, 0 to 8), bit 7 unused
// The input is drawn twice: in the single-threaded mode a student steps through (threads 1,
// the half-space rasterizer, the scalar path: the specification), and in the mode under test
// (bytes 4-7); when that mode's shading is not the wide path, a third time by the wide path at
// its thread count and tile size. Every draw must give the same colour and depth bits,
// statistics and simulation counters as the first.
//   viewport    (bit 5) int16 x0, y0, width, height: anything, out-of-range ones included
//               (draw refuses those with glass::Error)
//   scissor     (bit 6) int8 x0, y0, x1, y1
//   indexed     (bit 7) one byte: vertex count 3 + b % 30, the vertices, then one index byte
//               per index (b % count), at most 96, cut to whole triangles
//   otherwise   vertices to the end (at most 48, cut to whole triangles), drawn as a list
//   vertex      float x, y, z, w (clip space, raw: any bit pattern), then 6 floats of
//               varyings (colour rgba, uv), made finite (NaN → 0, clamped to ±1e30: the
//               property is "finite inputs give finite outputs", and 1e30 leaves room for
//               the differences interpolation takes without float overflow)
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <error.hpp>
#include <pipeline/counters.hpp>
#include <pipeline/draw.hpp>

#include "fuzz_util.hpp"

namespace glass::fuzz {

namespace {

struct Bytes {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  std::size_t left() const { return size - at; }
  template <class T>
  T get() {
    std::array<std::uint8_t, sizeof(T)> b{};
    for (std::size_t i = 0; i < sizeof(T) && at < size; ++i) b[i] = data[at++];
    T v;
    std::memcpy(&v, b.data(), sizeof(T));
    return v;
  }
};

struct Varyings {
  vec4 color;
  vec2 uv;
};

struct FuzzVertex {
  vec4 clip;
  Varyings varyings;
};
constexpr std::size_t kVertexBytes = 10 * sizeof(float);

enum class Mode { color, discard, derivatives, quad_derivatives };

struct FuzzShader {
  using Varyings = fuzz::Varyings;
  Mode mode = Mode::color;
  VertexOut<Varyings> vertex(const FuzzVertex& v) const { return {v.clip, v.varyings}; }
  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    switch (mode) {
      case Mode::color:
        return f.varyings.color;
      case Mode::discard:
        if (f.varyings.uv.x < 0) return std::nullopt;
        return f.varyings.color;
      case Mode::derivatives:
        return vec4(f.dFdx().uv, f.dFdy().uv);
      case Mode::quad_derivatives:
        return vec4(f.dFdx_quad().uv, f.dFdy_quad().uv);
    }
    return std::nullopt;
  }
  // The same over 8 lanes (pipeline/wide_fragment.hpp); derivatives only of the lanes kept.
  struct WideVaryings {
    WVec4 color;
    WVec2 uv;
  };
  WideColor fragment(const WideFragment<Varyings, WideVaryings>& f) const {
    switch (mode) {
      case Mode::color:
        return {f.varyings.color};
      case Mode::discard:
        return {f.varyings.color, f.varyings.uv.x < 0.0f};
      case Mode::derivatives: {
        const WVec2 dx = f.dFdx().uv, dy = f.dFdy().uv;
        return {WVec4(dx.x, dx.y, dy.x, dy.y)};
      }
      case Mode::quad_derivatives: {
        const WVec2 dx = f.dFdx_quad().uv, dy = f.dFdy_quad().uv;
        return {WVec4(dx.x, dx.y, dy.x, dy.y)};
      }
    }
    return {};
  }
};

float finite_varying(float x) { return std::isnan(x) ? 0.0f : std::clamp(x, -1e30f, 1e30f); }

FuzzVertex read_vertex(Bytes& in) {
  FuzzVertex v;
  for (int i = 0; i < 4; ++i) v.clip[i] = in.get<float>();
  float f[6];
  for (float& x : f) x = finite_varying(in.get<float>());
  v.varyings = {vec4(f[0], f[1], f[2], f[3]), vec2(f[4], f[5])};
  return v;
}

std::string rect_str(const Rect& r) {
  return cat("[", std::to_string(r.x0), ", ", std::to_string(r.x1), ") x [", std::to_string(r.y0), ", ",
             std::to_string(r.y1), ")");
}

void fail_if_not(bool ok, const std::string& what) {
  if (!ok) throw FuzzFinding(cat("rasterizer: ", what));
}

}  // namespace

int fuzz_rasterizer(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  const int width = 1 + in.get<std::uint8_t>() % 64, height = 1 + in.get<std::uint8_t>() % 64;
  const std::uint8_t flags = in.get<std::uint8_t>(), more = in.get<std::uint8_t>();
  DrawOptions options;
  options.depth_test = flags & 2;
  options.depth_write = flags & 4;
  options.cull = std::array{Cull::none, Cull::back, Cull::front, Cull::none}[(flags >> 3) & 3];
  options.interpolation = std::array{Interpolation::perspective, Interpolation::noperspective, Interpolation::flat,
                                     Interpolation::perspective}[(flags >> 5) & 3];
  options.depth_compare = CompareOp(more & 7);
  FuzzShader shader;
  shader.mode = Mode((more >> 3) & 3);
  if (more & 32) {
    const int x0 = in.get<std::int16_t>(), y0 = in.get<std::int16_t>();
    const int w = in.get<std::int16_t>(), h = in.get<std::int16_t>();
    options.viewport = Rect{x0, y0, x0 + w, y0 + h};
  }
  if (more & 64) {
    const int x0 = in.get<std::int8_t>(), y0 = in.get<std::int8_t>();
    const int x1 = in.get<std::int8_t>(), y1 = in.get<std::int8_t>();
    options.scissor = Rect{x0, y0, x1, y1};
  }
  const float clear_depth = more & 128 ? 0.5f : 1.0f;
  // The mode under test, and the subpixel bits of both draws.
  const int threads = 1 + in.get<std::uint8_t>() % 16;
  const int tile_size = 4 + in.get<std::uint16_t>() % 4093;
  const std::uint8_t mode = in.get<std::uint8_t>();
  const int subpixel_field = (mode >> 3) & 15;
  options.subpixel_bits = subpixel_field == 0 ? kSubpixelBits : (subpixel_field - 1) % 9;
  DrawOptions under_test = options;
  under_test.threads = threads, under_test.tile_size = tile_size;
  under_test.rasterizer = mode & 1 ? Rasterizer::scanline : Rasterizer::halfspace;
  under_test.shading = std::array{ShadingPath::automatic, ShadingPath::scalar, ShadingPath::wide, ShadingPath::wide}[(mode >> 1) & 3];

  std::vector<FuzzVertex> vertices;
  std::vector<std::uint32_t> indices;
  if (flags & 128) {
    const std::size_t count = 3 + in.get<std::uint8_t>() % 30;
    for (std::size_t i = 0; i < count; ++i) vertices.push_back(read_vertex(in));
    while (in.left() > 0 && indices.size() < 96) indices.push_back(in.get<std::uint8_t>() % std::uint32_t(count));
    indices.resize(indices.size() / 3 * 3);
  } else {
    const std::size_t count = std::min<std::size_t>(48, in.left() / kVertexBytes) / 3 * 3;
    for (std::size_t i = 0; i < count; ++i) {
      vertices.push_back(read_vertex(in));
      indices.push_back(std::uint32_t(i));
    }
  }

  RenderTarget target(width, height, TargetOptions{.depth = bool(flags & 1)});
  const vec4 clear_color(0.25f, 0.5f, 0.75f, 1.0f);
  target.clear(clear_color, clear_depth);
  DrawStats s;
  options.threads = 1, options.rasterizer = Rasterizer::halfspace, options.shading = ShadingPath::scalar;
  const SimulationCounters before = counters();
  try {
    s = draw(target, vertices, indices, shader, options);
  } catch (const Error&) {
    return 0;  // a viewport out of range: refused before anything is drawn
  }
  const SimulationCounters counted = counters() - before;

  // The mode under test (and the wide path at its threads and tile size) against the
  // single-threaded mode's bits.
  std::vector<DrawOptions> modes{under_test};
  if (under_test.shading != ShadingPath::wide) {
    modes.push_back(under_test);
    modes.back().shading = ShadingPath::wide, modes.back().rasterizer = Rasterizer::halfspace;
  }
  for (const DrawOptions& o : modes) {
    RenderTarget other(width, height, TargetOptions{.depth = bool(flags & 1)});
    other.clear(clear_color, clear_depth);
    const SimulationCounters start = counters();
    const DrawStats os = draw(other, vertices, indices, shader, o);
    const SimulationCounters other_counted = counters() - start;
    const char* paths[] = {"automatic", "scalar", "wide"};
    const std::string where =
        cat("threads ", std::to_string(o.threads), ", tile ", std::to_string(o.tile_size), ", ",
            o.rasterizer == Rasterizer::scanline ? "scanline" : "half-space", ", ", paths[int(o.shading)],
            " shading differs from the single-threaded mode");
    fail_if_not(os == s, cat(where, " in its statistics"));
    fail_if_not(other_counted == counted, cat(where, " in its counters"));
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const bool same_color = std::memcmp(&other.color(x, y), &target.color(x, y), sizeof(vec4)) == 0;
        const bool same_depth =
            !target.has_depth() || std::memcmp(&other.depth(x, y), &target.depth(x, y), sizeof(float)) == 0;
        if (!same_color || !same_depth)
          fail_if_not(false, cat(where, " at pixel (", std::to_string(x), ", ", std::to_string(y), ")"));
      }
  }

  // The pixels the draw may write: viewport ∩ scissor ∩ target (options.hpp), worked out
  // here independently of draw.hpp.
  Rect pixels = target.rect();
  if (options.viewport) pixels = intersect(pixels, *options.viewport);
  if (options.scissor) pixels = intersect(pixels, *options.scissor);
  const bool depth_test = options.depth_test && target.has_depth();
  // A derivative can be truly beyond float's range (1/w spanning 1e55 within one triangle):
  // there the colour may be ±∞, the correctly rounded value, but never NaN.
  const bool derivatives = shader.mode == Mode::derivatives || shader.mode == Mode::quad_derivatives;
  const bool nothing_written = s.fragments_shaded == s.fragments_discarded;
  // Messages are built only on failure: this loop runs for every pixel of every input.
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const vec4 c = target.color(x, y);
      const float d = target.has_depth() ? target.depth(x, y) : clear_depth;
      const auto at = [&] { return cat("pixel (", std::to_string(x), ", ", std::to_string(y), ")"); };
      const bool ok = derivatives
                          ? !(std::isnan(c.r) || std::isnan(c.g) || std::isnan(c.b) || std::isnan(c.a))
                          : std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
      if (!ok)
        fail_if_not(false,
                    cat(at(), derivatives ? " has a NaN colour (" : " has a non-finite colour (", std::to_string(c.r),
                        ", ", std::to_string(c.g), ", ", std::to_string(c.b), ", ", std::to_string(c.a), ")"));
      if (!(d >= 0.0f && d <= 1.0f))
        fail_if_not(false, cat(at(), " has depth ", std::to_string(d), ", outside [0, 1]"));
      if ((!pixels.contains(x, y) || nothing_written) && !(c == clear_color && d == clear_depth))
        fail_if_not(false, cat(at(), " changed, outside the pixels ", rect_str(pixels),
                               " the draw may write, or with no fragment kept"));
    }

  // The counts add up (stats.hpp): every assembled triangle is non-finite, outside, or goes
  // on to setup as the fan of its clipped polygon (one triangle unless it was clipped; each
  // plane adds at most one vertex), and each fan triangle is culled, zero-area or rasterized.
  const auto stats = [&] {
    return cat(" (triangles in ", std::to_string(s.triangles_in), ", non-finite ",
               std::to_string(s.triangles_nonfinite), ", outside ", std::to_string(s.triangles_outside), ", clipped ",
               std::to_string(s.triangles_clipped), ", culled ", std::to_string(s.triangles_culled), ", zero area ",
               std::to_string(s.triangles_zero_area), ", rasterized ", std::to_string(s.triangles_rasterized),
               ", fragments ", std::to_string(s.fragments_generated), ")");
  };
  const auto expect = [&](bool ok, const char* what) {
    if (!ok) fail_if_not(false, cat(what, stats()));
  };
  expect(s.vertices_shaded == vertices.size(), "vertices_shaded is not the vertex count");
  expect(s.triangles_in == indices.size() / 3, "triangles_in is not the index count / 3");
  expect(s.triangles_nonfinite + s.triangles_outside <= s.triangles_in, "more triangles dropped than drawn");
  const std::uint64_t reached_setup = s.triangles_in - s.triangles_nonfinite - s.triangles_outside;
  const std::uint64_t fan = s.triangles_culled + s.triangles_zero_area + s.triangles_rasterized;
  const std::uint64_t extra_per_clip = kMaxClipVertices - 3;
  expect(s.triangles_clipped <= reached_setup, "more triangles clipped than reached setup");
  expect(fan >= reached_setup && fan - reached_setup <= s.triangles_clipped * extra_per_clip,
         "the fan triangles do not add up");
  expect(options.cull != Cull::none || s.triangles_culled == 0, "triangles culled with Cull::none");
  const std::uint64_t area = pixels.empty() ? 0 : std::uint64_t(pixels.width()) * std::uint64_t(pixels.height());
  expect(s.fragments_generated <= s.triangles_rasterized * area, "more fragments than pixels");
  expect(s.fragments_depth_passed <= s.fragments_generated, "more fragments passed the depth test than were made");
  expect(depth_test || s.fragments_depth_passed == s.fragments_generated, "fragments failed a depth test that is off");
  expect(!depth_test || options.depth_compare != CompareOp::never || s.fragments_depth_passed == 0,
         "fragments passed CompareOp::never");
  expect(s.fragments_shaded == s.fragments_depth_passed, "fragments_shaded is not fragments_depth_passed");
  expect(s.fragments_discarded <= s.fragments_shaded, "more fragments discarded than shaded");
  expect(shader.mode == Mode::discard || s.fragments_discarded == 0, "fragments discarded by a shader that never does");
  return 0;
}

}  // namespace glass::fuzz
