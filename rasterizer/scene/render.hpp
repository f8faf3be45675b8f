// glass::render(scene, options): a scene in, an image and its statistics out.
//
// Each object's material picks, at compile time, the shader variant with only the effects it
// uses (scene/scene_shader.hpp): a material without textures interpolates no uvs and samples
// nothing, without a normal map no tangents are generated or interpolated, without lights no
// lighting is evaluated. result.counters proves it.
//
// render_with(scene, options, make_shader) draws the same scene with your own shader (an
// autograder renders a student's shader and compares it with a reference pixel for pixel):
// make_shader(const ObjectContext&) returns a shader (shader.hpp's contract) for one object.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../pipeline/counters.hpp"
#include "../pipeline/draw.hpp"
#include "../pipeline/render_target.hpp"
#include "../pipeline/stats.hpp"
#include "../pipeline/trace.hpp"
#include "../shading/shaders/pbr.hpp"
#include "../image.hpp"
#include "scene.hpp"

namespace glass {

struct RenderOptions {
  std::optional<int> width{}, height{};  // override the scene's settings
  std::optional<int> samples{};
  std::optional<int> threads{};
  std::optional<ColorFormat> color_format{};  // RenderSettings::color_format
  View view = View::color;
  ShadingPath shading = ShadingPath::automatic;  // DrawOptions::shading: the same image either way
  Rasterizer rasterizer = Rasterizer::halfspace;  // DrawOptions::rasterizer: the same image either way
  std::optional<ivec2> trace_pixel{};  // record that pixel's history (result.trace); in output pixels
  // Called with the fraction done (0 to 1) between draws; the command line's progress bar.
  std::function<void(double)> progress{};
};

// What render() needs to know about one object to draw it: everything a shader's uniforms
// come from, already loaded.
struct ObjectContext {
  const SceneObject& object;
  int index = 0;  // in scene.objects
  const Mesh& mesh;
  mat4 model{1}, view{1}, projection{1}, view_projection{1};
  mat3 normals{1};  // normal_matrix(model)
  vec3 eye{0, 0, 0};
  const Lights& lights;
  Material material{};
  std::optional<Sampler2D> base_color{}, normal_map{};  // bound when the material has them
  std::optional<Sampler2D> metallic_roughness{}, occlusion{}, emissive{};  // pbr's, when it has them
};

// The reference pbr shader for an object whose material is shading pbr (as render() draws it,
// through PbrSceneShader's variants, bit for bit): its factors, textures, alpha and sidedness.
PbrShader pbr_shader(const ObjectContext& c);
PbrMaps pbr_maps(const ObjectContext& c);  // its textures

struct RenderResult {
  Image image{};                    // linear RGBA, width x height of the output (of an 8-bit target: srgb8 decoded)
  // An 8-bit target's output (color_format srgb8_alpha8, the colour and wireframe views): its bytes
  // as drawn (one sample per pixel) or resolved (the samples decoded, averaged in linear as the
  // float resolve does, encoded once). save_result stores them as they are.
  std::optional<Srgb8Image> srgb8{};
  DrawStats stats{};                // all draws together (at the supersampled resolution)
  SimulationCounters counters{};    // what was simulated, across the whole render (loading included)
  std::optional<PixelTrace> trace{};
  std::vector<std::string> variants{};  // the shader variant each object used, e.g. "phong+texture+point"
  // The name of each object drawn, in the order of `variants` (a pass after another, as the
  // wireframe view's, starts again): a mesh file drawn with its own materials is one object a
  // material, named "<object> / <material>".
  std::vector<std::string> drawn{};
  std::vector<std::string> warnings{};  // what loading the mesh files and their materials let pass, each once
  double seconds = 0;             // wall time of the render, loading included
};

RenderResult render(const Scene& scene, const RenderOptions& options = {});

// Saves a render's output (save_image): an 8-bit target's bytes as they are (to a float format
// decoded), else the float image.
void save_result(const std::filesystem::path& path, const RenderResult& result);

template <class MakeShader>
RenderResult render_with(const Scene& scene, const RenderOptions& options, MakeShader&& make_shader);

// Renders every output the scene lists (scene.outputs), each in its view. Returns the
// colour render's result (or the first output's).
RenderResult render_outputs(const Scene& scene, const RenderOptions& options = {});

// The scene with what render() reads from files or makes before drawing made once: every mesh
// in memory (a mesh file of several meshes becomes one object per mesh, each with the object's
// name and transform, and its material: the object's, or with file_materials the file's, resolved), every texture loaded, each height map turned into its normal
// map, the tangents of every object with a map generated. render() of the prepared scene gives
// the same image, statistics and traces as of the scene, with any options; only the counters of
// what preparing did (tangent frames, mip levels) and the variants' count (one per object) differ.
// glass view prepares a scene once per load of its file, then renders it every frame.
// Throws glass::Error as render() would for a file that cannot be read or a bad material.
// `warnings`, if given, receives what render() would report in RenderResult::warnings.
Scene prepare_scene(const Scene& scene, std::vector<std::string>* warnings = nullptr);

// The pieces render() and render_with() share: options checked, assets loaded, the target
// made; then one draw per object mesh; then the resolve and the statistics.
namespace detail {

// What render() draws for a scene object: the object with its meshes, or, for a mesh file drawn
// with its own materials, one of these for each mesh of the file, `object` a SceneObject of that
// mesh and its material (owned here).
struct PreparedObject {
  const SceneObject* object = nullptr;
  std::size_t index = 0;  // in scene.objects
  std::shared_ptr<const SceneObject> owned{};
  std::vector<std::shared_ptr<const Mesh>> meshes{};  // a file may hold several
  std::optional<Sampler2D> base_color{}, normal_map{}, metallic_roughness{}, occlusion{}, emissive{};
  bool vertex_colors = false;  // a mesh has a colour that is not white (MeshVertex::color)
};

struct RenderJob {
  const Scene* scene = nullptr;
  RenderOptions options{};
  int width = 0, height = 0;  // of the output
  int samples = 1, factor = 1;  // samples per pixel = factor²
  int threads = 0;              // DrawOptions::threads: 0 all cores, 1 single-threaded
  ColorFormat color_format = ColorFormat::rgba32f;  // the target's
  std::unique_ptr<RenderTarget> target{};
  std::vector<PreparedObject> objects{};
  std::vector<std::shared_ptr<const Texture>> textures{};  // loaded for this render; the samplers point into them
  mat4 view{1}, projection{1};
  std::optional<PixelTrace> trace{};
  DrawStats stats{};
  std::vector<std::string> variants{};
  std::vector<std::string> warnings{};
  SimulationCounters counters_at_start{};
  double start_seconds = 0;
  std::size_t draws_done = 0, draws_total = 0;
};

// Checks the options against the scene (sizes, samples, the traced pixel), loads every mesh
// and texture (tangents only for materials that need them), and makes the target.
std::unique_ptr<RenderJob> begin_render(const Scene& scene, const RenderOptions& options);
ObjectContext object_context(const RenderJob& job, std::size_t object, std::size_t mesh);
DrawOptions object_draw_options(RenderJob& job, std::size_t object);
void draw_done(RenderJob& job, const DrawStats& stats);
// Resolves the samples (box filter), adds up the statistics, and hands back the image.
RenderResult finish_render(RenderJob& job);

}  // namespace detail

template <class MakeShader>
RenderResult render_with(const Scene& scene, const RenderOptions& options, MakeShader&& make_shader) {
  if (options.view != View::color) throw Error("render_with draws your shader: the view must be color");
  const std::unique_ptr<detail::RenderJob> job = detail::begin_render(scene, options);
  for (std::size_t i = 0; i < job->objects.size(); ++i) {
    for (std::size_t m = 0; m < job->objects[i].meshes.size(); ++m) {
      const auto shader = make_shader(detail::object_context(*job, i, m));
      detail::draw_done(*job, draw(*job->target, *job->objects[i].meshes[m], shader, detail::object_draw_options(*job, i)));
    }
  }
  return detail::finish_render(*job);
}

}  // namespace glass
