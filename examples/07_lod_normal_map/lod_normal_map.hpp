// Lesson 7, level of detail and normal maps: millions of triangles look like a few hundred
// plus a texture.
//
//   1. The high-poly mesh: a sphere made from a cube (each face an n × n grid pushed out to the
//      sphere), displaced along its normal by a fixed procedural detail (craters, ridges, fine
//      bumps). 12·n² triangles: n = 577 gives 3,995,148. Each cube face is one uv island of a
//      3 × 2 atlas, so the uv layout has no overlap and no pole.
//   2. The low-poly mesh: meshoptimizer simplifies it to ~500 triangles (simplify.hpp); its
//      normals are recomputed from its own faces and its tangents generated (tangents.hpp).
//   3. The normal map: the high-poly normals baked onto the low-poly uv layout (bake.hpp).
//   4. Three renders with the same camera and light: the high-poly mesh (Phong), the low-poly
//      mesh (Phong), the low-poly mesh with the normal map (WorldSpaceNormalMapShader, whose
//      per-fragment frame is the one the baker uses). Each panel is labelled with its triangle
//      count, its draw time and its RMSE against the high-poly render.
// The normal map brings back the shading of the detail, not its silhouette: the outline of the
// low-poly panels stays polygonal, and that is most of what error remains.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <glass.hpp>

namespace lod_normal_map {

// ---- 1. The high-poly mesh -------------------------------------------------------------------

// The displacement h(d) of the unit sphere along d (radius 1 + h), and its gradient ∇h as a
// function on 3D space, both in double. Fixed: the crater centres come from a fixed-seed
// generator, so the mesh is the same everywhere.
struct Detail {
  struct Crater {
    glm::dvec3 centre;  // on the unit sphere
    double radius;      // chord length to the rim
    double depth;
  };
  std::vector<Crater> craters;

  Detail() {
    // A 64-bit linear congruential generator (Knuth's MMIX constants), its top 53 bits as a
    // double in [0, 1): the same numbers on every platform (std:: distributions are not).
    std::uint64_t state = 20261212;
    const auto uniform = [&state] {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return double(state >> 11) * 0x1.0p-53;
    };
    for (int i = 0; i < 48; ++i) {
      const double z = 2 * uniform() - 1, phi = 2 * std::numbers::pi * uniform();
      const double s = std::sqrt(1 - z * z);
      const double radius = 0.08 + 0.27 * uniform() * uniform();  // many small, a few large
      craters.push_back({{s * std::cos(phi), z, s * std::sin(phi)}, radius, 0.22 * radius});
    }
  }

