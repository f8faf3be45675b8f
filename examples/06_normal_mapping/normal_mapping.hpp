// Lesson 6, normal mapping: the shading normal read from a texture, in the surface's tangent frame.
//
// A normal map stores, per texel, a unit normal in tangent space (x along +u, y along +v, z out
// of the surface), encoded rgb = n × 0.5 + 0.5. The mesh carries a frame per vertex (T along +u,
// N the normal, B = cross(N, T) · w: generate_tangents, the lecture's method), and the shader
// takes the light and eye vectors into that frame with TBNᵀ (TangentSpaceNormalMapShader, the
// lecture's way), so a flat quad lights as if it had grooves. Nothing moves in depth: the
// silhouette is still the flat mesh's, and nothing casts a shadow. Under light grazing the wall,
// the groove walls that face away from the light go dark and those facing it light up, but the
// groove's floor, flat like the faces, is lit as they are (tests/normal_mapping_example_test.cpp
// measures both).
//
// Two materials:
//   - Procedural bricks, made in code (bricks() below): an albedo with a per-brick tint and grey
//     mortar, and a height map (faces at 1, mortar grooves at 0, bevelled edges, a little value
//     noise, all from a fixed seed) turned into a normal map by height_to_normal_map (central
//     differences) with strength kBrickStrength: the face stands that many texels above the
//     groove, so a bevel of 3 texels slopes at 45 degrees.
//   - A real normal map: the Moon's, from the Solar System Scope texture library
//     (www.solarsystemscope.com/textures, CC BY 4.0), as Debian's qt3d5-examples 5.15.8 ships it
//     for Qt 3D's planets example (moonnormal2k.jpg and moonmap2k.jpg, 1638 × 819), resized to
//     512 × 256 with `oiiotool --nosoftwareattrib <src> --resize 512x256 --eraseattrib ".*"`, in
//     images/textures/ (images/README.md gives the attribution).
//     It is equirectangular, so make_uv_sphere's u (longitude) and v (south to north) read it as
//     it is. Its green convention is not documented; the map itself tells: a normal map made
//     from a height field has a slope field (−n.x/n.z, −n.y/n.z) that is a gradient, so its curl
//     vanishes when green is read the right way and is of the order of the slopes themselves
//     when read the wrong way. curl_ratio() measures it: 0.27 read as OpenGL, 1.73 as DirectX.
//     OpenGL (green towards +v), then.
//
// The sheets:
//   normal_mapping.png        a point light moving along an arc in front of the objects, six
//                             frames: the bricks' relief and the Moon's craters turn with the light.
//   normal_mapping_debug.png  the tangent frame as colours (TangentFrameDebugShader): T, B, N, the
//                             handedness w (green +1, magenta −1), the mapped normal; then lit
//                             without the map, with it, and with w ignored. The top row is a pair
//                             of quads whose left one has its uvs mirrored in u (w = −1 there): T
//                             points left on it, B still up, and only w makes B so; ignoring it
//                             turns B down there, and that quad's grooves light from below.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include <glass.hpp>

namespace normal_mapping {

// --- Procedural bricks ------------------------------------------------------------------------

// Chris Wellons's lowbias32 integer hash: a deterministic, well-mixed 32-bit value per input.
inline std::uint32_t hash32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}
// A number in [0, 1) per (a, b, seed).
inline float hash01(std::uint32_t a, std::uint32_t b, std::uint32_t seed) {
  return float(hash32(a ^ hash32(b ^ hash32(seed))) >> 8) / 16777216.0f;
}

struct Bricks {
  int size = 256;                  // texels per side; the pattern tiles (sample it with Wrap::repeat)
  int columns = 4, rows = 8;       // bricks per row, rows: 64 × 32 texels each, rows offset by half a brick
  float mortar = 4.0f;             // the groove's width, texels
  float bevel = 3.0f;              // texels over which a brick's edge rises from the groove to its face
  float noise = 0.08f;             // height noise amplitude (faces at 1, grooves at 0)
  std::uint32_t seed = 20261212;   // every random number comes from this
};

// The face stands kBrickStrength texels above the groove (height_to_normal_map's strength).
inline constexpr float kBrickStrength = 3.0f;

