// Lesson 8, what accuracy costs in time: every accuracy knob Glass has, each on a scene chosen
// to show its error, each setting timed and compared with a reference.
//
// For each knob (knobs() below says which scene and why):
//   - every setting is rendered `warmup` times, then `runs` times, at 1 and at 2 threads
//     (DrawOptions::threads); the time is the median of the runs, the draw alone (plus the
//     clear and, where the knob is supersampling, the resolve): assets, textures and meshes
//     are made before the clock starts. The image at 2 threads must equal the image at 1 bit
//     for bit (Glass's promise), or the program stops with an error.
//   - its error is measured against the knob's reference, the most accurate image Glass can
//     make of that scene (supersampled where that is what the reference is), on the values a
//     display shows: both images encoded to sRGB in [0, 1] (unquantised), over r, g, b:
//       RMSE = sqrt(mean of squared differences), PSNR = 20 log10(1 / RMSE) dB,
//       max = the largest difference, off = the share of pixels whose largest channel
//       difference exceeds 1/255 (one level of an 8-bit image).
//   - time relative to the cheapest setting of the knob (at 1 thread).
// The machine this runs on is shared and noisy: the times of one run are measured side by
// side, so their ratios mean more than their absolute values.
#pragma once

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <ostream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <malloc.h>

#include <glass.hpp>

#include "../03_texture_filtering/texture_filtering.hpp"
#include "../07_lod_normal_map/lod_normal_map.hpp"
#include "chart.hpp"

namespace accuracy_cost {

namespace fs = std::filesystem;
using glass::Image;
using glass::RenderTarget;
using glm::vec2, glm::vec3, glm::vec4, glm::mat4;

struct Options {
  int width = 640, height = 360;  // every knob's images
  int warmup = 1, runs = 5;       // renders before timing, and timed renders (median)
  int mesh_resolution = 577;      // the high-poly mesh: 12·n² triangles (577: 3,995,148)
  int map_size = 1024;            // the baked normal maps
  std::size_t low_triangles = 500, mid_triangles = 4000;  // the simplified meshes
  int reference_factor = 8;       // supersampled references: factor × factor samples per pixel
  bool fast = false;              // the test suite's mode (fast_options())
};

// Small and quick, for the test suite: the structure and the orderings, not the times.
inline Options fast_options() {
  return {.width = 160, .height = 90, .warmup = 0, .runs = 1, .mesh_resolution = 24, .map_size = 128,
          .low_triangles = 300, .mid_triangles = 1500, .reference_factor = 4, .fast = true};
}

// ---- Errors ----------------------------------------------------------------------------------

struct Metrics {
  double rmse = 0, psnr = std::numeric_limits<double>::infinity(), max_error = 0, share_off = 0;
};

inline Metrics compare(const Image& image, const Image& reference) {
  if (image.width != reference.width || image.height != reference.height)
    throw glass::Error("accuracy_cost: image " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                       " against a reference of " + std::to_string(reference.width) + "x" +
                       std::to_string(reference.height));
  const auto display = [](float linear) { return double(glass::linear_to_srgb(std::clamp(linear, 0.0f, 1.0f))); };
  double sum = 0, max_error = 0;
  std::size_t off = 0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    double pixel_max = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(display(image.pixels[i][c]) - display(reference.pixels[i][c]));
      sum += d * d;
      pixel_max = std::max(pixel_max, d);
    }
    max_error = std::max(max_error, pixel_max);
    off += pixel_max > 1.0 / 255.0;
  }
  Metrics m;
  m.rmse = std::sqrt(sum / (3.0 * double(image.pixels.size())));
  m.psnr = m.rmse > 0 ? 20 * std::log10(1 / m.rmse) : std::numeric_limits<double>::infinity();
  m.max_error = max_error;
  m.share_off = double(off) / double(image.pixels.size());
  return m;
}

// The mean of each factor × factor block of `fine` (a box filter, in linear colour): the
// resolve of a supersampled render, as render() does it (RenderSettings::samples).
inline Image box_resolve(const Image& fine, int factor) {
  Image out(fine.width / factor, fine.height / factor, vec4(0));
  const float weight = 1.0f / float(factor * factor);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      vec4 sum(0);
      for (int j = 0; j < factor; ++j)
        for (int i = 0; i < factor; ++i) sum += fine.at(x * factor + i, y * factor + j);
      out.at(x, y) = sum * weight;
    }
  return out;
}

// ---- What a knob is --------------------------------------------------------------------------

// A render of one setting at `threads` threads; returns the image (width × height).
using RenderFn = std::function<Image(int threads)>;

struct Setting {
  std::string name;
  RenderFn render;
  bool reference = false;  // the knob's reference (error 0 by definition)
  std::string shared{};    // a key: settings with the same key are measured once (the high-poly render)
};

struct Knob {
  std::string id, title;
  std::string scene;      // what is drawn, and why it shows this knob's error
  std::string reference;  // what the reference is
  std::string why;        // what the step up buys, in words (the numbers follow)
  std::vector<Setting> settings;  // in the order accuracy steps up; the reference among them
};

struct SettingResult {
  std::string name;
  bool reference = false;
  double ms1 = 0, ms2 = 0;  // median ms at 1 and 2 threads
  double relative = 1;      // ms1 / the knob's cheapest ms1 (of the settings that are not the reference)
  Metrics error{};
  Image image{};
};

struct KnobResult {
  std::string id, title, scene, reference, why, buys;
  std::vector<SettingResult> settings;
};

struct Report {
  Options options{};
  std::string date, machine;
  std::vector<KnobResult> knobs;
  double seconds = 0;  // the whole run
};

