// Lesson 3, texture filtering: a checkerboard plane receding to the horizon.
//
// Near the camera a pixel covers a fraction of a texel; towards the horizon it covers
// hundreds, and many more along the view direction than across it. Reading one texel
// (nearest) or four (bilinear) per pixel there samples the checks far below their
// frequency: moiré and shimmer, which is aliasing. Mipmaps (trilinear) read a level
// prefiltered for the footprint's longer axis, which blurs along the shorter one;
// anisotropic filtering averages up to 16 probes along the longer axis from a sharper
// level. The reference averages 8x8 samples per pixel; the mip-level panel colours the
// level trilinear reads (GL's λ = log2 ρ).
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <glass.hpp>

namespace texture_filtering {

// Generated, so its frequencies are exact: 256x256 texels, 16x16 checks, white and black.
inline glass::Texture make_checkerboard(int size = 256, int checks = 16) {
  glass::Image image(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      image.at(x, y) = ((x * checks / size + y * checks / size) % 2) ? glm::vec4(1) : glm::vec4(0, 0, 0, 1);
  return glass::Texture(image);
}

struct Filtering {
  std::string label;
  glass::SamplerState state;  // repeat wrapping (the default) tiles the plane
};
inline std::array<Filtering, 4> filterings() {
  using glass::Filter, glass::MipFilter;
  return {{{"nearest", {.mag_filter = Filter::nearest, .min_filter = Filter::nearest}},  // GL_NEAREST
           {"bilinear, no mipmaps", {}},                                                  // GL_LINEAR
           {"trilinear", {.mip_filter = MipFilter::linear}},                              // GL_LINEAR_MIPMAP_LINEAR
           {"anisotropic 16x", {.mip_filter = MipFilter::linear, .max_anisotropy = 16}}}};
}

// One colour per mip level (0 blue ... 8 white), blended for fractional λ as trilinear blends.
inline const std::array<glm::vec4, 9> kLevelColors = {{{0.05f, 0.15f, 1, 1}, {0, 0.7f, 1, 1}, {0, 0.8f, 0.1f, 1},
                                                        {1, 0.9f, 0, 1}, {1, 0.4f, 0, 1}, {0.9f, 0, 0, 1},
                                                        {1, 0, 0.8f, 1}, {0.45f, 0.1f, 1, 1}, {1, 1, 1, 1}}};
inline glm::vec4 level_color(float lambda) {
  const float l = std::clamp(lambda, 0.0f, float(kLevelColors.size() - 1));
  const int d = std::min(int(l), int(kLevelColors.size()) - 2);
  return glm::mix(kLevelColors[std::size_t(d)], kLevelColors[std::size_t(d) + 1], l - float(d));
}

struct PlaneShader {
  struct Varyings {
    glm::vec2 uv;
  };
  glm::mat4 view_projection;
  glass::Sampler2D sampler;
  bool show_level = false;

  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    return {view_projection * glm::vec4(in.position, 1.0f), {in.uv}};
  }
  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    const glm::vec2 dx = f.dFdx().uv, dy = f.dFdy().uv;  // exact, per pixel right and per row down
    if (show_level) return level_color(glass::texture_lod(*sampler.texture, sampler.state, dx, dy));
    return glass::texture_grad(sampler, f.varyings.uv, dx, dy);
  }
};

// The eye 1 unit above the ground, looking 12° down; the ground runs from just behind the
// eye to 4000 units ahead, so its far edge is within a pixel of the horizon. One
// checkerboard (16 checks) per 4 units: 1000 repeats to the far edge.
inline constexpr float kFovY = 50.0f, kPitch = 12.0f, kEyeHeight = 1.0f, kFar = 4000.0f, kRepeat = 4.0f;
inline const glm::vec4 kSky(0.02f, 0.03f, 0.06f, 1.0f);

inline glass::Mesh make_ground() {
  glass::Mesh m;
  for (glm::vec2 c : {glm::vec2(-kFar, 2), glm::vec2(kFar, 2), glm::vec2(kFar, -kFar), glm::vec2(-kFar, -kFar)})
    m.vertices.push_back({{c.x, 0, c.y}, {0, 1, 0}, {c.x / kRepeat, -c.y / kRepeat}, glm::vec4(0)});
  m.indices = {0, 1, 2, 0, 2, 3};  // counter-clockwise seen from above
  return m;
}