// Where texel (x, y) (row 0 at the top) falls: its brick and the distance, in texels, from its
// centre to that brick's edge (negative in the mortar).
struct BrickCell {
  int row = 0, column = 0;
  float edge = 0;
};
inline BrickCell brick_cell(const Bricks& b, int x, int y) {
  const int w = b.size / b.columns, h = b.size / b.rows;
  const int row = y / h;
  const int shifted = (x + (row % 2) * (w / 2)) % b.size;
  const float lx = float(shifted % w) + 0.5f, ly = float(y % h) + 0.5f, half = b.mortar / 2;
  return {row, shifted / w, std::min({lx - half, float(w) - half - lx, ly - half, float(h) - half - ly})};
}

// Periodic value noise in [0, 1): random values on a lattice of `cell` texels (size/cell per
// side, wrapping), blended with smoothstep weights.
inline float value_noise(const Bricks& b, int x, int y, int cell, std::uint32_t salt) {
  const int n = b.size / cell;
  const auto lattice = [&](int i, int j) { return hash01(std::uint32_t(i % n), std::uint32_t(j % n), b.seed ^ salt); };
  const int i = x / cell, j = y / cell;
  const auto smooth = [](float t) { return t * t * (3 - 2 * t); };
  const float fx = smooth((float(x % cell) + 0.5f) / float(cell)), fy = smooth((float(y % cell) + 0.5f) / float(cell));
  const float top = lattice(i, j) + (lattice(i + 1, j) - lattice(i, j)) * fx;
  const float bottom = lattice(i, j + 1) + (lattice(i + 1, j + 1) - lattice(i, j + 1)) * fx;
  return top + (bottom - top) * fy;
}

// Heights in the red channel (a data image): faces 1, grooves 0, a linear bevel between, plus
// noise × (two octaves of value noise − 0.5): grainier in the mortar.
inline glass::Image brick_height(const Bricks& b = {}) {
  glass::Image heights(b.size, b.size);
  for (int y = 0; y < b.size; ++y)
    for (int x = 0; x < b.size; ++x) {
      const BrickCell c = brick_cell(b, x, y);
      const float base = c.edge <= 0 ? 0.0f : std::min(1.0f, c.edge / b.bevel);
      const float grain = c.edge <= 0 ? 2.0f : 1.0f;
      const float n = (value_noise(b, x, y, 8, 1u) + 0.5f * value_noise(b, x, y, 2, 2u)) / 1.5f - 0.5f;
      const float h = base + b.noise * grain * n;
      heights.at(x, y) = glm::vec4(h, h, h, 1.0f);
    }
  return heights;
}

// Linear albedo: each brick a tint between two clay colours and a brightness of its own, a fine
// speckle; the mortar a grey.
inline glass::Image brick_albedo(const Bricks& b = {}) {
  const glm::vec3 clay_a(0.42f, 0.10f, 0.05f), clay_b(0.30f, 0.12f, 0.07f), mortar(0.16f, 0.15f, 0.13f);
  glass::Image albedo(b.size, b.size);
  for (int y = 0; y < b.size; ++y)
    for (int x = 0; x < b.size; ++x) {
      const BrickCell c = brick_cell(b, x, y);
      const float speckle = 0.85f + 0.3f * value_noise(b, x, y, 2, 3u);
      glm::vec3 colour = mortar * speckle;
      if (c.edge > 0) {
        const auto r = std::uint32_t(c.row), k = std::uint32_t(c.column);
        const float brightness = 0.75f + 0.5f * hash01(k, r, b.seed ^ 5u);
        colour = glm::mix(clay_a, clay_b, hash01(r, k, b.seed ^ 4u)) * brightness * speckle;
      }
      albedo.at(x, y) = glm::vec4(colour, 1.0f);
    }
  return albedo;
}

// --- Materials: textures and how they are sampled ---------------------------------------------

struct Surface {
  glass::Texture albedo;  // colour (linear), sampled trilinearly
  glass::Texture normal;  // data: a tangent-space normal map, OpenGL convention
  glass::SamplerState sampler;
  glass::Material material;
};

inline glass::SamplerState trilinear(glass::Wrap wrap_v = glass::Wrap::repeat) {
  return {.mag_filter = glass::Filter::linear, .min_filter = glass::Filter::linear,
          .mip_filter = glass::MipFilter::linear, .wrap_u = glass::Wrap::repeat, .wrap_v = wrap_v};
}

inline Surface bricks(const Bricks& b = {}) {
  return {glass::Texture(brick_albedo(b)),
          glass::Texture(glass::height_to_normal_map(brick_height(b), kBrickStrength, {.wrap = glass::Wrap::repeat})),
          trilinear(),
          {.diffuse = glm::vec3(1.0f), .specular = glm::vec3(0.12f), .shininess = 24}};
}

