// Lesson 5, lighting a textured cube: the lecture's shader with its two switches.
//
// The light weighting is computed per fragment: ambient + point colour · max(n·l, 0), with
// n the interpolated normal and l the direction to the light. It multiplies the texel.
// Each switch turns one factor into 1: without lighting the texture shows at full
// strength everywhere; without textures the weighting alone shows, on white.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <array>
#include <string>

#include <glass.hpp>

namespace lit_texture {

// The cube turned to show three faces, the light up and to the left of the camera, so
// the three faces get three different weightings.
inline const glm::vec3 kEye(2.6f, 2.0f, 3.4f), kLight(-0.6f, 1.4f, 2.4f);

// Draws the cube into `viewport` of `target` (cleared there first).
// `path`: the shader's one fragment() body runs for one pixel at a time (scalar) or for 8 in SIMD
// lanes (wide); automatic takes the wide path with more than one thread. The image is the same.
inline glass::DrawStats draw_scene(glass::RenderTarget& target, const glass::Texture& texture, bool use_lighting,
                                   bool use_textures, glass::Rect viewport,
                                   glass::ShadingPath path = glass::ShadingPath::automatic) {
  const float aspect = float(viewport.x1 - viewport.x0) / float(viewport.y1 - viewport.y0);
  const glass::Camera camera{.eye = kEye, .target = glm::vec3(0), .fov_y_degrees = 45};
  const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(-10.0f), glm::vec3(0, 1, 0));
  glass::LitTextureShader shader{.model = model, .view_projection = camera.view_projection(aspect),
                                 .normals = glass::normal_matrix(model), .use_lighting = use_lighting,
                                 .use_textures = use_textures, .ambient_color = glm::vec3(0.2f),
                                 .point_lighting_location = kLight, .point_lighting_color = glm::vec3(0.8f),
                                 .sampler = {&texture, {}}};
  const glass::DrawOptions options{.cull = glass::Cull::back, .viewport = viewport, .scissor = viewport,
                                   .shading = path};
  for (int y = viewport.y0; y < viewport.y1; ++y)
    for (int x = viewport.x0; x < viewport.x1; ++x) target.color(x, y) = glm::vec4(0.02f, 0.02f, 0.03f, 1.0f);
  return glass::draw(target, glass::make_cube(), shader, options);
}

struct Panel {
  std::string label;
  bool use_lighting, use_textures;
};
inline const std::array<Panel, 4> kPanels = {{{"lighting on, textures on", true, true},
                                              {"lighting off, textures on", false, true},
                                              {"lighting on, textures off", true, false},
                                              {"lighting off, textures off", false, false}}};

// The four panels, two by two, each labelled in its top-left corner (OIIO's render_text,
// DejaVu Sans).
inline glass::RenderTarget render(const glass::Texture& texture, int width = 400, int height = 300) {
  const int gap = 4;
  glass::RenderTarget target(2 * width + gap, 2 * height + gap);
  target.clear(glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
  for (std::size_t i = 0; i < kPanels.size(); ++i) {
    const int x0 = int(i % 2) * (width + gap), y0 = int(i / 2) * (height + gap);
    draw_scene(target, texture, kPanels[i].use_lighting, kPanels[i].use_textures, {x0, y0, x0 + width, y0 + height});
  }
  // The labels are drawn straight into the target's (contiguous, linear float RGBA) pixels.
  OIIO::ImageBuf sheet(OIIO::ImageSpec(target.width(), target.height(), 4, OIIO::TypeDesc::FLOAT), &target.color(0, 0));
  for (std::size_t i = 0; i < kPanels.size(); ++i) {
    const int x0 = int(i % 2) * (width + gap), y0 = int(i / 2) * (height + gap);
    const float white[4] = {1, 1, 1, 1};
    if (!OIIO::ImageBufAlgo::render_text(sheet, x0 + 10, y0 + 28, kPanels[i].label, 20, "DejaVuSans", white))
      throw glass::Error("lit_texture: render_text failed (is fonts-dejavu-core installed?): " + sheet.geterror());
  }
  return target;
}

}  // namespace lit_texture