// The window row of the horizon, which lies kPitch above the view axis:
// y_ndc = tan(pitch) / tan(fovy / 2), and row 0 is the top.
inline float horizon_y(int height) {
  return 0.5f * float(height) * (1.0f - std::tan(glm::radians(kPitch)) / std::tan(glm::radians(kFovY / 2)));
}

// One panel: the ground seen through the sampler state (or its mip levels).
inline glass::RenderTarget render_panel(const glass::Texture& checker, const glass::SamplerState& state, int width,
                                        int height, bool show_level = false) {
  const glm::vec3 eye(0, kEyeHeight, 0), ahead(0, -std::sin(glm::radians(kPitch)), -std::cos(glm::radians(kPitch)));
  const glm::mat4 projection = glm::perspective(glm::radians(kFovY), float(width) / float(height), 0.1f, 2 * kFar);
  const PlaneShader shader{projection * glm::lookAt(eye, eye + ahead, glm::vec3(0, 1, 0)), {&checker, state}, show_level};
  glass::RenderTarget target(width, height);
  target.clear(kSky);
  glass::draw(target, make_ground(), shader, {.cull = glass::Cull::back});
  return target;
}

// The reference: n x n samples per pixel (bilinear from level 0 at n times the
// resolution), box-averaged in linear colour.
inline glass::Image render_reference(const glass::Texture& checker, int width, int height, int n = 8) {
  const glass::RenderTarget fine = render_panel(checker, glass::SamplerState{}, width * n, height * n);
  glass::Image image(width, height, glm::vec4(0));
  for (int y = 0; y < height * n; ++y)
    for (int x = 0; x < width * n; ++x) image.at(x / n, y / n) += fine.color(x, y) / float(n * n);
  return image;
}

// The panels in a grid, three across, each labelled in its top-left corner (OIIO's
// render_text, DejaVu Sans); returned as a glass::Image so that glass::save_image does
// the sRGB encoding and the all-or-nothing write.
inline glass::Image render_sheet(const glass::Texture& checker, int width = 400, int height = 300) {
  std::vector<std::pair<std::string, glass::Image>> panels;
  for (const Filtering& f : filterings()) panels.emplace_back(f.label, render_panel(checker, f.state, width, height).image());
  panels.emplace_back("reference, 8x8 samples", render_reference(checker, width, height));
  const glass::SamplerState trilinear = filterings()[2].state;
  panels.emplace_back("mip level", render_panel(checker, trilinear, width, height, true).image());

  const int gap = 4, columns = 3, rows = 2;
  OIIO::ImageBuf sheet(OIIO::ImageSpec(columns * (width + gap) - gap, rows * (height + gap) - gap, 4, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::fill(sheet, {0.25f, 0.25f, 0.25f, 1.0f});
  const auto text = [&](int x, int y, const std::string& s, glm::vec4 c) {
    if (!OIIO::ImageBufAlgo::render_text(sheet, x, y, s, 22, "DejaVuSans", {&c[0], 4}))
      throw glass::Error("texture_filtering: render_text failed (is fonts-dejavu-core installed?): " + sheet.geterror());
  };
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int x0 = int(i % columns) * (width + gap), y0 = int(i / columns) * (height + gap);
    sheet.set_pixels(OIIO::ROI(x0, x0 + width, y0, y0 + height, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT,
                     panels[i].second.pixels.data());
    text(x0 + 10, y0 + 30, panels[i].first, glm::vec4(1));
  }
  const int legend = 2 * (width + gap) + 10 + OIIO::ImageBufAlgo::text_size("mip level", 22, "DejaVuSans").width() + 24;
  for (int level = 0; level < 9; ++level)  // the legend, after the last panel's label
    text(legend + 22 * level, height + gap + 30, std::to_string(level), kLevelColors[std::size_t(level)]);
  glass::Image image(sheet.spec().width, sheet.spec().height);
  sheet.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
  return image;
}

}  // namespace texture_filtering