// Where the Moon's maps are (see the top of this file).
inline std::filesystem::path textures_dir() {
  return std::filesystem::path(GLASS_IMAGES_DIR) / "textures";
}

inline Surface moon(const std::filesystem::path& dir = textures_dir()) {
  return {glass::load_texture(dir / "moon_512.png", glass::ColorRole::color),
          glass::load_texture(dir / "moon_normal_512.png", glass::ColorRole::data),
          trilinear(glass::Wrap::clamp_to_edge),  // longitude wraps; latitude stops at the poles
          {.diffuse = glm::vec3(1.0f), .specular = glm::vec3(0.0f), .shininess = 1}};
}

// How far a normal map's slope field s = (−n.x/n.z, −n.y/n.z) (x along +u, y along +v, read with
// `convention`) is from being a gradient: Σ curl² / Σ (both cross derivatives)², over the rows
// between 1/8 and 7/8 of the height (an equirectangular map's poles are stretched) and inner
// columns; central differences. Near 0 for a map made from heights read with its own convention.
// Reading green the other way negates one cross derivative, and (a − b)² + (a + b)² = 2(a² + b²):
// the two conventions' ratios always sum to 2, so the one below 1 is the map's.
inline double curl_ratio(const glass::Image& map, glass::NormalMapConvention convention) {
  const auto slope = [&](int x, int y) {
    const glm::vec3 n = glass::decode_normal(map.at(x, y), convention);
    return glm::vec2(-n.x, -n.y) / std::max(n.z, 0.05f);
  };
  double curl = 0, total = 0;
  for (int y = std::max(1, map.height / 8); y < map.height - std::max(1, map.height / 8); ++y)
    for (int x = 1; x + 1 < map.width; ++x) {
      const double dsu_dv = (slope(x, y - 1).x - slope(x, y + 1).x) * 0.5;  // row y − 1 is towards +v
      const double dsv_du = (slope(x + 1, y).y - slope(x - 1, y).y) * 0.5;
      curl += (dsu_dv - dsv_du) * (dsu_dv - dsv_du);
      total += dsu_dv * dsu_dv + dsv_du * dsv_du;
    }
  return total > 0 ? curl / total : 0.0;
}

// --- The objects and the camera that frames each ----------------------------------------------

struct Object {
  glass::Mesh mesh;
  glm::mat4 model{1.0f};
  glass::Camera camera;
};

// The mesh with the lecture's tangents (generate_tangents, geometry/tangents.hpp).
inline glass::Mesh with_tangents(glass::Mesh mesh) {
  glass::generate_tangents(mesh);
  return mesh;
}

// A 2 × 2 wall in z = 0 facing the camera, u along +x: the brick texture once.
inline Object wall() {
  return {with_tangents(glass::make_quad()), glm::mat4(1.0f), {.eye = glm::vec3(0, 0, 2.6f), .fov_y_degrees = 45}};
}

// The Moon on a unit sphere, its near side (u = 0.5) towards the camera.
inline Object moon_sphere() {
  return {with_tangents(glass::make_uv_sphere(64, 32)), glm::mat4(1.0f),
          {.eye = glm::vec3(0, 0, 3.0f), .fov_y_degrees = 45}};
}

// Two 1 × 2 quads side by side in z = 0, v along +y (0 to 2: the bricks keep their shape). The
// right one has u along +x; the left one is its mirror image, u along −x, so its tangent frame
// is left-handed (w = −1). The two share the vertices of the middle edge; generate_tangents
// splits them, since mirrored triangles are never averaged.
inline Object mirrored_quads() {
  glass::Mesh m;
  const glm::vec3 n(0, 0, 1);
  m.vertices = {{{-1, -1, 0}, n, {1, 0}, glm::vec4(0)}, {{0, -1, 0}, n, {0, 0}, glm::vec4(0)},
                {{1, -1, 0}, n, {1, 0}, glm::vec4(0)},  {{-1, 1, 0}, n, {1, 2}, glm::vec4(0)},
                {{0, 1, 0}, n, {0, 2}, glm::vec4(0)},   {{1, 1, 0}, n, {1, 2}, glm::vec4(0)}};
  m.indices = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4};  // counter-clockwise seen from +z
  return {with_tangents(m), glm::mat4(1.0f), {.eye = glm::vec3(0, 0, 2.6f), .fov_y_degrees = 45}};
}

// --- Drawing ---------------------------------------------------------------------------------

inline void fill(glass::RenderTarget& target, glass::Rect r, glm::vec4 c) {
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) target.color(x, y) = c;
}
inline const glm::vec4 kBackground(0.02f, 0.02f, 0.03f, 1.0f);

