// Lesson 4, shading models: the same meshes and light, lit four ways.
//
// Flat: one colour per triangle, lit at its first vertex (Interpolation::flat). Gouraud:
// lit at the vertices, the colours interpolated: a highlight that falls between vertices
// is smeared or lost, and the coarse sphere's highlight takes the shape of its triangles.
// Phong: the normal interpolated and the light computed per pixel: a round highlight even
// on 16x8 facets (only the silhouette still shows the polygons). Blinn-Phong specular.
// Normal mapping: Phong's lighting with the normal read from a texture in each pixel's tangent
// frame (TangentSpaceNormalMapShader, the lecture's way; tangents from generate_tangents). The
// map is made here from a height map of round dimples in staggered rows, 16 around and 8 from
// pole to pole (hammered metal, or a golf ball): the same 16x8 sphere gains detail far finer
// than its facets, each hollow dark on the side towards the light and bright on the side facing
// it, yet its silhouette is exactly Phong's polygon (the geometry has not changed).
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glass.hpp>

namespace shading_models {

enum class Model { flat, gouraud, phong, normal_mapped };

struct Object {
  std::string label;
  glass::Mesh mesh;
  glm::mat4 model;
  glass::Material material;
};
// Tangents generated for the normal-mapped column (the other three ignore them; neither shape
// has mirrored uvs, so no vertex is split and the meshes are otherwise unchanged).
inline glass::Mesh with_tangents(glass::Mesh m) {
  glass::generate_tangents(m);
  return m;
}
inline std::array<Object, 2> objects() {
  const glass::Material shiny{.diffuse = glm::vec3(0.75f, 0.18f, 0.12f), .specular = glm::vec3(0.7f), .shininess = 80};
  glass::Material blue = shiny;
  blue.diffuse = glm::vec3(0.15f, 0.35f, 0.8f);
  return {{{"UV sphere, 16 x 8", with_tangents(glass::make_uv_sphere(16, 8)), glm::mat4(1.0f), shiny},
           {"torus, 32 x 12", with_tangents(glass::make_torus(0.75f, 0.38f, 32, 12)),
            glm::rotate(glm::mat4(1.0f), glm::radians(55.0f), glm::vec3(1, 0, 0)), blue}}};
}

// The dimples' heights, 256 x 128 texels (2:1, as both shapes' uv are about twice as long in u):
// cells of 16 texels, every other row shifted half a cell; in each a dimple of radius 6.5 texels,
// h = −depth·(1 − (r/R)²)², whose slope is zero at its rim and centre. Tiles (Wrap::repeat).
inline glass::Image dimple_heights() {
  const int w = 256, h = 128, cell = 16;
  const float radius = 6.5f, depth = 4.0f;
  glass::Image heights(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int row = y / cell;
      const float cx = float(x % cell) + 0.5f - (row % 2 ? 0.0f : float(cell) / 2);
      const float dx = std::min(std::abs(cx), float(cell) - std::abs(cx)), dy = float(y % cell) + 0.5f - float(cell) / 2;
      const float r2 = (dx * dx + dy * dy) / (radius * radius);
      heights.at(x, y) = glm::vec4(glm::vec3(r2 < 1 ? -depth * (1 - r2) * (1 - r2) : 0.0f), 1.0f);
    }
  return heights;
}
// The normal map (a data texture: numbers, not colours), built once, mipmapped as sampled.
inline const glass::Texture& dimples() {
  static const glass::Texture map(glass::height_to_normal_map(dimple_heights(), 1.0f, {.wrap = glass::Wrap::repeat}));
  return map;
}

// One point light up and to the left of the camera, and a little ambient.
inline const glass::Lights& lights() {
  static const glass::Lights l{.ambient = glm::vec3(0.08f),
                               .points = {{.position = glm::vec3(-2.5f, 3.0f, 4.0f), .color = glm::vec3(1.0f)}},
                               .directionals = {}};
  return l;
}
inline const glass::Camera kCamera{.eye = glm::vec3(0, 0.4f, 3.6f), .target = glm::vec3(0), .fov_y_degrees = 40};

template <class Shader>
Shader make_shader(const Object& o, float aspect) {
  Shader s;
  s.model = o.model;
  s.view_projection = kCamera.view_projection(aspect);
  s.normals = glass::normal_matrix(o.model);
  s.lights = &lights();
  s.material = o.material;
  s.eye = kCamera.eye;
  return s;
}

// Draws `o` shaded by `m` into `viewport` of `target`, clearing it first.
inline glass::DrawStats draw_panel(glass::RenderTarget& target, const Object& o, Model m, glass::Rect viewport) {
  for (int y = viewport.y0; y < viewport.y1; ++y)
    for (int x = viewport.x0; x < viewport.x1; ++x) target.color(x, y) = glm::vec4(0.02f, 0.02f, 0.03f, 1.0f);
  const float aspect = float(viewport.width()) / float(viewport.height());
  glass::DrawOptions options{.cull = glass::Cull::back, .viewport = viewport, .scissor = viewport};
  switch (m) {
    case Model::flat:
      options.interpolation = glass::Interpolation::flat;
      return glass::draw(target, o.mesh, make_shader<glass::FlatShader>(o, aspect), options);
    case Model::gouraud: return glass::draw(target, o.mesh, make_shader<glass::GouraudShader>(o, aspect), options);
    case Model::phong: return glass::draw(target, o.mesh, make_shader<glass::PhongShader>(o, aspect), options);
    case Model::normal_mapped: {
      auto shader = make_shader<glass::TangentSpaceNormalMapShader>(o, aspect);
      shader.normal_map = {&dimples(), {.mip_filter = glass::MipFilter::linear}};
      return glass::draw(target, o.mesh, shader, options);
    }
  }
  return {};
}

inline const std::array<std::string, 4> kColumns = {"flat", "Gouraud", "Phong", "normal mapping"};

// Columns flat, Gouraud, Phong and normal mapping; a row per object. Labels by OIIO's
// render_text (DejaVu Sans), drawn into the target's linear float pixels.
inline glass::RenderTarget render(int size = 300) {
  const int gap = 4;
  const std::array<Object, 2> objs = objects();
  glass::RenderTarget target(4 * (size + gap) - gap, 2 * (size + gap) - gap);
  target.clear(glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
  OIIO::ImageBuf sheet(OIIO::ImageSpec(target.width(), target.height(), 4, OIIO::TypeDesc::FLOAT), &target.color(0, 0));
  const auto text = [&](int x, int y, const std::string& s, float px, glm::vec4 c) {
    if (!OIIO::ImageBufAlgo::render_text(sheet, x, y, s, int(px), "DejaVuSans", {&c[0], 4}))
      throw glass::Error("shading_models: render_text failed (is fonts-dejavu-core installed?): " + sheet.geterror());
  };
  for (int row = 0; row < 2; ++row)
    for (int column = 0; column < 4; ++column) {
      const int x0 = column * (size + gap), y0 = row * (size + gap);
      const glass::Rect viewport{x0, y0, x0 + size, y0 + size};
      draw_panel(target, objs[std::size_t(row)], Model(column), viewport);
      text(x0 + 10, y0 + 28, kColumns[std::size_t(column)], 22, glm::vec4(1));
      text(x0 + 10, y0 + size - 12, objs[std::size_t(row)].label, 16, glm::vec4(0.75f, 0.75f, 0.75f, 1));
    }
  return target;
}

}  // namespace shading_models