using Clock = std::chrono::steady_clock;

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Times `render` at `threads`: warm-up runs, then the median of `runs`. The image of the last run.
inline double time_ms(const RenderFn& render, int threads, const Options& o, Image& image) {
  for (int i = 0; i < o.warmup; ++i) image = render(threads);
  std::vector<double> ms;
  for (int i = 0; i < std::max(1, o.runs); ++i) {
    const auto t0 = Clock::now();
    image = render(threads);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return median(ms);
}

// The render targets, one per size, made once and reused: on this kind of virtual machine the
// first touch of a fresh page costs about 10 µs, so a render into new memory each time would
// time the kernel's page faults (20 ms of a 1 ms draw at 640x360), not the drawing. (run() also
// asks malloc to keep freed memory, for the images the renders hand back.)
inline RenderTarget& scratch_target(int width, int height, glass::ColorFormat format = glass::ColorFormat::rgba32f) {
  static std::map<std::tuple<int, int, glass::ColorFormat>, std::unique_ptr<RenderTarget>> targets;
  std::unique_ptr<RenderTarget>& t = targets[{width, height, format}];
  if (!t) t = std::make_unique<RenderTarget>(width, height, glass::TargetOptions{.color_format = format});
  return *t;
}

// ---- Shaders the knobs' scenes use -------------------------------------------------------------

// A textured surface whose LOD derivatives are either exact (analytic, f.dFdx()) or a GPU's
// 2x2-quad differences (f.dFdx_quad()).
struct TexturedShader {
  struct Varyings {
    vec2 uv;
  };
  mat4 view_projection{1};
  glass::Sampler2D sampler{};
  bool quad_derivatives = false;

  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    return {view_projection * vec4(in.position, 1.0f), {in.uv}};
  }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const {
    const vec2 dx = quad_derivatives ? f.dFdx_quad().uv : f.dFdx().uv;
    const vec2 dy = quad_derivatives ? f.dFdy_quad().uv : f.dFdy().uv;
    return glass::texture_grad(sampler, f.varyings.uv, dx, dy);
  }
  // The same over 8 lanes (the wide path, which the renders below take at every thread count):
  // there the quad differences are differences between lanes, no interpolation at all, as on
  // a GPU, while the exact derivatives are computed per lane.
  struct WideVaryings {
    glass::WVec2 uv;
  };
  glass::WideColor fragment(const glass::WideFragment<Varyings, WideVaryings>& f) const {
    const glass::WVec2 dx = quad_derivatives ? f.dFdx_quad().uv : f.dFdx().uv;
    const glass::WVec2 dy = quad_derivatives ? f.dFdy_quad().uv : f.dFdy().uv;
    return {glass::texture_grad(sampler, f.varyings.uv, dx, dy, f.active)};
  }
};

// One colour, no varyings: coverage and depth alone.
struct ColorShader {
  struct Varyings {};
  mat4 view_projection{1};
  vec4 color{1};
  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    return {view_projection * vec4(in.position, 1.0f), {}};
  }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>&) const { return color; }
};

// ---- 1, 2. Texture filtering and LOD derivatives: lesson 3's receding checkerboard ------------

inline mat4 ground_view_projection(int width, int height) {
  using namespace texture_filtering;
  const vec3 eye(0, kEyeHeight, 0), ahead(0, -std::sin(glm::radians(kPitch)), -std::cos(glm::radians(kPitch)));
  return glm::perspective(glm::radians(kFovY), float(width) / float(height), 0.1f, 2 * kFar) *
         glm::lookAt(eye, eye + ahead, vec3(0, 1, 0));
}

// The ground at width × height, or supersampled factor × factor and resolved.
inline Image render_ground(const glass::Texture& checker, const glass::SamplerState& state, bool quad, int width,
                           int height, int threads, int factor = 1) {
  RenderTarget& target = scratch_target(width * factor, height * factor);
  target.clear(texture_filtering::kSky, 1.0f, threads);  // the clear on the draw's threads too
  const TexturedShader shader{ground_view_projection(width, height), {&checker, state}, quad};
  glass::draw(target, texture_filtering::make_ground(), shader,
              {.cull = glass::Cull::back, .threads = threads, .shading = glass::ShadingPath::wide});
  return factor == 1 ? target.image() : box_resolve(target.image(), factor);
}

// ---- 3. Interpolation: a textured floor at a steep angle --------------------------------------

// A 6 × 12 floor from just below the eye to 12 units ahead, 4 checks per unit, seen from 1 unit
// up looking 25° down: the far end is a twelfth of the near end's width on screen, so screen-
// linear (affine) uvs bend the checks and break along the quad's diagonal. `cells` × `cells`
// quads (2 triangles each): the classic fix for affine mapping is to subdivide.
inline glass::Mesh make_floor(int cells) {
  glass::Mesh m;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const float x = -3 + 6 * float(i) / float(cells), z = 0.5f - 12 * float(j) / float(cells);
      m.vertices.push_back({{x, 0, z}, {0, 1, 0}, {x / 4, -z / 4}, vec4(0)});
    }
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const auto a = std::uint32_t(j * (cells + 1) + i), b = a + 1, c = a + std::uint32_t(cells + 1), d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});  // counter-clockwise seen from above
    }
  return m;
}

inline Image render_floor(const glass::Texture& checker, const glass::Mesh& floor, glass::Interpolation interpolation,
                          int width, int height, int threads, int factor = 1) {
  RenderTarget& target = scratch_target(width * factor, height * factor);
  target.clear(texture_filtering::kSky, 1.0f, threads);
  const vec3 eye(0, 1, 0), ahead(0, -std::sin(glm::radians(25.0f)), -std::cos(glm::radians(25.0f)));
  const mat4 vp = glm::perspective(glm::radians(60.0f), float(width) / float(height), 0.05f, 100.0f) *
                  glm::lookAt(eye, eye + ahead, vec3(0, 1, 0));
  const TexturedShader shader{vp, {&checker, {.mip_filter = glass::MipFilter::linear}}, false};
  glass::draw(target, floor, shader, {.cull = glass::Cull::back, .interpolation = interpolation, .threads = threads});
  return factor == 1 ? target.image() : box_resolve(target.image(), factor);
}

