// The assignment's scene, built in C++ (a course could equally load a scene file with
// glass::load_scene): a ball and a squashed torus (the normal matrix matters under
// non-uniform scale), Phong specular, a point light, a directional light and ambient light.
#pragma once

#include <glass.hpp>
#include <scene/render.hpp>

namespace assignment {

inline glass::Scene scene() {
  glass::Scene s;
  s.camera.eye = {0.0f, 1.6f, 4.2f};
  s.camera.target = {0.0f, 0.1f, 0.0f};
  s.lights.ambient = {0.08f, 0.08f, 0.1f};
  s.lights.points.push_back({.position = {2.5f, 3.0f, 2.0f}, .color = {0.9f, 0.85f, 0.8f}});
  s.lights.directionals.push_back({.direction = {1.0f, -0.5f, -1.0f}, .color = {0.2f, 0.25f, 0.35f}});

  glass::MaterialDesc red;
  red.shading = glass::ShadingModel::phong;
  red.material = {.diffuse = {0.75f, 0.2f, 0.15f}, .specular = {0.6f, 0.6f, 0.6f}, .shininess = 40.0f,
                  .specular_model = glass::Specular::phong};
  glass::SceneObject ball;
  ball.name = "ball";
  ball.mesh = glass::ShapeSphere{.segments = 40, .rings = 20};
  ball.transform.translate = {-0.7f, 0.0f, 0.0f};
  ball.transform.scale = {0.8f, 0.8f, 0.8f};
  ball.material = red;
  s.objects.push_back(ball);

  glass::MaterialDesc teal = red;
  teal.material.diffuse = {0.1f, 0.55f, 0.6f};
  teal.material.shininess = 12.0f;
  glass::SceneObject torus;
  torus.name = "torus";
  torus.mesh = glass::ShapeTorus{};
  torus.transform.translate = {0.9f, 0.0f, -0.3f};
  torus.transform.rotate_degrees = {60.0f, 20.0f, 0.0f};
  torus.transform.scale = {0.7f, 0.7f, 0.45f};
  torus.material = teal;
  s.objects.push_back(torus);

  s.settings.width = 320;
  s.settings.height = 240;
  s.settings.background = {0.02f, 0.02f, 0.03f, 1.0f};
  return s;
}

}  // namespace assignment
