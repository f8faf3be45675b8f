// The built-in showcase: five objects in a row on a checkered floor, one per shading model,
// left to right as the lecture introduces them: unlit (a textured cube, no lighting at all),
// flat (a coarse sphere: one colour per facet), Gouraud (a torus lit at its vertices),
// Phong (a sphere lit per pixel) and normal-mapped (a sphere whose bricks exist only in its
// normal map). A warm point light up and to the left, a cool directional fill from the right.
// Every texture is made here, so the picture needs no file.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "../shading/normal_map.hpp"
#include "scene.hpp"

namespace glass {

namespace {

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

// The floor: 30 x 30 checks of two greys (linear colours), 0.8 units each on the 24-unit floor.
Image floor_checker() {
  const int n = 240, check = 8;
  Image image(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const bool light = ((x / check) + (y / check)) % 2 == 0;
      image.at(x, y) = light ? vec4(0.55f, 0.55f, 0.52f, 1) : vec4(0.12f, 0.13f, 0.15f, 1);
    }
  return image;
}

// The unlit cube's face: 4 x 4 checks whose colours run through the hues, with a thin dark
// border, so each face shows where its texture starts and which way is up.
Image cube_face() {
  const int n = 128, check = 32;
  Image image(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int cx = x / check, cy = y / check;
      const float hue = float(cx + 4 * cy) / 16.0f * 6.0f;  // 0..6 around the colour wheel
      const vec3 rgb =
          glm::clamp(vec3(std::abs(hue - 3) - 1, 2 - std::abs(hue - 2), 2 - std::abs(hue - 4)), 0.0f, 1.0f);
      const vec3 pastel = (cx + cy) % 2 == 0 ? rgb * 0.85f + 0.1f : rgb * 0.35f + 0.05f;
      const bool border = x < 3 || y < 3 || x >= n - 3 || y >= n - 3;
      image.at(x, y) = border ? vec4(0.02f, 0.02f, 0.02f, 1) : vec4(pastel, 1);
    }
  return image;
}

// Bricks for the normal-mapped sphere, as heights (in texels): 512 x 256 texels (2:1, as the
// sphere's uv is twice as long around as from pole to pole), bricks of 32 x 16 texels, every
// other row shifted half a brick; the mortar sits 3 texels deep with a bevel 2.5 texels wide,
// and each brick is very slightly domed. Tiles in u (Wrap::repeat).
Image brick_heights() {
  const int w = 512, h = 256, bw = 32, bh = 16;
  Image heights(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int row = y / bh;
      const float fx = std::fmod(float(x) + 0.5f + (row % 2 ? bw / 2.0f : 0.0f), float(bw));
      const float fy = float(y % bh) + 0.5f;
      const float edge = std::min({fx, float(bw) - fx, fy, float(bh) - fy});  // texels to the brick's edge
      const float u = fx / bw - 0.5f, v = fy / bh - 0.5f;
      const float dome = 0.6f * (1 - 4 * (u * u + v * v));
      const float height = -3.0f + 3.0f * smoothstep(1.0f, 3.5f, edge) + dome;
      heights.at(x, y) = vec4(vec3(height), 1);
    }
  return heights;
}

std::shared_ptr<const Texture> texture_of(const Image& image) { return std::make_shared<const Texture>(image); }

SamplerState trilinear(int anisotropy) {
  SamplerState s;
  s.mag_filter = s.min_filter = Filter::linear;
  s.mip_filter = MipFilter::linear;
  s.max_anisotropy = anisotropy;
  return s;
}

// Not designated initialisers: g++ 12 warns (-Wmissing-field-initializers) on the members left out.
SceneObject object(std::string name, MeshSource mesh) {
  SceneObject o;
  o.name = std::move(name);
  o.mesh = std::move(mesh);
  return o;
}

Transform at(vec3 translate, vec3 rotate_degrees = vec3(0)) {
  Transform t;
  t.translate = translate;
  t.rotate_degrees = rotate_degrees;
  return t;
}

}  // namespace

Scene showcase_scene() {
  Scene scene;
  scene.source_name = "showcase";
  scene.camera = Camera{.eye = {0, 3.1f, 7.6f}, .target = {0, -0.25f, 0}, .up = {0, 1, 0}, .fov_y_degrees = 40};
  scene.lights.ambient = vec3(0.05f, 0.055f, 0.07f);
  // A gentle quadratic falloff darkens the back of the floor, so the row stands out from it.
  scene.lights.points.push_back({.position = {-3.5f, 4.5f, 4.0f},
                                 .color = vec3(1.5f, 1.4f, 1.23f),
                                 .constant = 1,
                                 .linear = 0,
                                 .quadratic = 0.012f});
  scene.lights.directionals.push_back({.direction = {0.6f, -0.5f, -0.6f}, .color = vec3(0.22f, 0.27f, 0.38f)});
  scene.settings.width = 960;
  scene.settings.height = 540;
  scene.settings.samples = 4;
  scene.settings.background = vec4(0.004f, 0.005f, 0.009f, 1);

  const float spacing = 1.95f, radius = 0.75f, floor_y = -0.75f;
  const auto column = [&](int i) { return (float(i) - 2.0f) * spacing; };

  // The floor: Phong, its checks a trilinear, anisotropic texture (it recedes at a grazing angle).
  SceneObject floor = object("floor", ShapePlane{.nx = 8, .nz = 8, .half_extent = 12.0f});
  floor.transform = at({0, floor_y, -6.0f});
  floor.material.shading = ShadingModel::phong;
  floor.material.material = {.diffuse = vec3(1), .specular = vec3(0.12f), .shininess = 24};
  floor.material.base_color = TextureSlot{.path = {}, .texture = texture_of(floor_checker()), .sampler = trilinear(8)};
  floor.material.cull = Cull::back;
  scene.objects.push_back(floor);

  // Unlit: the texture's colours exactly, no light, no shade: a cube reads as a flat cut-out.
  SceneObject cube = object("unlit cube", ShapeCube{.half_extent = 0.55f});
  cube.transform = at({column(0), floor_y + 0.55f * 1.2f, 0}, {18, 35, 0});
  cube.material.shading = ShadingModel::unlit;
  cube.material.material.diffuse = vec3(1);
  cube.material.base_color = TextureSlot{.path = {}, .texture = texture_of(cube_face()), .sampler = trilinear(4)};
  cube.material.cull = Cull::back;
  scene.objects.push_back(cube);

  const Material shiny{.diffuse = vec3(0.8f, 0.2f, 0.1f), .specular = vec3(0.6f), .shininess = 60};

  // Flat: a coarse sphere, one colour per facet.
  SceneObject flat = object("flat sphere", ShapeSphere{.segments = 16, .rings = 10, .radius = radius});
  flat.transform = at({column(1), 0, 0});
  flat.material.shading = ShadingModel::flat;
  flat.material.material = shiny;
  flat.material.material.diffuse = vec3(0.85f, 0.42f, 0.08f);
  flat.material.cull = Cull::back;
  scene.objects.push_back(flat);

  // Gouraud: a torus, lit at its vertices; the highlight is smeared along its facets.
  SceneObject torus = object("gouraud torus", ShapeTorus{.major = 0.55f, .minor = 0.24f, .segments = 32, .sides = 14});
  torus.transform = at({column(2), 0.05f, 0}, {62, 0, 0});
  torus.material.shading = ShadingModel::gouraud;
  torus.material.material = shiny;
  torus.material.material.diffuse = vec3(0.15f, 0.6f, 0.2f);
  torus.material.material.shininess = 24;  // a broad lobe, so the vertices catch some of it
  torus.material.cull = Cull::back;
  scene.objects.push_back(torus);

  // Phong: the same light per pixel: a round highlight.
  SceneObject phong = object("phong sphere", ShapeSphere{.segments = 32, .rings = 16, .radius = radius});
  phong.transform = at({column(3), 0, 0});
  phong.material.shading = ShadingModel::phong;
  phong.material.material = shiny;
  phong.material.material.diffuse = vec3(0.12f, 0.3f, 0.85f);
  phong.material.cull = Cull::back;
  scene.objects.push_back(phong);

  // Normal-mapped: Phong with the normal from a map of bricks in tangent space; the
  // silhouette stays a smooth sphere, only the shading has the mortar.
  SceneObject bricks = object("normal-mapped sphere", ShapeSphere{.segments = 64, .rings = 32, .radius = radius});
  bricks.transform = at({column(4), 0, 0}, {0, -20, 0});
  bricks.material.shading = ShadingModel::normal_mapped;
  bricks.material.material = {.diffuse = vec3(0.75f, 0.32f, 0.22f), .specular = vec3(0.35f), .shininess = 40};
  SamplerState repeat_u = trilinear(4);
  repeat_u.wrap_v = Wrap::clamp_to_edge;
  bricks.material.normal_map =
      TextureSlot{.path = {},
                  .texture = texture_of(height_to_normal_map(brick_heights(), 1.0f, {.wrap = Wrap::repeat})),
                  .sampler = repeat_u};
  bricks.material.cull = Cull::back;
  scene.objects.push_back(bricks);

  return scene;
}

}  // namespace glass
