#include "standard_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "01_hello_texture/hello_texture.hpp"
#include "scene/scene_shader.hpp"
#include "student_shader.hpp"

#ifndef GLASS_IMAGES_DIR
#define GLASS_IMAGES_DIR ""
#endif

namespace glass::bench {

namespace {

constexpr float kPi = 3.14159265358979f;

// 100,000 and 400,000 triangles: make_uv_sphere makes 2·segments·(rings − 1) (one triangle a
// segment in each polar cap, two in every other band): 2·316·158 = 99,856 and 2·632·316 = 399,424.
constexpr int kSphereSegments = 316, kSphereRings = 159;
constexpr int kBigSphereSegments = 632, kBigSphereRings = 317;

// A 1024x1024 colour texture with detail at every scale, so that minification and the blend
// between mip levels show: 64-texel checks of two colours, a brightness ramp along u, and a
// one-texel grid line every 16 texels (which only a filtered mip level can show without
// aliasing). Linear colours, made in code: no file, the same on every machine.
Texture make_checker_texture() {
  constexpr int n = 1024;
  Image image(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const bool check = ((x / 64) + (y / 64)) % 2 == 0;
      vec3 c = check ? vec3(0.80f, 0.62f, 0.30f) : vec3(0.10f, 0.22f, 0.45f);
      c *= 0.4f + 0.6f * float(x) / float(n - 1);
      if (x % 16 == 0 || y % 16 == 0) c = vec3(0.9f, 0.9f, 0.85f);
      image.at(x, y) = vec4(c, 1.0f);
    }
  return Texture(image);
}

// A 1024x1024 normal map: a height field of bumps, h = 6·sin(2πx/128)·sin(2πy/128) texel widths,
// turned into normals by height_to_normal_map (central differences, repeating like the sphere's u).
Texture make_bump_normal_map() {
  constexpr int n = 1024;
  Image heights(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float h = 6.0f * std::sin(2 * kPi * float(x) / 128.0f) * std::sin(2 * kPi * float(y) / 128.0f);
      heights.at(x, y) = vec4(h, h, h, 1.0f);
    }
  return Texture(height_to_normal_map(heights, 1.0f, {.wrap = Wrap::repeat}));
}

SamplerState trilinear() {
  SamplerState s;
  s.min_filter = Filter::linear, s.mag_filter = Filter::linear, s.mip_filter = MipFilter::linear;
  s.wrap_u = Wrap::repeat, s.wrap_v = Wrap::clamp_to_edge;  // around the sphere; not across its poles
  return s;
}

// One white point light up and to the right of the camera, a little ambient; Blinn-Phong.
Lights standard_lights() {
  Lights lights;
  lights.ambient = vec3(0.08f);
  lights.points.push_back(PointLight{.position = vec3(3.0f, 3.0f, 4.0f), .color = vec3(1.0f)});
  return lights;
}

// The sphere (radius 1) seen from distance 3 with a 45° field of view: its outline's radius is
// tan(asin(1/3)) / tan(22.5°) = 0.854 of the half height, 461 of 540 pixels at 1080, so it covers
// π·461² ≈ 668,000 of 2,073,600 pixels: about a third of the frame. Turned so the texture's
// seam and poles are not square on.
void sphere_camera(StandardScene& s) {
  s.model = glm::rotate(glm::rotate(mat4(1), glm::radians(20.0f), vec3(1, 0, 0)), glm::radians(30.0f), vec3(0, 1, 0));
  s.eye = glm::normalize(vec3(0.0f, 0.6f, 2.9f)) * 3.0f;
  s.view = glm::lookAt(s.eye, vec3(0), vec3(0, 1, 0));
  s.projection = glm::perspective(glm::radians(45.0f), float(s.width) / float(s.height), 0.1f, 100.0f);
}

// The full-screen quad: make_quad's [-1, 1]² at z = 0.5 with identity view and projection, so
// it covers normalised device coordinates exactly, every pixel once (two triangles, one shared
// edge: the fill rule gives each pixel to one of them).
void quad_camera(StandardScene& s) {
  s.model = glm::translate(mat4(1), vec3(0, 0, 0.5f));
  s.view = mat4(1), s.projection = mat4(1);
  s.eye = vec3(0, 0, 3);
}

}  // namespace

std::vector<std::string> standard_scene_names() {
  return {"SphereFlat", "SphereGouraudTexture", "SpherePhongTrilinear", "SphereNormalMapped",
          "QuadFlat",   "QuadPhong",            "Sphere400kPhong",      "HelloTextureCube",
          "SphereStudent", "SpherePbr"};
}

StandardScene make_standard_scene(const std::string& name, int width, int height, const std::string& images_dir) {
  StandardScene s;
  s.name = name, s.width = width, s.height = height;
  s.lights = standard_lights();
  s.material = Material{.diffuse = vec3(0.8f), .specular = vec3(0.4f), .shininess = 48.0f};
  const bool sphere = name.rfind("Sphere", 0) == 0;
  if (sphere) {
    sphere_camera(s);
    s.mesh = name == "Sphere400kPhong" ? make_uv_sphere(kBigSphereSegments, kBigSphereRings)
                                       : make_uv_sphere(kSphereSegments, kSphereRings);
  }
  if (name == "SphereFlat") {
    s.shading = Shading::unlit;
    s.material.diffuse = vec3(0.90f, 0.35f, 0.20f);
  } else if (name == "SphereGouraudTexture") {
    s.shading = Shading::gouraud_textured;
    s.base_color = make_checker_texture(), s.sampler = trilinear();
  } else if (name == "SpherePhongTrilinear") {
    s.shading = Shading::phong_textured;
    s.base_color = make_checker_texture(), s.sampler = trilinear();
  } else if (name == "SphereNormalMapped") {
    s.shading = Shading::normal_mapped;
    s.normal_map = make_bump_normal_map(), s.sampler = trilinear();
    s.material.diffuse = vec3(0.75f, 0.55f, 0.35f);
    generate_tangents(s.mesh);
  } else if (name == "SphereStudent") {
    // The student's sphere: the checker texture read by texture() (bilinear, level 0, repeat).
    s.shading = Shading::student;
    s.base_color = make_checker_texture();
    s.sampler = SamplerState{.wrap_u = Wrap::repeat, .wrap_v = Wrap::clamp_to_edge};
  } else if (name == "SpherePbr") {
    // A rough red dielectric with a little metal: both lobes, the highlight well inside the disc.
    s.shading = Shading::pbr;
    s.pbr = PbrMaterial{.base_color = vec3(0.85f, 0.35f, 0.20f), .metallic = 0.25f, .roughness = 0.4f};
  } else if (name == "Sphere400kPhong") {
    s.shading = Shading::phong;
    s.material.diffuse = vec3(0.35f, 0.55f, 0.80f);
  } else if (name == "QuadFlat" || name == "QuadPhong") {
    quad_camera(s);
    s.mesh = make_quad();
    s.shading = name == "QuadFlat" ? Shading::unlit : Shading::phong;
    s.material.diffuse = name == "QuadFlat" ? vec3(0.20f, 0.60f, 0.35f) : vec3(0.70f, 0.60f, 0.50f);
    s.lights.points[0].position = vec3(0.3f, 0.4f, 1.5f);  // a highlight inside the frame
  } else if (name == "HelloTextureCube") {
    // Lesson 1's draw_scene (examples/01_hello_texture/hello_texture.hpp), its matrices and texture.
    s.shading = Shading::hello_texture;
    s.mesh = make_cube();
    const std::string dir = images_dir.empty() ? std::string(GLASS_IMAGES_DIR) : images_dir;
    s.base_color = load_texture(dir + "/textures/chelsea_256.png");
    s.sampler = SamplerState{};  // texture2D: bilinear, level 0, repeat
    s.projection = glm::perspective(glm::radians(45.0f), float(width) / float(height), 0.1f, 100.0f);
    s.eye = vec3(2.6f, 2.0f, 3.4f);
    s.view = glm::lookAt(s.eye, vec3(0.0f), vec3(0, 1, 0));
    s.model = glm::rotate(mat4(1.0f), glm::radians(-10.0f), vec3(0, 1, 0));
  } else {
    std::string known;
    for (const std::string& n : standard_scene_names()) known += (known.empty() ? "" : ", ") + n;
    std::string message = "make_standard_scene: unknown scene '";
    message += name;
    message += "'; the scenes are ";
    message += known;
    throw Error(message);
  }
  return s;
}

DrawStats draw_standard_scene(const StandardScene& s, RenderTarget& target, DrawOptions options) {
  if (target.width() != s.width || target.height() != s.height)
    throw Error("draw_standard_scene: scene " + s.name + " is " + std::to_string(s.width) + "x" +
                std::to_string(s.height) + ", the target " + std::to_string(target.width()) + "x" +
                std::to_string(target.height()));
  options.cull = s.cull;
  target.clear(s.clear_color, 1.0f, options.threads);  // on the draw's threads
  const mat4 vp = s.view_projection();
  const mat3 normals = normal_matrix(s.model);
  const Sampler2D base{&s.base_color, s.sampler}, normal_map{&s.normal_map, s.sampler};
  switch (s.shading) {
    case Shading::unlit: {
      constexpr Features f{.model = ShadingModel::unlit};
      SceneShader<f> shader;
      shader.model = s.model, shader.view_projection = vp, shader.material = s.material;
      return draw(target, s.mesh, shader, options);
    }
    case Shading::gouraud_textured: {
      constexpr Features f{.model = ShadingModel::gouraud, .textured = true};  // the point light is a run-time loop
      SceneShader<f> shader;
      shader.model = s.model, shader.view_projection = vp, shader.normals = normals;
      shader.lights = &s.lights, shader.material = s.material, shader.eye = s.eye, shader.base_color = base;
      return draw(target, s.mesh, shader, options);
    }
    case Shading::phong_textured: {
      constexpr Features f{.model = ShadingModel::phong, .textured = true, .specular = true};  // the point light is a run-time loop
      SceneShader<f> shader;
      shader.model = s.model, shader.view_projection = vp, shader.normals = normals;
      shader.lights = &s.lights, shader.material = s.material, shader.eye = s.eye, shader.base_color = base;
      return draw(target, s.mesh, shader, options);
    }
    case Shading::normal_mapped: {
      WorldSpaceNormalMapShader shader;
      shader.model = s.model, shader.view_projection = vp, shader.normals = normals;
      shader.lights = &s.lights, shader.material = s.material, shader.eye = s.eye, shader.normal_map = normal_map;
      return draw(target, s.mesh, shader, options);
    }
    case Shading::phong: {
      PhongShader shader;
      shader.model = s.model, shader.view_projection = vp, shader.normals = normals;
      shader.lights = &s.lights, shader.material = s.material, shader.eye = s.eye;
      return draw(target, s.mesh, shader, options);
    }
    case Shading::student: {
      StudentShader shader;
      shader.model = s.model, shader.view_projection = vp, shader.normals = normals, shader.eye = s.eye;
      const PointLight& light = s.lights.points.at(0);
      shader.light_position = light.position, shader.light_color = light.color, shader.ambient = s.lights.ambient;
      shader.specular = s.material.specular, shader.shininess = s.material.shininess;
      shader.base_color = base;
      return draw(target, s.mesh, shader, options);
    }
    case Shading::hello_texture: {
      const hello_texture::HelloTextureShader shader{vp * s.model, base};
      return draw(target, s.mesh, shader, options);
    }
    case Shading::pbr: {
      PbrShader shader;
      shader.model = s.model, shader.view_projection = vp, shader.normals = normals;
      shader.lights = &s.lights, shader.material = s.pbr, shader.eye = s.eye;
      return draw(target, s.mesh, shader, options);
    }
  }
  throw Error("draw_standard_scene: unknown shading " + std::to_string(int(s.shading)));
}

std::vector<std::uint8_t> to_srgb8(const Image& image) {
  std::vector<std::uint8_t> bytes(image.pixels.size() * 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) bytes[i * 3 + std::size_t(c)] = encode_srgb8(image.pixels[i][c]);
  return bytes;
}

Agreement compare_images(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw Error("compare_images: sizes differ, " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
  const std::vector<std::uint8_t> x = to_srgb8(a), y = to_srgb8(b);
  const std::size_t pixels = a.pixels.size();
  double squared = 0;
  std::size_t over_1 = 0, over_8 = 0;
  Agreement r;
  for (std::size_t i = 0; i < pixels; ++i) {
    int largest = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      const int d = std::abs(int(x[i * 3 + c]) - int(y[i * 3 + c]));
      squared += double(d) * double(d);
      largest = std::max(largest, d);
    }
    over_1 += largest > 1, over_8 += largest > 8;
    r.max_difference = std::max(r.max_difference, largest);
  }
  const double mse = pixels ? squared / double(pixels * 3) : 0;
  r.psnr_db = mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  r.share_over_1 = pixels ? double(over_1) / double(pixels) : 0;
  r.share_over_8 = pixels ? double(over_8) / double(pixels) : 0;
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : (v[h - 1] + v[h]) / 2;
}

Image difference_image(const Image& a, const Image& b) {
  Image d(a.width, a.height);
  const std::vector<std::uint8_t> x = to_srgb8(a), y = to_srgb8(b);
  for (std::size_t i = 0; i < d.pixels.size() && i < b.pixels.size(); ++i)
    for (std::size_t c = 0; c < 3; ++c) {
      const int diff = std::min(255, 4 * std::abs(int(x[i * 3 + c]) - int(y[i * 3 + c])));
      d.pixels[i][int(c)] = srgb_to_linear(float(diff) / 255.0f);  // saves as 4·|difference| levels
    }
  return d;
}

}  // namespace glass::bench