// ---- 4. Sub-pixel precision: thin spokes turning slowly ----------------------------------------

// 24 spokes, each a sliver 0.5° wide from radius 0.08 to 0.95 of the half height, turned by
// frame × 0.03°: over the frames each vertex moves by a fraction of a pixel. With fewer bits the
// vertices jump between grid points and the thin edges crawl instead of turning smoothly.
inline constexpr int kSpokeFrames = 8;
inline glass::Mesh make_spokes(int frame, float aspect) {
  glass::Mesh m;
  const double turn = glm::radians(0.03 * frame), half_width = glm::radians(0.25);
  for (int s = 0; s < 24; ++s) {
    const double a = turn + 2 * std::numbers::pi * s / 24;
    const auto at = [&](double r, double angle) {
      return glass::MeshVertex{{float(r * std::cos(angle) / aspect), float(r * std::sin(angle)), 0.5f},
                               {0, 0, 1}, {0, 0}, vec4(0)};
    };
    const auto base = std::uint32_t(m.vertices.size());
    m.vertices.push_back(at(0.08, a));
    m.vertices.push_back(at(0.95, a - half_width));
    m.vertices.push_back(at(0.95, a + half_width));
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
  }
  return m;
}

// The frames side by side in one image (each width × height), so the metrics cover every frame.
inline Image render_spokes(int bits, int width, int height, int threads) {
  Image out(width * kSpokeFrames, height);
  for (int frame = 0; frame < kSpokeFrames; ++frame) {
    RenderTarget& target = scratch_target(width, height);
    target.clear(vec4(0, 0, 0, 1), 1.0f, threads);
    glass::draw(target, make_spokes(frame, float(width) / float(height)), ColorShader{mat4(1), vec4(1)},
                {.threads = threads, .subpixel_bits = bits});
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) out.at(frame * width + x, y) = target.color(x, y);
  }
  return out;
}

// ---- 5. Supersampling: the showcase scene through render() ------------------------------------

inline Image render_showcase(const glass::Scene& scene, int samples, int width, int height, int threads) {
  return glass::render(scene, {.width = width, .height = height, .samples = samples, .threads = threads}).image;
}

// ---- 6, 7, 8. Shading models, mesh detail, tangent frames: lesson 7's assets -------------------

struct LitAssets {
  glass::Mesh high;
  glass::Mesh low, mid;        // simplified, lecture tangents
  glass::Mesh low_mikk;        // the low-poly mesh with MikkTSpace tangents
  glass::Texture low_map, mid_map, low_mikk_map;  // baked for each (tangent space, OpenGL)
};

inline std::unique_ptr<LitAssets> make_lit_assets(const Options& o) {
  auto a = std::make_unique<LitAssets>();
  a->high = lod_normal_map::make_detailed_sphere(o.mesh_resolution);
  const glass::BakeOptions bake{.max_distance = 0.2f};
  a->low = glass::simplify(a->high, o.low_triangles).mesh;
  a->mid = glass::simplify(a->high, o.mid_triangles).mesh;
  a->low_mikk = a->low;
  glass::generate_tangents(a->low);
  glass::generate_tangents(a->mid);
  glass::generate_tangents(a->low_mikk, glass::TangentMethod::mikktspace);
  a->low_map = glass::Texture(glass::bake_normal_map(a->high, a->low, o.map_size, bake));
  a->mid_map = glass::Texture(glass::bake_normal_map(a->high, a->mid, o.map_size, bake));
  a->low_mikk_map = glass::Texture(glass::bake_normal_map(a->high, a->low_mikk, o.map_size, bake));
  return a;
}

enum class Lit { flat, gouraud, phong, world_space_map, tangent_space_map };

// `format`: the target's colour (the target knob); the image read back as linear floats (an 8-bit
// target's bytes decoded, Srgb8Tables::decode).
inline Image render_lit(const glass::Mesh& mesh, Lit how, const glass::Texture* map, int width, int height,
                        int threads, glass::ColorFormat format = glass::ColorFormat::rgba32f) {
  using namespace lod_normal_map;
  RenderTarget& target = scratch_target(width, height, format);
  target.clear(vec4(0.02f, 0.02f, 0.03f, 1.0f), 1.0f, threads);
  const float aspect = float(width) / float(height);
  const auto lit = [&](auto s) {
    s.model = mat4(1);
    s.view_projection = kCamera.view_projection(aspect);
    s.normals = glass::normal_matrix(mat4(1));
    s.lights = &lights();
    s.material = kMaterial;
    s.eye = kCamera.eye;
    return s;
  };
  glass::DrawOptions options{.cull = glass::Cull::back, .threads = threads};
  const glass::Sampler2D sampler{map, {.mip_filter = glass::MipFilter::linear, .wrap_u = glass::Wrap::clamp_to_edge,
                                       .wrap_v = glass::Wrap::clamp_to_edge}};
  switch (how) {
    case Lit::flat:
      options.interpolation = glass::Interpolation::flat;
      glass::draw(target, mesh, lit(glass::FlatShader{}), options);
      break;
    case Lit::gouraud: glass::draw(target, mesh, lit(glass::GouraudShader{}), options); break;
    case Lit::phong: glass::draw(target, mesh, lit(glass::PhongShader{}), options); break;
    case Lit::world_space_map: {
      glass::WorldSpaceNormalMapShader s = lit(glass::WorldSpaceNormalMapShader{});
      s.normal_map = sampler;
      glass::draw(target, mesh, s, options);
      break;
    }
    case Lit::tangent_space_map: {
      glass::TangentSpaceNormalMapShader s = lit(glass::TangentSpaceNormalMapShader{});
      s.normal_map = sampler;
      glass::draw(target, mesh, s, options);
      break;
    }
  }
  return target.read_image();
}