inline glass::DrawOptions panel_options(glass::Rect viewport) {
  return {.cull = glass::Cull::back, .viewport = viewport, .scissor = viewport};
}

// One point light (and a little ambient), intensity falling off with distance.
inline glass::Lights point_light(glm::vec3 position) {
  return {.ambient = glm::vec3(0.03f),
          .points = {{.position = position, .color = glm::vec3(2.4f), .constant = 1.0f, .linear = 0.0f,
                      .quadratic = 0.25f}},
          .directionals = {}};
}

struct LitOptions {
  bool normal_map = true;  // false: the flat map (no texture), so the geometric normal
  bool albedo = true;      // false: the material's diffuse alone
};

// `o` lit by `lights` with TangentSpaceNormalMapShader into `viewport` (cleared first).
inline glass::DrawStats draw_lit(glass::RenderTarget& target, const Object& o, const Surface& s,
                                 const glass::Lights& lights, glass::Rect viewport, LitOptions options = {}) {
  fill(target, viewport, kBackground);
  glass::TangentSpaceNormalMapShader shader;
  shader.model = o.model;
  shader.view_projection = o.camera.view_projection(float(viewport.width()) / float(viewport.height()));
  shader.normals = glass::normal_matrix(o.model);
  shader.lights = &lights;
  shader.material = s.material;
  shader.eye = o.camera.eye;
  shader.normal_map = {options.normal_map ? &s.normal : nullptr, s.sampler};
  shader.convention = glass::NormalMapConvention::opengl;
  shader.base_color = {options.albedo ? &s.albedo : nullptr, s.sampler};
  return glass::draw(target, o.mesh, shader, panel_options(viewport));
}

// `o`'s tangent frame as colours (TangentFrameDebugShader) into `viewport` (cleared first).
inline glass::DrawStats draw_debug(glass::RenderTarget& target, const Object& o, const Surface& s,
                                   glass::TangentFrameView view, glass::Rect viewport) {
  fill(target, viewport, kBackground);
  glass::TangentFrameDebugShader shader;
  shader.model = o.model;
  shader.view_projection = o.camera.view_projection(float(viewport.width()) / float(viewport.height()));
  shader.normals = glass::normal_matrix(o.model);
  shader.view = view;
  shader.normal_map = {&s.normal, s.sampler};
  return glass::draw(target, o.mesh, shader, panel_options(viewport));
}

// --- The frames: a light moving along an arc ------------------------------------------------

inline constexpr int kFrames = 6;

// The light's azimuth in frame k, from 160° (left) to 20° (right) in steps of 28°.
inline float light_azimuth_degrees(int frame) { return 160.0f - 28.0f * float(frame); }

// An arc in front of the objects, 0.9 above their centres: low and to the side at both ends
// (the light grazes the wall at about 16°), in front at the middle.
inline glm::vec3 light_position(int frame) {
  const float a = glm::radians(light_azimuth_degrees(frame));
  return {2.4f * std::cos(a), 0.9f, 0.25f + 1.3f * std::sin(a)};
}

// Labels by OIIO's render_text (DejaVu Sans), straight into the target's linear float pixels.
class Labeller {
 public:
  explicit Labeller(glass::RenderTarget& target)
      : sheet_(OIIO::ImageSpec(target.width(), target.height(), 4, OIIO::TypeDesc::FLOAT), &target.color(0, 0)) {}
  void operator()(int x, int y, const std::string& s, int px, glm::vec4 c = glm::vec4(1)) {
    if (!OIIO::ImageBufAlgo::render_text(sheet_, x, y, s, px, "DejaVuSans", {&c[0], 4}))
      throw glass::Error("normal_mapping: render_text failed (is fonts-dejavu-core installed?): " + sheet_.geterror());
  }

 private:
  OIIO::ImageBuf sheet_;
};

inline int label_size(int panel) { return std::max(10, panel / 12); }

// Frame k: the wall and the Moon side by side, each `size` pixels square.
inline glass::RenderTarget render_frame(const Surface& brick, const Surface& moon_surface, int frame, int size = 320) {
  glass::RenderTarget target(2 * size, size);
  const glass::Lights lights = point_light(light_position(frame));
  draw_lit(target, wall(), brick, lights, {0, 0, size, size});
  draw_lit(target, moon_sphere(), moon_surface, lights, {size, 0, 2 * size, size});
  Labeller text(target);
  text(6, 6 + label_size(size), "frame " + std::to_string(frame + 1) + ": light at " +
                                    std::to_string(int(light_azimuth_degrees(frame))) + " degrees",
       label_size(size));
  return target;
}