  // h and ∇h at p (a unit direction).
  //   crater:  with t = |p − c|² / ρ², f(t) = D·(−e^{−t/0.35} + 0.35·e^{−(t−1)²/0.08}): a bowl of
  //            depth ≈ D at the centre, a raised rim at t = 1; ∇f = f′(t) · 2(p − c)/ρ².
  //            Beyond t = 6 it is below 1e-8·D and skipped.
  //   ridges:  A·sin(k a·p + φ) for three axes a: long wavy ridges.
  //   bumps:   B·sin(f x)·sin(f y)·sin(f z) at two frequencies: the fine detail.
  void evaluate(glm::dvec3 p, double& h, glm::dvec3& gradient) const {
    h = 0;
    gradient = glm::dvec3(0);
    for (const Crater& c : craters) {
      const glm::dvec3 d = p - c.centre;
      const double t = glm::dot(d, d) / (c.radius * c.radius);
      if (t > 6) continue;
      const double bowl = std::exp(-t / 0.35), rim = 0.35 * std::exp(-(t - 1) * (t - 1) / 0.08);
      h += c.depth * (rim - bowl);
      const double df_dt = c.depth * (bowl / 0.35 - rim * 2 * (t - 1) / 0.08);
      gradient += df_dt * 2.0 * d / (c.radius * c.radius);
    }
    static const std::array<glm::dvec4, 3> ridges = {glm::dvec4(0.6, 0.8, 0.0, 0.3), glm::dvec4(-0.48, 0.36, 0.8, 1.7),
                                                     glm::dvec4(0.0, -0.6, 0.8, 4.1)};
    for (const glm::dvec4& r : ridges) {
      const double k = 11, a = 0.011, arg = k * glm::dot(glm::dvec3(r), p) + r.w;
      h += a * std::sin(arg);
      gradient += a * k * std::cos(arg) * glm::dvec3(r);
    }
    for (const glm::dvec2 fb : {glm::dvec2(37, 0.006), glm::dvec2(61, 0.003)}) {
      const double f = fb.x, b = fb.y;
      const double sx = std::sin(f * p.x), sy = std::sin(f * p.y), sz = std::sin(f * p.z);
      h += b * sx * sy * sz;
      gradient += b * f * glm::dvec3(std::cos(f * p.x) * sy * sz, sx * std::cos(f * p.y) * sz, sx * sy * std::cos(f * p.z));
    }
  }
};

// The uv island of cube face `face` (0..5): a cell of a 3 × 2 atlas, inset by kIslandMargin on
// every side so that the baker's padding has room.
inline constexpr double kIslandMargin = 0.0125;
inline glm::dvec4 island(int face) {  // u0, v0, u1, v1
  const double u0 = (face % 3) / 3.0, v0 = (face / 3) / 2.0;
  return {u0 + kIslandMargin, v0 + kIslandMargin, u0 + 1 / 3.0 - kIslandMargin, v0 + 0.5 - kIslandMargin};
}

// The detailed sphere: 6 faces × n × n cells × 2 triangles, 6·(n + 1)² vertices (each face its
// own, so the cube's edges are uv seams). Grid point (i, j) of a face sits at the integer cube
// coordinates N·n + (2i − n)·right + (2j − n)·up, mapped per axis by k ↦ tan(π/4 · k/n) (the
// equal-angle cube map, so cells are nearly equal on the sphere) and normalised to d. The
// same integers on two faces give the same d bit for bit, so the seams' duplicate vertices
// have identical positions (what meshoptimizer needs to see them as seams). The vertex is
// (1 + h(d))·d, with the analytic normal of that displaced surface,
//   n = normalize(d − ∇ₛh / (1 + h)),  ∇ₛh = ∇h − (∇h·d)d  (the gradient along the sphere),
// and uv = the face's island, u along `right`, v along `up` (counter-clockwise from outside).
// Precondition: 1 <= n <= 4096.
inline glass::Mesh make_detailed_sphere(int n) {
  if (n < 1 || n > 4096) throw glass::Error("make_detailed_sphere: n must be in 1..4096, got " + std::to_string(n));
  struct Face {
    glm::ivec3 normal, right, up;
  };
  // make_cube's faces: +z, +x, −z, −x, +y, −y.
  const std::array<Face, 6> faces = {{{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
                                      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
                                      {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
                                      {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
                                      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}}};
  const Detail detail;
  const auto warp = [n](int k) { return std::tan(std::numbers::pi / 4 * double(k) / double(n)); };
  glass::Mesh m;
  const std::size_t side = std::size_t(n) + 1;
  m.vertices.reserve(6 * side * side);
  m.indices.reserve(36 * std::size_t(n) * std::size_t(n));
  for (int f = 0; f < 6; ++f) {
    const Face& face = faces[std::size_t(f)];
    const glm::dvec4 uv = island(f);
    const auto base = std::uint32_t(m.vertices.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const glm::ivec3 k = face.normal * n + face.right * (2 * i - n) + face.up * (2 * j - n);
        const glm::dvec3 d = glm::normalize(glm::dvec3(warp(k.x), warp(k.y), warp(k.z)));
        double h;
        glm::dvec3 g;
        detail.evaluate(d, h, g);
        const glm::dvec3 along = g - glm::dot(g, d) * d;
        const glm::dvec3 normal = glm::normalize(d - along / (1 + h));
        const glm::dvec2 t(uv.x + (uv.z - uv.x) * i / n, uv.y + (uv.w - uv.y) * j / n);
        m.vertices.push_back({glm::vec3((1 + h) * d), glm::vec3(normal), glm::vec2(t), glm::vec4(0)});
      }
    const auto at = [&](int i, int j) { return base + std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (std::uint32_t v : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)})
          m.indices.push_back(v);
  }
  return m;
}

// ---- 2, 3. The low-poly mesh and its normal map ----------------------------------------------

struct Options {
  int resolution = 577;             // the high-poly mesh's cells per cube-face side: 12·n² triangles
  std::size_t low_triangles = 500;  // meshoptimizer's target
  int map_size = 1024;              // the baked normal map, square
  float max_distance = 0.2f;        // the baker's reach along ±N (the detail spans about ±0.12)
  int panel = 400;                  // each rendered panel, square
  bool show_times = true;           // false: no times in the labels (the golden image)
};

using Clock = std::chrono::steady_clock;
inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Assets {
  glass::Mesh high, low;
  glass::Image normal_map;  // tangent-space, OpenGL convention, rows top (v = 1) to bottom
  glass::SimplifyReport simplify_report;
  glass::BakeReport bake_report;
  double build_ms = 0, simplify_ms = 0, tangents_ms = 0, bake_ms = 0;
};

inline Assets make_assets(const Options& o) {
  Assets a;
  auto t0 = Clock::now();
  a.high = make_detailed_sphere(o.resolution);
  a.build_ms = ms_since(t0);
  t0 = Clock::now();
  glass::SimplifyResult simplified = glass::simplify(a.high, o.low_triangles);
  a.low = std::move(simplified.mesh);
  a.simplify_report = simplified.report;
  a.simplify_ms = ms_since(t0);
  t0 = Clock::now();
  glass::generate_tangents(a.low);
  a.tangents_ms = ms_since(t0);
  t0 = Clock::now();
  a.normal_map = glass::bake_normal_map(a.high, a.low, o.map_size, {.max_distance = o.max_distance}, &a.bake_report);
  a.bake_ms = ms_since(t0);
  return a;
}

// ---- 4. The renders --------------------------------------------------------------------------

inline const glass::Lights& lights() {
  static const glass::Lights l{.ambient = glm::vec3(0.04f),
                               .points = {{.position = glm::vec3(-3.5f, 3.0f, 3.5f), .color = glm::vec3(1.1f)}},
                               .directionals = {}};
  return l;
}
inline const glass::Camera kCamera{.eye = glm::vec3(0.4f, 0.9f, 3.3f), .target = glm::vec3(0), .fov_y_degrees = 40};
inline const glass::Material kMaterial{.diffuse = glm::vec3(0.72f, 0.6f, 0.48f), .specular = glm::vec3(0.25f),
                                       .shininess = 40};

enum class Kind { high, low, low_mapped };

struct Panel {
  glass::RenderTarget image;
  std::size_t triangles = 0;
  double draw_ms = 0;
};

// One panel, size × size: `kind` of the assets drawn with the shared camera, light and material.
inline Panel render_panel(const Assets& a, Kind kind, int size) {
  Panel p{glass::RenderTarget(size, size), 0, 0};
  p.image.clear(glm::vec4(0.02f, 0.02f, 0.03f, 1.0f));
  const glm::mat4 model(1.0f);
  const glm::mat4 vp = kCamera.view_projection(1.0f);
  const glass::DrawOptions options{.cull = glass::Cull::back};
  const glass::Mesh& mesh = kind == Kind::high ? a.high : a.low;
  p.triangles = mesh.indices.size() / 3;
  // The texture is made outside the timed draw; its mipmaps are built on first use, inside
  // it: that is part of what the map costs.
  const glass::Texture map(kind == Kind::low_mapped ? a.normal_map : glass::Image(1, 1));
  const auto t0 = Clock::now();
  // The uniforms both shaders share: same model, camera, light and material.
  const auto lit = [&](auto s) {
    s.model = model;
    s.view_projection = vp;
    s.normals = glass::normal_matrix(model);
    s.lights = &lights();
    s.material = kMaterial;
    s.eye = kCamera.eye;
    return s;
  };
  if (kind == Kind::low_mapped) {
    glass::WorldSpaceNormalMapShader s = lit(glass::WorldSpaceNormalMapShader{});
    s.normal_map = {&map, {.mip_filter = glass::MipFilter::linear, .wrap_u = glass::Wrap::clamp_to_edge,
                           .wrap_v = glass::Wrap::clamp_to_edge}};
    glass::draw(p.image, mesh, s, options);
  } else {
    glass::draw(p.image, mesh, lit(glass::PhongShader{}), options);
  }
  p.draw_ms = ms_since(t0);
  return p;
}

// The root-mean-square difference of two equal-sized renders over the whole frame, linear RGB
// (all pixels, all three channels: the background, equal in both, counts too).
inline double rmse(const glass::RenderTarget& a, const glass::RenderTarget& b) {
  if (a.width() != b.width() || a.height() != b.height())
    throw glass::Error("rmse: sizes differ: " + std::to_string(a.width()) + "x" + std::to_string(a.height()) + " vs " +
                       std::to_string(b.width()) + "x" + std::to_string(b.height()));
  double sum = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const glm::dvec3 d = glm::dvec3(glm::vec3(a.color(x, y))) - glm::dvec3(glm::vec3(b.color(x, y)));
      sum += glm::dot(d, d);
    }
  return std::sqrt(sum / (3.0 * a.width() * a.height()));
}

struct Sheet {
  glass::RenderTarget image;
  std::array<std::size_t, 3> triangles{};
  std::array<double, 3> draw_ms{};
  std::array<double, 3> error{};  // RMSE against the high-poly panel (0 for itself)
};

inline std::string with_commas(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}
inline std::string fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

inline const std::array<std::string, 3> kTitles = {"high poly", "low poly", "low poly + normal map"};

// The three panels side by side, each labelled (OIIO's render_text, DejaVu Sans): its title and
// triangle count at the top, its draw time (unless !show_times) and RMSE at the bottom.
inline Sheet render_sheet(const Assets& a, int size, bool show_times) {
  const int gap = 4;
  Sheet sheet{glass::RenderTarget(3 * (size + gap) - gap, size), {}, {}, {}};
  sheet.image.clear(glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
  std::array<Panel, 3> panels = {render_panel(a, Kind::high, size), render_panel(a, Kind::low, size),
                                 render_panel(a, Kind::low_mapped, size)};
  OIIO::ImageBuf buf(OIIO::ImageSpec(sheet.image.width(), sheet.image.height(), 4, OIIO::TypeDesc::FLOAT),
                     &sheet.image.color(0, 0));
  const auto text = [&](int x, int y, const std::string& s, int px, glm::vec4 c) {
    if (!OIIO::ImageBufAlgo::render_text(buf, x, y, s, px, "DejaVuSans", {&c[0], 4}))
      throw glass::Error("lod_normal_map: render_text failed (is fonts-dejavu-core installed?): " + buf.geterror());
  };
  const int title = std::max(12, size / 18), small = std::max(10, size / 25);
  for (std::size_t k = 0; k < 3; ++k) {
    const int x0 = int(k) * (size + gap);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) sheet.image.color(x0 + x, y) = panels[k].image.color(x, y);
    sheet.triangles[k] = panels[k].triangles;
    sheet.draw_ms[k] = panels[k].draw_ms;
    sheet.error[k] = rmse(panels[k].image, panels[0].image);
    text(x0 + 8, 8 + title, kTitles[k], title, glm::vec4(1));
    text(x0 + 8, 14 + title + small, with_commas(panels[k].triangles) + " triangles", small, glm::vec4(0.85f));
    std::string bottom = k == 0 ? "reference" : "RMSE ";  // built with += (g++ 12's false -Wrestrict)
    if (k > 0) bottom += fixed(sheet.error[k], 4);
    if (show_times) {
      bottom += ", draw ";
      bottom += fixed(panels[k].draw_ms, 0);
      bottom += " ms";
    }
    text(x0 + 8, size - 10, bottom, small, glm::vec4(0.85f));
  }
  return sheet;
}

}  // namespace lod_normal_map