// ---- 9. Depth: six pairs of near-coplanar panels, from 50 m to 1.6 km -------------------------

// Six panels at 50, 100, 200, ... 1600 m (each 26 % of its distance across, so all look the same
// size), turned 40 degrees about the vertical so their depth varies across them; in front of
// each a red panel a little larger, 0.02 % of the distance nearer. The blue panels are drawn first; wherever a red panel is, it must win. Pixels that
// show blue are z-fighting. The eye at the origin, near 0.05 m (or 0.5), far 3 km.
inline constexpr float kPanelGap = 0.0002f;  // of the distance: 1 cm at 50 m, 32 cm at 1.6 km
inline glass::Mesh make_panels(bool front) {
  glass::Mesh m;
  for (int i = 0; i < 6; ++i) {
    // The blue panel a little smaller, so the red one hides it entirely when depth is exact.
    const float d = 50.0f * float(1 << i), half = (front ? 0.13f : 0.12f) * d;
    const vec3 centre(0.4f * d * float(i % 3 - 1), 0.17f * d * (i < 3 ? 1.0f : -1.0f), -d);
    const float a = glm::radians(40.0f);
    const vec3 right(std::cos(a), 0, std::sin(a)), up(0, 1, 0), toward(-std::sin(a), 0, std::cos(a));
    const vec3 c = centre + (front ? kPanelGap * d : 0.0f) * toward;
    const auto base = std::uint32_t(m.vertices.size());
    for (const vec2 corner : {vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, 1)})
      m.vertices.push_back({c + half * (corner.x * right + corner.y * up), toward, {0, 0}, vec4(0)});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return m;
}

inline const vec4 kBack(0.1f, 0.45f, 0.95f, 1), kFront(0.95f, 0.3f, 0.1f, 1);

// Standard depth: clear to 1, CompareOp::less; reversed: clear to 0, CompareOp::greater.
// front_only: the reference, the red panels alone (what exact depth would show).
inline Image render_panels(bool reversed, float near, bool front_only, int width, int height, int threads) {
  glass::Camera camera{.eye = vec3(0), .target = vec3(0, 0, -1), .fov_y_degrees = 40, .near = near, .far = 3000};
  camera.reversed_depth = reversed;
  const mat4 vp = camera.view_projection(float(width) / float(height));
  RenderTarget& target = scratch_target(width, height);
  target.clear(texture_filtering::kSky, reversed ? 0.0f : 1.0f, threads);
  const glass::DrawOptions options{.cull = glass::Cull::back,
                                   .depth_compare = reversed ? glass::CompareOp::greater : glass::CompareOp::less,
                                   .threads = threads};
  static const glass::Mesh back = make_panels(false), front = make_panels(true);
  if (!front_only) glass::draw(target, back, ColorShader{vp, kBack}, options);
  glass::draw(target, front, ColorShader{vp, kFront}, options);
  return target.image();
}

// ---- The knobs ---------------------------------------------------------------------------------

// Everything the knobs draw, made once before any clock starts.
struct Assets {
  glass::Texture checker = texture_filtering::make_checkerboard();
  glass::Mesh floor2 = make_floor(1), floor16 = make_floor(16);
  glass::Scene showcase = glass::showcase_scene();
  std::unique_ptr<LitAssets> lit;
};