// The contact sheet: a column per frame, the wall above the Moon.
inline glass::RenderTarget render_frames(const Surface& brick, const Surface& moon_surface, int size = 220) {
  const int gap = 4, px = label_size(size);
  glass::RenderTarget target(kFrames * (size + gap) - gap, 2 * (size + gap) - gap);
  target.clear(glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
  const Object objects[2] = {wall(), moon_sphere()};
  const Surface* surfaces[2] = {&brick, &moon_surface};
  for (int k = 0; k < kFrames; ++k) {
    const glass::Lights lights = point_light(light_position(k));
    for (int row = 0; row < 2; ++row) {
      const int x0 = k * (size + gap), y0 = row * (size + gap);
      draw_lit(target, objects[row], *surfaces[row], lights, {x0, y0, x0 + size, y0 + size});
    }
  }
  Labeller text(target);
  for (int k = 0; k < kFrames; ++k)
    text(k * (size + gap) + 5, px + 4, "light " + std::to_string(int(light_azimuth_degrees(k))) + " deg", px);
  text(5, size - 6, "procedural bricks", px, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  text(5, 2 * size + gap - 6, "the Moon", px, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  return target;
}

// --- The debug sheet ---------------------------------------------------------------------------

// The first five are TangentFrameView's, in its order.
enum class DebugColumn {
  tangent, bitangent, normal, handedness, mapped_normal, lit_flat, lit_mapped, lit_no_handedness
};
static_assert(int(DebugColumn::handedness) == int(glass::TangentFrameView::handedness) &&
              int(DebugColumn::mapped_normal) == int(glass::TangentFrameView::mapped_normal));
inline const std::array<std::string, 8> kDebugLabels = {"T", "B", "N", "handedness w", "mapped normal",
                                                        "lit, no map", "lit, normal map", "lit, w ignored"};

// The same object with every tangent's w forced to +1: what a shader that ignores handedness sees.
inline Object without_handedness(Object o) {
  for (glass::MeshVertex& v : o.mesh.vertices) v.tangent.w = 1.0f;
  return o;
}

// Light for the debug sheet's lit panels: low, up and to the left, so relief shows as light on
// the slopes that face up and left, shade on the others. Ignoring w turns B, so the horizontal
// grooves of the mirrored quad light from below.
inline glm::vec3 debug_light(int row) { return row == 0 ? glm::vec3(-1.0f, 1.6f, 0.7f) : glm::vec3(-2.4f, 1.0f, 1.2f); }

inline glass::DrawStats draw_debug_panel(glass::RenderTarget& target, const Object& o, const Surface& s,
                                         DebugColumn column, glm::vec3 light, glass::Rect viewport) {
  const glass::Lights lights = point_light(light);
  switch (column) {
    case DebugColumn::lit_flat: return draw_lit(target, o, s, lights, viewport, {.normal_map = false});
    case DebugColumn::lit_mapped: return draw_lit(target, o, s, lights, viewport);
    case DebugColumn::lit_no_handedness: return draw_lit(target, without_handedness(o), s, lights, viewport);
    default: return draw_debug(target, o, s, glass::TangentFrameView(int(column)), viewport);
  }
}

// Rows: the mirrored quad pair (bricks), the Moon; a column per DebugColumn.
inline glass::RenderTarget render_debug(const Surface& brick, const Surface& moon_surface, int size = 200) {
  const int gap = 4, px = label_size(size), columns = int(kDebugLabels.size());
  glass::RenderTarget target(columns * (size + gap) - gap, 2 * (size + gap) - gap);
  target.clear(glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
  const Object objects[2] = {mirrored_quads(), moon_sphere()};
  const Surface* surfaces[2] = {&brick, &moon_surface};
  for (int row = 0; row < 2; ++row)
    for (int c = 0; c < columns; ++c) {
      const int x0 = c * (size + gap), y0 = row * (size + gap);
      draw_debug_panel(target, objects[row], *surfaces[row], DebugColumn(c), debug_light(row),
                       {x0, y0, x0 + size, y0 + size});
    }
  Labeller text(target);
  for (int c = 0; c < columns; ++c) text(c * (size + gap) + 5, px + 4, kDebugLabels[std::size_t(c)], px);
  text(5, size - 6, "quads, left uvs mirrored", px, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  text(5, 2 * size + gap - 6, "UV sphere 64 x 32", px, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  return target;
}

}  // namespace normal_mapping
