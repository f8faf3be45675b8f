// Lesson 9, glTF's metallic-roughness model beside Blinn-Phong: three rows of four spheres under
// one point light and a little ambient light.
//
//   Blinn-Phong, shininess 8, 32, 128, 512 (diffuse = the base colour / π, so that a matte
//     surface takes the same light as the pbr rows do: Glass's Blinn-Phong has no 1/π);
//   pbr, a dielectric (metallic 0) of the same base colour, roughness 0.2, 0.4, 0.7, 1;
//   pbr, gold (metallic 1), roughness 0.2, 0.4, 0.7, 1.
//
// Roughness widens and dims the highlight, keeping its energy (the white furnace test in
// tests/pbr_test.cpp); the dielectric's highlight is white and 4 % strong head on, the metal's
// takes its base colour and it has no diffuse part at all.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <array>
#include <string>

#include <glass.hpp>
#include <shading/shaders/pbr.hpp>

namespace pbr_spheres {

inline constexpr std::array<float, 4> kShininess = {8, 32, 128, 512};
inline constexpr std::array<float, 4> kRoughness = {0.2f, 0.4f, 0.7f, 1.0f};
inline const glm::vec3 kRed(0.7f, 0.12f, 0.1f), kGold(1.0f, 0.78f, 0.34f);  // linear base colours

inline glass::Lights lights() {
  glass::Lights l;
  l.ambient = glm::vec3(0.03f);
  l.points.push_back({.position = {-3, 4, 6}, .color = glm::vec3(4.0f)});
  return l;
}

// Each sphere in its own cell of a 4 x 3 grid, `cell` pixels a side, seen head on.
inline glass::RenderTarget render(int cell = 160) {
  glass::RenderTarget target(4 * cell, 3 * cell);
  target.clear(glm::vec4(0.02f, 0.02f, 0.025f, 1));
  const glass::Lights scene_lights = lights();
  const glass::Mesh sphere = glass::make_uv_sphere(64, 32);
  const glass::Camera camera{.eye = {0, 0, 3.2f}, .target = glm::vec3(0), .fov_y_degrees = 40};
  const glm::mat4 view_projection = camera.view_projection(1.0f);
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 4; ++column) {
      const glass::Rect cell_rect{column * cell, row * cell, (column + 1) * cell, (row + 1) * cell};
      const glass::DrawOptions options{.cull = glass::Cull::back, .viewport = cell_rect, .scissor = cell_rect};
      if (row == 0) {
        const glass::Material material{.diffuse = kRed / glass::kPbrPi, .specular = glm::vec3(0.5f),
                                       .shininess = kShininess[std::size_t(column)],
                                       .specular_model = glass::Specular::blinn_phong};
        glass::draw(target, sphere,
                    glass::PhongShader{.view_projection = view_projection, .lights = &scene_lights,
                                       .material = material, .eye = camera.eye},
                    options);
      } else {
        const glass::PbrMaterial material{.base_color = row == 1 ? kRed : kGold, .metallic = row == 1 ? 0.0f : 1.0f,
                                          .roughness = kRoughness[std::size_t(column)]};
        glass::draw(target, sphere,
                    glass::PbrShader{.view_projection = view_projection, .lights = &scene_lights, .material = material,
                                     .eye = camera.eye},
                    options);
      }
    }
  // Labels, drawn into the target's linear float pixels (OIIO's render_text, DejaVu Sans).
  OIIO::ImageBuf sheet(OIIO::ImageSpec(target.width(), target.height(), 4, OIIO::TypeDesc::FLOAT), &target.color(0, 0));
  const float white[4] = {0.8f, 0.8f, 0.8f, 1};
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 4; ++column) {
      // s: the shininess; r: the roughness
      const std::string label = row == 0 ? "Blinn-Phong, s = " + std::to_string(int(kShininess[std::size_t(column)]))
                                         : std::string(row == 1 ? "dielectric" : "gold") + ", r = " +
                                               std::to_string(kRoughness[std::size_t(column)]).substr(0, 3);
      if (!OIIO::ImageBufAlgo::render_text(sheet, column * cell + 6, row * cell + 16, label, 13, "DejaVuSans", white))
        throw glass::Error("pbr_spheres: render_text failed (is fonts-dejavu-core installed?): " + sheet.geterror());
    }
  return target;
}

}  // namespace pbr_spheres