inline std::vector<Knob> knobs(const Assets& a, const Options& o) {
  const int w = o.width, h = o.height, f = o.reference_factor;
  using glass::Filter, glass::MipFilter, glass::SamplerState;
  const SamplerState nearest{.mag_filter = Filter::nearest, .min_filter = Filter::nearest}, bilinear{},
      trilinear{.mip_filter = MipFilter::linear};
  const auto aniso = [&](int n) { return SamplerState{.mip_filter = MipFilter::linear, .max_anisotropy = n}; };
  const glass::Texture* checker = &a.checker;
  const auto ground = [=](SamplerState s, bool quad, int factor = 1) -> RenderFn {
    return [=](int t) { return render_ground(*checker, s, quad, w, h, t, factor); };
  };
  const std::string ground_reference =
      std::to_string(f) + "x" + std::to_string(f) + " samples per pixel (bilinear from level 0), box-filtered";
  std::vector<Knob> k;

  k.push_back({"filtering", "Texture filtering",
               "Lesson 3's checkerboard ground receding to the horizon (4,000 units, 1,000 repeats): near the eye a "
               "pixel covers a fraction of a texel, near the horizon hundreds, mostly along the view direction.",
               ground_reference, "Mipmaps remove the moiré that point and bilinear sampling of far texels make; "
               "anisotropic probes along the footprint's long axis take back the sharpness trilinear blurs away.",
               {{"nearest", ground(nearest, false)},
                {"bilinear", ground(bilinear, false)},
                {"trilinear", ground(trilinear, false)},
                {"anisotropic 2x", ground(aniso(2), false)},
                {"anisotropic 4x", ground(aniso(4), false)},
                {"anisotropic 8x", ground(aniso(8), false)},
                {"anisotropic 16x", ground(aniso(16), false)},
                {"reference: " + std::to_string(f * f) + " samples per pixel", ground(bilinear, false, f), true, "ground reference"}}});

  k.push_back({"derivatives", "Derivatives for the level of detail",
               "The same ground: the LOD comes from the screen-space derivatives of uv, either a GPU's differences "
               "across each 2x2 quad (one value for 4 pixels, a one-sided difference) or Glass's exact analytic ones.",
               ground_reference, "Exact derivatives give each pixel the level of its own footprint instead of a "
               "difference across its quad; the quad differences are the cheaper (on Glass's wide path, as on a GPU, "
               "they are differences between the lanes of a quad, with no interpolation, while the exact ones are "
               "computed per pixel); on this plane the two errors are within a few percent of each other.",
               {{"trilinear, 2x2 quad differences", ground(trilinear, true)},
                {"trilinear, analytic", ground(trilinear, false)},
                {"anisotropic 16x, 2x2 quad differences", ground(aniso(16), true)},
                {"anisotropic 16x, analytic", ground(aniso(16), false)},
                {"reference: " + std::to_string(f * f) + " samples per pixel", ground(bilinear, false, f), true, "ground reference"}}});

  const glass::Mesh* floor2 = &a.floor2;
  const glass::Mesh* floor16 = &a.floor16;
  const auto floor = [=](const glass::Mesh* m, glass::Interpolation i, int factor = 1) -> RenderFn {
    return [=](int t) { return render_floor(*checker, *m, i, w, h, t, factor); };
  };
  k.push_back({"interpolation", "Interpolation: affine vs perspective-correct",
               "A 6 x 12 checkerboard floor at a steep angle (the eye 1 unit up, 25 degrees down, the far end a "
               "twelfth of the near end's width on screen), trilinear.",
               "perspective-correct, " + std::to_string(f) + "x" + std::to_string(f) + " samples per pixel, box-filtered",
               "Dividing by w per pixel puts the texture where the surface is; screen-linear uvs bend the checks and "
               "break them along every triangle's diagonal (subdividing only shortens the breaks).",
               {{"affine, 2 triangles", floor(floor2, glass::Interpolation::noperspective)},
                {"affine, 512 triangles", floor(floor16, glass::Interpolation::noperspective)},
                {"perspective-correct, 2 triangles", floor(floor2, glass::Interpolation::perspective)},
                {"reference: perspective-correct, " + std::to_string(f * f) + " samples per pixel", floor(floor2, glass::Interpolation::perspective, f), true}}});

  const auto spokes = [=](int bits) -> RenderFn { return [=](int t) { return render_spokes(bits, w, h, t); }; };
  k.push_back({"subpixel", "Sub-pixel precision",
               std::to_string(kSpokeFrames) + " frames of 24 spokes, each a triangle 0.5 degrees wide, turning by "
               "0.03 degrees a frame (the frames side by side): every vertex moves by a fraction of a pixel a frame.",
               "8 fractional bits (1/256 pixel, the default and the most Glass offers), the same sampling",
               "With 0 bits every vertex jumps from pixel corner to pixel corner, so slowly turning edges stand still "
               "and then jump (they crawl); 4 bits leave jumps of 1/16 pixel.",
               {{"0 bits (whole pixels)", spokes(0)}, {"4 bits (1/16 pixel)", spokes(4)},
                {"8 bits (1/256 pixel)", spokes(8), true}}});

  const glass::Scene* showcase = &a.showcase;
  const auto samples = [=](int n) -> RenderFn { return [=](int t) { return render_showcase(*showcase, n, w, h, t); }; };
  k.push_back({"supersampling", "Anti-aliasing by supersampling",
               "The default showcase scene (render() with RenderSettings::samples): the shading models, textures and "
               "normal maps side by side, with many silhouettes and texture edges.",
               "64 samples per pixel (8x8 ordered grid), box filter", "More samples per pixel average away the "
               "staircase at edges and the shimmer in detail; the resolve is a box filter over an ordered n x n grid "
               "(the mean of the samples in the pixel). Times include render()'s set-up (meshes, textures).",
               {{"1 sample", samples(1)}, {"4 samples (2x2)", samples(4)}, {"16 samples (4x4)", samples(16)},
                {"64 samples (8x8)", samples(64), true}}});

  const LitAssets* l = a.lit.get();
  const auto lit = [=](const glass::Mesh* m, Lit how, const glass::Texture* map) -> RenderFn {
    return [=](int t) { return render_lit(*m, how, map, w, h, t); };
  };
  const std::string high_tris = lod_normal_map::with_commas(l->high.indices.size() / 3),
                    low_tris = lod_normal_map::with_commas(l->low.indices.size() / 3),
                    mid_tris = lod_normal_map::with_commas(l->mid.indices.size() / 3);
  const Setting high{"Phong, high poly (" + high_tris + " triangles)", lit(&l->high, Lit::phong, nullptr), true, "high"};
  const std::string lesson7 = "Lesson 7's cratered sphere: the high-poly mesh (" + high_tris +
                              " triangles), its meshoptimizer simplification to " + low_tris +
                              " triangles, and a tangent-space normal map baked from one onto the other";
  k.push_back({"shading", "Shading model",
               lesson7 + " (" + std::to_string(o.map_size) + "x" + std::to_string(o.map_size) +
                   "). The low-poly mesh lit four ways.",
               "Phong on the high-poly mesh", "Per-pixel lighting rounds the facets' highlights; the normal map brings "
               "back the shading of the detail the simplification removed (not its silhouette).",
               {{"flat, low poly", lit(&l->low, Lit::flat, nullptr)},
                {"Gouraud, low poly", lit(&l->low, Lit::gouraud, nullptr)},
                {"Phong, low poly", lit(&l->low, Lit::phong, nullptr)},
                {"normal-mapped, low poly", lit(&l->low, Lit::world_space_map, &l->low_map)},
                high}});

  k.push_back({"mesh", "Mesh detail", lesson7 + ", and one to " + mid_tris + " triangles with its own map.",
               "Phong on the high-poly mesh", "A baked normal map does for a few hundred triangles much of what "
               "thousands more triangles do, at a fraction of the high-poly mesh's time.",
               {{"Phong, " + low_tris + " triangles", lit(&l->low, Lit::phong, nullptr)},
                {"normal-mapped, " + low_tris + " triangles", lit(&l->low, Lit::world_space_map, &l->low_map)},
                {"Phong, " + mid_tris + " triangles", lit(&l->mid, Lit::phong, nullptr)},
                {"normal-mapped, " + mid_tris + " triangles", lit(&l->mid, Lit::world_space_map, &l->mid_map)},
                high}});

  k.push_back({"tangents", "Tangent frames",
               "The " + low_tris + "-triangle sphere with a normal map baked against MikkTSpace frames (the asset a "
               "MikkTSpace baker would ship), shown with the lecture's tangents or MikkTSpace's, and with the frame "
               "re-orthonormalised per vertex (TangentSpaceNormalMapShader: light and eye taken into tangent space "
               "at the vertices and interpolated) or per fragment (WorldSpaceNormalMapShader, as the baker does).",
               "MikkTSpace frames re-orthonormalised per fragment: the map decoded exactly as it was baked (the "
               "error against the high-poly mesh, mostly the silhouette, is the shading knob's)",
               "Only the frames the map was baked with decode it as baked: other tangents turn every mapped normal "
               "a little, and per-vertex frames bend it between the vertices of these large triangles.",
               {{"lecture tangents, per vertex", lit(&l->low, Lit::tangent_space_map, &l->low_mikk_map)},
                {"lecture tangents, per fragment", lit(&l->low, Lit::world_space_map, &l->low_mikk_map)},
                {"MikkTSpace, per vertex", lit(&l->low_mikk, Lit::tangent_space_map, &l->low_mikk_map)},
                {"MikkTSpace, per fragment", lit(&l->low_mikk, Lit::world_space_map, &l->low_mikk_map), true}}});

  const auto panels = [=](bool reversed, float near, bool only) -> RenderFn {
    return [=](int t) { return render_panels(reversed, near, only, w, h, t); };
  };
  k.push_back({"depth", "Depth: standard vs reversed float",
               "Six blue panels at 50, 100, 200, 400, 800 and 1,600 m, turned 40 degrees, each with a red one 0.02 % "
               "of its distance in front (near 0.05 m, far 3 km); the blue drawn first. Pixels off are z-fighting: "
               "blue showing through red.",
               "the red panels alone (what exact depth would show)", "Standard depth crowds distant depths against 1.0, "
               "where float steps are 2^-24 apart; reversed depth puts them near 0, where float is finest. Moving "
               "the near plane out helps standard depth, at the price of clipping what is near.",
               {{"standard, near 0.05 m", panels(false, 0.05f, false)},
                {"standard, near 0.5 m", panels(false, 0.5f, false)},
                {"reversed, near 0.05 m", panels(true, 0.05f, false)},
                {"reference: the red panels alone", panels(true, 0.05f, true), true}}});

  const auto target = [=](glass::ColorFormat format) -> RenderFn {
    return [=](int t) { return render_lit(l->low, Lit::phong, nullptr, w, h, t, format); };
  };
  k.push_back({"target", "Colour target: 8-bit sRGB vs float",
               "The " + low_tris + "-triangle sphere lit per pixel (Phong, the shading knob's), into a target of 8-bit "
               "sRGB RGBA (ColorFormat::srgb8_alpha8, GL's SRGB8_ALPHA8: 4 bytes a pixel, each write encoded once by "
               "a table) or of linear floats (rgba32f, the default: 16 bytes a pixel). Times include reading the "
               "image back (the 8-bit one decoded).",
               "the float target (linear floats, unquantised)",
               "The 8-bit target keeps what a display shows: its error is the rounding to 256 sRGB levels, half a "
               "level at most (1/510 = 0.00196), the same rounding a PNG save of the float image does, so no pixel "
               "is off by more than a level; it writes a quarter of the bytes. The float target keeps values above 1 "
               "and the fractions between levels, for a later pass (blending, tone mapping, an EXR) to use.",
               {{"8-bit sRGB (srgb8_alpha8)", target(glass::ColorFormat::srgb8_alpha8)},
                {"float (rgba32f)", target(glass::ColorFormat::rgba32f), true}}});
  return k;
}

