// The standard benchmark scenes (issue 8), built once and drawn by Glass or, through
// gl_renderer.hpp, by OpenGL on Mesa's llvmpipe from the very same data: mesh, textures
// (every mip level), camera matrices, light and material. Used by standard_benchmark.cpp,
// llvmpipe_compare.cpp and tests/llvmpipe_agreement_test.cpp.
//
// Each scene is drawn with one of the library's own shaders, so the benchmark measures what a
// user runs:
//   Shading::unlit             SceneShader<unlit>: the material's diffuse colour, no varyings
//   Shading::gouraud_textured  SceneShader<gouraud + texture>, lit by point lights: the light per vertex,
//                              diffuse × texel per fragment (shaders/gouraud.hpp has no texture)
//   Shading::phong_textured    SceneShader<phong + texture + specular>, point lights: Blinn-Phong
//                              per fragment, the base colour trilinear-filtered (LitTextureShader
//                              samples level 0 only, so it cannot show trilinear filtering)
//   Shading::normal_mapped     WorldSpaceNormalMapShader (shaders/normal_mapped.hpp)
//   Shading::phong             PhongShader (shaders/phong.hpp)
//   Shading::hello_texture     hello_texture::HelloTextureShader (lesson 1): bilinear, level 0
//   Shading::student           StudentShader (student_shader.hpp): Blinn-Phong + bilinear texture,
//                              level 0, in the plainest style (normalize, max, pow, texture)
//   Shading::pbr               PbrShader (shaders/pbr.hpp): glTF's metallic-roughness BRDF per
//                              fragment (the factors of `pbr`, no textures)
// gl_renderer.cpp holds the same formulas in GLSL 330, one #define per shading.
#pragma once

#include <string>
#include <vector>

#include <glass.hpp>

namespace glass::bench {

enum class Shading { unlit, gouraud_textured, phong_textured, normal_mapped, phong, hello_texture, student, pbr };

struct StandardScene {
  std::string name;  // as the benchmark and the comparison print it, e.g. "SpherePhongTrilinear"
  Shading shading = Shading::phong;
  int width = 1920, height = 1080;
  Mesh mesh;
  Texture base_color;  // the textured shadings; empty (0x0) otherwise
  Texture normal_map;  // Shading::normal_mapped: a data texture (height_to_normal_map)
  SamplerState sampler;  // for both textures
  mat4 model{1}, view{1}, projection{1};
  vec3 eye{0, 0, 3};  // the camera position the shaders light from
  Lights lights;
  Material material;
  PbrMaterial pbr;  // Shading::pbr's
  Cull cull = Cull::back;
  vec4 clear_color{0.02f, 0.02f, 0.03f, 1.0f};

  mat4 view_projection() const { return projection * view; }
  std::size_t triangles() const { return mesh.indices.size() / 3; }
};

// The scene names, in the order the comparison prints them:
//   SphereFlat, SphereGouraudTexture, SpherePhongTrilinear, SphereNormalMapped,
//   QuadFlat, QuadPhong, Sphere400kPhong, HelloTextureCube, SphereStudent, SpherePbr.
std::vector<std::string> standard_scene_names();

// Builds scene `name` at width x height (1920x1080 is the standard size; the agreement test
// uses a smaller one). Deterministic: the textures are made in code, except the cube's, which
// is images/textures/chelsea_256.png as in lesson 1 (`images_dir` is the images/ directory).
// Throws glass::Error for an unknown name, listing the known ones.
StandardScene make_standard_scene(const std::string& name, int width = 1920, int height = 1080,
                                  const std::string& images_dir = "");

// Clears `target` (scene.clear_color, depth 1) and draws the scene into it with `options`
// (threads, tile size, rasterizer; the scene's cull mode replaces options.cull).
// Precondition: target is scene.width x scene.height with a depth buffer.
DrawStats draw_standard_scene(const StandardScene& scene, RenderTarget& target, DrawOptions options = {});

// The image as 8-bit sRGB RGB, the bytes a PNG save stores (encode_srgb8): row 0 the top row.
std::vector<std::uint8_t> to_srgb8(const Image& image);

// How well two images of the same size agree, over 8-bit sRGB RGB (what Glass saves).
struct Agreement {
  double psnr_db = 0;           // 10·log10(255² / MSE) over all channels; +infinity when identical
  double share_over_1 = 0;      // pixels whose largest channel difference is more than 1 level
  double share_over_8 = 0;      // ... more than 8 levels
  int max_difference = 0;       // the largest channel difference anywhere, in levels
};
Agreement compare_images(const Image& a, const Image& b);

// The median of a list of times (the mean of the middle two for an even count); 0 when empty.
double median(std::vector<double> values);

// |a − b| per channel ×4 (so small differences show), 8-bit sRGB levels, as a linear image to save.
Image difference_image(const Image& a, const Image& b);

}  // namespace glass::bench
