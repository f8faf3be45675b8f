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
#include <optional>
#include <string>
#include <vector>

#include "../pipeline/counters.hpp"
#include "../pipeline/draw.hpp"
#include "../pipeline/render_target.hpp"
#include "../pipeline/stats.hpp"
#include "../pipeline/trace.hpp"
#include "../texture/image.hpp"
#include "scene.hpp"

namespace glass {

struct RenderOptions {
  std::optional<int> width, height;  // override the scene's settings
  std::optional<int> samples;
  std::optional<int> threads;
  View view = View::color;
  std::optional<ivec2> trace_pixel;  // record that pixel's history (result.trace); in output pixels
  // Called with the fraction done (0 to 1) between draws; the command line's progress bar.
  std::function<void(double)> progress;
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
  Material material;
  std::optional<Sampler2D> base_color, normal_map;  // bound when the material has them
};

struct RenderResult {
  Image image;                    // linear RGBA, width x height of the output
  DrawStats stats;                // all draws together (at the supersampled resolution)
  SimulationCounters counters;    // what was simulated, across the whole render (loading included)
  std::optional<PixelTrace> trace;
  std::vector<std::string> variants;  // the shader variant each object used, e.g. "phong+texture+point"
  double seconds = 0;             // wall time of the render, loading included
};

RenderResult render(const Scene& scene, const RenderOptions& options = {});

// Renders every output the scene lists (scene.outputs), each in its view. Returns the
// colour render's result (or the first output's).
RenderResult render_outputs(const Scene& scene, const RenderOptions& options = {});

}  // namespace glass
