// Lights. Colours are linear RGB intensities; positions and directions in world space.
#pragma once

#include <vector>

#include "../math.hpp"

namespace glass {

struct PointLight {
  vec3 position{0, 0, 0};
  vec3 color{1, 1, 1};
  // Intensity falls off as 1 / (constant + linear·d + quadratic·d²); the default is none.
  float constant = 1.0f, linear = 0.0f, quadratic = 0.0f;
};

struct DirectionalLight {
  vec3 direction{0, -1, 0};  // the way the light travels (towards the surface)
  vec3 color{1, 1, 1};
};

struct Lights {
  vec3 ambient{0, 0, 0};
  std::vector<PointLight> points;
  std::vector<DirectionalLight> directionals;
};

}  // namespace glass
