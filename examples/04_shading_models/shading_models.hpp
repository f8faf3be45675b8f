// Lesson 4, shading models: the same meshes and light, lit three ways.
//
// Flat: one colour per triangle, lit at its first vertex (Interpolation::flat). Gouraud:
// lit at the vertices, the colours interpolated: a highlight that falls between vertices
// is smeared or lost, and the coarse sphere's highlight takes the shape of its triangles.
// Phong: the normal interpolated and the light computed per pixel: a round highlight even
// on 16x8 facets (only the silhouette still shows the polygons). Blinn-Phong specular.
// The fourth column is kept for normal mapping, a later lesson.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <array>
#include <string>

#include <glass.hpp>

namespace shading_models {

enum class Model { flat, gouraud, phong };

struct Object {
  std::string label;
  glass::Mesh mesh;
  glm::mat4 model;
  glass::Material material;
};
inline std::array<Object, 2> objects() {
  const glass::Material shiny{.diffuse = glm::vec3(0.75f, 0.18f, 0.12f), .specular = glm::vec3(0.7f), .shininess = 80};
  glass::Material blue = shiny;
  blue.diffuse = glm::vec3(0.15f, 0.35f, 0.8f);
  return {{{"UV sphere, 16 x 8", glass::make_uv_sphere(16, 8), glm::mat4(1.0f), shiny},
           {"torus, 32 x 12", glass::make_torus(0.75f, 0.38f, 32, 12),
            glm::rotate(glm::mat4(1.0f), glm::radians(55.0f), glm::vec3(1, 0, 0)), blue}}};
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
  }
  return {};
}

inline const std::array<std::string, 4> kColumns = {"flat", "Gouraud", "Phong", "normal mapping (coming)"};

// Columns flat, Gouraud, Phong and the reserved one; a row per object. Labels by OIIO's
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
      if (column < 3) {
        draw_panel(target, objs[std::size_t(row)], Model(column), viewport);
      } else {  // reserved: a darker panel, labelled
        for (int y = y0; y < y0 + size; ++y)
          for (int x = x0; x < x0 + size; ++x) target.color(x, y) = glm::vec4(0.06f, 0.06f, 0.07f, 1.0f);
        text(x0 + 10, y0 + size / 2, "(a later lesson)", 18, glm::vec4(0.5f, 0.5f, 0.5f, 1));
      }
      text(x0 + 10, y0 + 28, kColumns[std::size_t(column)], 22, glm::vec4(1));
      text(x0 + 10, y0 + size - 12, objs[std::size_t(row)].label, 16, glm::vec4(0.75f, 0.75f, 0.75f, 1));
    }
  return target;
}

}  // namespace shading_models
