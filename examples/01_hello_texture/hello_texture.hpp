// Lesson 1, HelloTexture: a textured cube in perspective.
//
// Three things make it "look 3D": the perspective projection (far edges shrink), the
// depth buffer (near faces hide far ones), and perspective-correct texture coordinates
// (the picture stays straight on faces seen at an angle).
#pragma once

#include <glass.hpp>

namespace hello_texture {

// The lecture's shader pair: the vertex stage projects and passes the texture
// coordinate on; the fragment stage looks it up, as GLSL's texture2D(uSampler, vTextureCoord).
struct HelloTextureShader {
  struct Varyings {
    glm::vec2 texture_coord;
  };
  glm::mat4 model_view_projection;
  glass::Sampler2D sampler;

  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    return {model_view_projection * glm::vec4(in.position, 1.0f), {in.uv}};
  }
  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    return glass::texture2D(sampler, f.varyings.texture_coord);
  }
};

// Clears `target` and draws the cube into it.
inline glass::DrawStats draw_scene(glass::RenderTarget& target, const glass::Texture& texture) {
  const float aspect = float(target.width()) / float(target.height());
  const glm::mat4 projection = glm::perspective(glm::radians(45.0f), aspect, 0.1f, 100.0f);
  const glm::mat4 view = glm::lookAt(glm::vec3(2.6f, 2.0f, 3.4f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
  const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(-10.0f), glm::vec3(0, 1, 0));

  target.clear(glm::vec4(0.02f, 0.02f, 0.03f, 1.0f));
  const HelloTextureShader shader{projection * view * model, {&texture, {}}};
  return glass::draw(target, glass::make_cube(), shader, {.cull = glass::Cull::back});
}

inline glass::RenderTarget render(const glass::Texture& texture, int width = 640, int height = 480,
                                  glass::DrawStats* stats = nullptr) {
  glass::RenderTarget target(width, height);
  const glass::DrawStats s = draw_scene(target, texture);
  if (stats) *stats = s;
  return target;
}

}  // namespace hello_texture