// ---- Running and writing -------------------------------------------------------------------------

inline std::string fixed(double v, int decimals) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

inline std::string significant(double v, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

inline std::string percent(double share) { return fixed(100 * share, share < 0.001 && share > 0 ? 4 : 2); }

// A file name from a setting's name: lower case, letters and digits, runs of anything else "_".
inline std::string slug(const std::string& name) {
  std::string s;
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      s += char(std::tolower(static_cast<unsigned char>(c)));
    else if (!s.empty() && s.back() != '_')
      s += '_';
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s;
}

// One sentence with the numbers: the first setting (the least accurate step) against the most
// accurate setting that is not the reference.
inline std::string buys(const KnobResult& k) {
  const SettingResult* first = nullptr;
  const SettingResult* best = nullptr;
  for (const SettingResult& s : k.settings) {
    if (s.reference) continue;
    if (!first) first = &s;
    if (!best || s.error.rmse < best->error.rmse) best = &s;
  }
  if (!first) return "";
  const SettingResult* reference = nullptr;
  std::size_t others = 0;
  for (const SettingResult& s : k.settings) {
    if (s.reference)
      reference = &s;
    else
      ++others;
  }
  if (others == 1 && reference)  // one setting against its reference (the target knob): what the step costs and buys
    return "From " + first->name + " to " + reference->name + ": RMSE " + significant(first->error.rmse) + " → 0 (largest " +
           "difference " + significant(first->error.max_error) + ", pixels off " + percent(first->error.share_off) +
           " %), for " + fixed(reference->ms1 / first->ms1, 2) + "x the time at 1 thread.";
  if (first == best) return first->name + " is already the most accurate setting short of the reference.";
  std::string s = "From " + first->name + " to " + best->name + ": RMSE " + significant(first->error.rmse) + " → " +
                  significant(best->error.rmse);
  if (best->error.rmse > 0) s += " (" + significant(first->error.rmse / best->error.rmse, 3) + "x less)";
  s += ", pixels off " + percent(first->error.share_off) + " % → " + percent(best->error.share_off) + " %, for " +
       fixed(best->ms1 / first->ms1, 2) + "x the time at 1 thread.";
  return s;
}

inline Report run(const Options& o, std::ostream& log) {
  const auto start = Clock::now();
  if (o.width < 16 || o.height < 16 || o.width > 4096 || o.height > 4096)
    throw glass::Error("accuracy_cost: size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                       " is out of range [16, 4096] a side");
  if (o.runs < 1 || o.warmup < 0) throw glass::Error("accuracy_cost: runs must be >= 1 and warm-up >= 0");
  // Freed memory stays with the process (see scratch_target): up to malloc's largest mmap
  // threshold (32 MiB), blocks come from the heap, and the heap is not trimmed.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  log << "making the assets (lesson 7's mesh at resolution " << o.mesh_resolution << ", simplified, baked 3 times)\n";
  Assets assets;
  assets.lit = make_lit_assets(o);
  Report report;
  report.options = o;
  std::map<std::string, SettingResult> shared;
  for (const Knob& knob : knobs(assets, o)) {
    KnobResult r{knob.id, knob.title, knob.scene, knob.reference, knob.why, "", {}};
    for (const Setting& s : knob.settings) {
      if (!s.shared.empty() && shared.count(s.shared)) {
        SettingResult copy = shared.at(s.shared);
        copy.name = s.name;
        r.settings.push_back(copy);
        continue;
      }
      SettingResult result{s.name, s.reference, 0, 0, 1, {}, {}};
      Image at_two;
      result.ms1 = time_ms(s.render, 1, o, result.image);
      result.ms2 = time_ms(s.render, 2, o, at_two);
      if (at_two.pixels != result.image.pixels)
        throw glass::Error("accuracy_cost: " + knob.id + " / " + s.name + ": the image at 2 threads differs from 1");
      log << "  " << knob.id << ": " << s.name << ": " << fixed(result.ms1, 2) << " ms (1 thread), "
          << fixed(result.ms2, 2) << " ms (2)" << std::endl;  // flushed: the run takes minutes
      if (!s.shared.empty()) shared.emplace(s.shared, result);
      r.settings.push_back(std::move(result));
    }
    const auto ref = std::find_if(r.settings.begin(), r.settings.end(), [](const SettingResult& s) { return s.reference; });
    if (ref == r.settings.end()) throw glass::Error("accuracy_cost: knob " + knob.id + " has no reference");
    const Image reference = ref->image;
    double cheapest = std::numeric_limits<double>::infinity();
    for (const SettingResult& s : r.settings)
      if (!s.reference) cheapest = std::min(cheapest, s.ms1);  // the reference may draw less (depth's)
    for (SettingResult& s : r.settings) {
      s.error = compare(s.image, reference);
      s.relative = s.ms1 / cheapest;
    }
    r.buys = buys(r);
    report.knobs.push_back(std::move(r));
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

// The report's picture: error against time as small multiples, a panel per knob (tradeoff_panels).
inline Image tradeoff_picture(const std::vector<ChartCurve>& curves, const std::string& measured) {
  return tradeoff_panels(curves, {"What accuracy costs in time: error against time, a panel per knob",
                                  measured + ". References (error 0, often far slower) are in the tables.",
                                  "time relative to the knob's cheapest setting (1 thread, log scale)",
                                  "RMSE against the knob's reference (sRGB, log scale)"});
}

// The picture again from a report already written (report.csv's numbers; each knob's title and
// the measuring line from report.md, whose knob sections come in report.csv's order), so a new
// picture does not need a new measurement: accuracy_cost --chart-from out/accuracy.
inline void redraw_picture(const fs::path& dir) {
  std::ifstream md_in(dir / "report.md"), csv_in(dir / "report.csv");
  if (!md_in || !csv_in) throw glass::Error("accuracy_cost: --chart-from needs report.md and report.csv in " + dir.string());
  std::vector<std::string> titles;
  std::string measured = "measured earlier";
  for (std::string line; std::getline(md_in, line);) {
    if (line.rfind("## ", 0) == 0) titles.push_back(line.substr(3));
    if (line.rfind("Measured ", 0) == 0 && line.find(" by ") != std::string::npos) {
      measured = line.substr(9, line.find(" by ") - 9);
      if (const std::size_t on = measured.find(" on "); on != std::string::npos) measured.replace(on, 4, ", ");
      if (line.find("in its fast mode") != std::string::npos) measured += " (fast mode)";
    }
  }
  std::vector<ChartCurve> curves;
  std::vector<std::string> ids;
  std::string line;
  std::getline(csv_in, line);  // the header
  for (int number = 2; std::getline(csv_in, line); ++number) {
    // knob,"setting",reference,ms_1_thread,ms_2_threads,time_relative,rmse,...: the setting is quoted
    const std::size_t q0 = line.find(",\""), q1 = line.find("\",", q0 + 2);
    if (q0 == std::string::npos || q1 == std::string::npos)
      throw glass::Error("accuracy_cost: " + (dir / "report.csv").string() + ":" + std::to_string(number) + ": not a report row");
    const std::string id = line.substr(0, q0), setting = line.substr(q0 + 2, q1 - q0 - 2);
    std::vector<std::string> fields;
    std::istringstream rest(line.substr(q1 + 2));
    for (std::string f; std::getline(rest, f, ',');) fields.push_back(f);
    if (fields.size() < 5)
      throw glass::Error("accuracy_cost: " + (dir / "report.csv").string() + ":" + std::to_string(number) + ": too few columns");
    if (ids.empty() || ids.back() != id) {
      if (ids.size() >= titles.size())
        throw glass::Error("accuracy_cost: " + (dir / "report.md").string() + " has fewer knob sections than report.csv has knobs");
      ids.push_back(id);
      curves.push_back({titles[ids.size() - 1], {}});
    }
    if (fields[0] == "0") curves.back().points.push_back({setting, std::stod(fields[3]), std::stod(fields[4])});
  }
  glass::save_image(dir / "tradeoff.png", tradeoff_picture(curves, measured));
}

inline void write_report(const Report& report, const fs::path& dir) {
  fs::create_directories(dir);
  const Options& o = report.options;
  std::vector<ChartCurve> curves;
  std::ostringstream md, csv;
  md << "# What accuracy costs in time\n\n"
     << "Measured " << report.date << " on " << report.machine << " by `examples/08_accuracy_cost`"
     << (o.fast ? " in its fast mode (the test suite's: small, one run, times meaningless)" : "") << ".\n"
     << "Images " << o.width << "x" << o.height << "; each time the median of " << o.runs << " renders after "
     << o.warmup << " warm-up, the draw alone (assets made before the clock starts). The machine is shared and "
     << "noisy: read the times relative to each other (the \"time\" column: against the knob's cheapest setting, at "
     << "1 thread), measured side by side in one run. Errors against each knob's reference, on display values "
     << "(sRGB-encoded, 0 to 1, r g b): RMSE, PSNR = 20 log10(1/RMSE), the largest difference, and the share of "
     << "pixels off by more than 1/255. The whole run took " << fixed(report.seconds, 0) << " s.\n\n"
     << "![error against time](tradeoff.png)\n";
  csv << "knob,setting,reference,ms_1_thread,ms_2_threads,time_relative,rmse,psnr_db,max_error,pixels_off_percent\n";
  for (const KnobResult& k : report.knobs) {
    const fs::path kdir = dir / k.id;
    fs::create_directories(kdir);
    md << "\n## " << k.title << "\n\n" << k.scene << " Reference: " << k.reference << ".\n\n"
       << "| setting | ms, 1 thread | ms, 2 threads | time | RMSE | PSNR dB | max | % pixels off |\n"
       << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    ChartCurve curve{k.title, {}};
    const SettingResult& reference = *std::find_if(k.settings.begin(), k.settings.end(),
                                                   [](const SettingResult& s) { return s.reference; });
    std::vector<std::pair<std::string, Image>> panels;
    for (const SettingResult& s : k.settings) {
      const std::string name = s.reference && s.name.rfind("reference", 0) != 0 ? s.name + " (reference)" : s.name;
      md << "| " << name << " | " << fixed(s.ms1, 2) << " | " << fixed(s.ms2, 2) << " | " << fixed(s.relative, 2)
         << "x | " << significant(s.error.rmse, 3) << " | " << (std::isinf(s.error.psnr) ? "∞" : fixed(s.error.psnr, 1)) << " | "
         << significant(s.error.max_error, 3) << " | " << percent(s.error.share_off) << " |\n";
      csv << k.id << ",\"" << s.name << "\"," << (s.reference ? 1 : 0) << "," << fixed(s.ms1, 3) << ","
          << fixed(s.ms2, 3) << "," << fixed(s.relative, 4) << "," << significant(s.error.rmse, 6) << ","
          << (std::isinf(s.error.psnr) ? "inf" : fixed(s.error.psnr, 3)) << "," << significant(s.error.max_error, 6)
          << "," << fixed(100 * s.error.share_off, 4) << "\n";
      if (!s.reference) curve.points.push_back({s.name, s.relative, s.error.rmse});  // the tables give the references
      const Image diff = heat_map(s.image, reference.image);
      glass::save_image(kdir / (slug(s.name) + ".png"), s.image);
      glass::save_image(kdir / (slug(s.name) + "_diff.png"), diff);
      panels.emplace_back(name, s.image);
      panels.emplace_back(s.reference ? "difference (none: the reference)" : "difference, RMSE " + significant(s.error.rmse), diff);
    }
    md << "\n" << k.why << " " << k.buys << "\n\n![" << k.title << "](" << k.id << "/sheet.png)\n";
    glass::save_image(kdir / "sheet.png", contact_sheet(k.title + " (reference: " + k.reference + ")", panels, 2));
    curves.push_back(std::move(curve));
  }
  md << "\nDifference heat maps: the largest channel difference in 8-bit sRGB levels, black 0 to white 32 or more:\n\n"
     << "![heat map scale](heat_map_scale.png)\n";
  glass::save_image(dir / "heat_map_scale.png", heat_map_legend());
  glass::save_image(dir / "tradeoff.png", tradeoff_picture(curves, report.date + ", " + report.machine + (o.fast ? " (fast mode)" : "")));
  // The text files last, each written whole to a temporary name and renamed: no half report.
  const auto write_text = [](const fs::path& path, const std::string& text) {
    const fs::path tmp = path.string() + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary);
      out << text;
      if (!out.flush()) throw glass::Error("accuracy_cost: cannot write " + tmp.string());
    }
    fs::rename(tmp, path);
  };
  write_text(dir / "report.md", md.str());
  write_text(dir / "report.csv", csv.str());
}

}  // namespace accuracy_cost
