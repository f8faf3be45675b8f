// Cameras and transforms, with GLM (right-handed; clip depth [0, 1], see math.hpp).
#pragma once

#include "../math.hpp"

namespace glass {

struct Camera {
  vec3 eye{0, 0, 3};
  vec3 target{0, 0, 0};
  vec3 up{0, 1, 0};
  float fov_y_degrees = 45.0f;  // perspective
  bool orthographic = false;
  float ortho_height = 2.0f;  // the view volume's height, for orthographic
  float near = 0.1f, far = 100.0f;
  // Reversed depth: the near plane at depth 1 and the far plane at 0 (the projection with near
  // and far swapped). Float depth has most of its precision near 0, and a perspective divide
  // crowds distant depths towards the far value: standard depth spends the fine end of float
  // on the near plane, reversed depth on the distance, where z-fighting starts. Draw with it
  // after RenderTarget::clear(colour, 0.0f) and with DrawOptions::depth_compare =
  // CompareOp::greater (examples/08_accuracy_cost measures the z-fighting both ways).
  bool reversed_depth = false;

  mat4 view() const { return glm::lookAt(eye, target, up); }
  mat4 projection(float aspect) const {
    const float z0 = reversed_depth ? far : near, z1 = reversed_depth ? near : far;  // depth 0 and depth 1
    if (!orthographic) return glm::perspective(glm::radians(fov_y_degrees), aspect, z0, z1);
    const float h = ortho_height / 2, w = h * aspect;
    return glm::ortho(-w, w, -h, h, z0, z1);
  }
  mat4 view_projection(float aspect) const { return projection(aspect) * view(); }
};

// Normals transform by the inverse transpose of the model matrix's upper 3x3: under a
// non-uniform scale the model matrix itself would tilt them off the surface.
inline mat3 normal_matrix(const mat4& model) { return glm::transpose(glm::inverse(mat3(model))); }

}  // namespace glass
