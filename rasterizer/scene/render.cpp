#include "render.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <map>
#include <string>
#include <type_traits>
#include <utility>

#include "../error.hpp"
#include "../geometry/gltf.hpp"
#include "../geometry/obj.hpp"
#include "../geometry/shapes.hpp"
#include "file_materials.hpp"
#include "settings.hpp"
#include "../shading/camera.hpp"
#include "debug_views.hpp"
#include "render_variants.hpp"
#include "scene_shader.hpp"

namespace glass {

std::string variant_name(const Features& f) {
  std::string name = shading_model_name(f.model);
  if (f.textured) name += "+texture";
  if (f.specular) name += "+specular";
  if (f.point_lights) name += "+point";
  if (f.directional_lights) name += "+directional";
  if (f.normal_map) name += "+normal_map";
  if (f.vertex_color) name += "+vertex_color";
  return name;
}

namespace detail {
namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string where(const Scene& scene, std::size_t object) {
  std::string s = scene.source_name.empty() ? "scene" : scene.source_name;
  s += ": objects[" + std::to_string(object) + "]";
  if (!scene.objects[object].name.empty()) s += " (" + detail::in_quotes(scene.objects[object].name) + ")";
  return s;
}

std::filesystem::path resolve(const Scene& scene, const std::filesystem::path& p) {
  return p.is_absolute() || scene.base_dir.empty() ? p : scene.base_dir / p;
}

bool has_tangents(const Mesh& mesh) {
  for (const MeshVertex& v : mesh.vertices)
    if (v.tangent != vec4(0)) return true;
  return mesh.vertices.empty();
}

// A colour that is not white (MeshVertex::color): a white one multiplies the base colour by 1,
// exactly, so a mesh without COLOR_0 draws the same bits either way and pays for no varying.
bool has_vertex_colors(const Mesh& mesh) {
  for (const MeshVertex& v : mesh.vertices)
    if (v.color != vec4(1.0f)) return true;
  return false;
}

// The meshes of object `index`, each with its material from the file when the object asks for it.
std::vector<FileMesh> load_meshes(const Scene& scene, std::size_t index, std::vector<std::string>& warnings) {
  const SceneObject& object = scene.objects[index];
  std::vector<FileMesh> meshes;
  // emplace_back() and then the mesh, not push_back(FileMesh{...}): GCC 11 warns that moving the
  // temporary's empty std::optional<MaterialDesc> reads it uninitialised (a false positive).
  const auto add = [&](Mesh&& mesh) { meshes.emplace_back().mesh = std::make_shared<const Mesh>(std::move(mesh)); };
  std::visit(
      [&](const auto& source) {
        using T = std::decay_t<decltype(source)>;
        if constexpr (std::is_same_v<T, ShapeCube>) {
          add(make_cube(source.half_extent));
        } else if constexpr (std::is_same_v<T, ShapeQuad>) {
          add(make_quad());
        } else if constexpr (std::is_same_v<T, ShapeSphere>) {
          add(make_uv_sphere(source.segments, source.rings, source.radius));
        } else if constexpr (std::is_same_v<T, ShapePlane>) {
          add(make_plane(source.nx, source.nz, source.half_extent));
        } else if constexpr (std::is_same_v<T, ShapeTorus>) {
          add(make_torus(source.major, source.minor, source.segments, source.sides));
        } else if constexpr (std::is_same_v<T, MeshFile>) {
          const std::filesystem::path path = resolve(scene, source.path);
          if (!is_mesh_file(path))
            throw Error(where(scene, index) + ": mesh file " + detail::in_quotes(path.string()) +
                        " is neither .obj nor .gltf/.glb");
          meshes = load_mesh_file(path, object.file_materials, warnings);
        } else {
          if (!source) throw Error(where(scene, index) + ": the mesh pointer is null");
          meshes.emplace_back().mesh = source;
        }
      },
      object.mesh);
  if (object.file_materials && !std::holds_alternative<MeshFile>(object.mesh))
    throw Error(where(scene, index) + ": file_materials needs a mesh file (the mesh is a shape or in memory)");
  return meshes;
}

// The texture files a render reads, each loaded once however many materials name it.
struct TextureCache {
  std::map<std::string, std::shared_ptr<const Texture>> loaded;  // by path and role (or height strength)

  std::shared_ptr<const Texture> texture(const Scene& scene, const TextureSlot& slot, ColorRole role) {
    if (slot.texture) return slot.texture;
    const std::filesystem::path path = resolve(scene, slot.path);
    auto& t = loaded[path.string() + (role == ColorRole::color ? "#color" : "#data")];
    if (!t) {
      try {
        t = std::make_shared<const Texture>(load_texture(path, role));
      } catch (const Error& e) {
        if (slot.origin.empty()) throw;
        throw Error(slot.origin + ": " + e.what());  // the file's material that names it
      }
    }
    return t;
  }

  // A height map turned into a normal map (height_to_normal_map), once per file and strength.
  std::shared_ptr<const Texture> normal_map_from_heights(const Scene& scene, const TextureSlot& slot, float strength) {
    const std::string source = slot.texture ? "in memory " + std::to_string(std::uintptr_t(slot.texture.get()))
                                            : resolve(scene, slot.path).string();
    auto& t = loaded[source + "#height" + std::to_string(strength)];  // kept here: the sampler points into it
    if (!t) {
      Image heights;
      try {
        heights = slot.texture ? image_of(*slot.texture) : load_image(resolve(scene, slot.path), ColorRole::data);
      } catch (const Error& e) {
        if (slot.origin.empty()) throw;
        throw Error(slot.origin + ": " + e.what());
      }
      t = std::make_shared<const Texture>(height_to_normal_map(heights, strength));
    }
    return t;
  }

  // A texture's level 0 back in image row order (row 0 the top), as height_to_normal_map reads it.
  static Image image_of(const Texture& src) {
    Image img(src.width(), src.height());
    for (int j = 0; j < src.height(); ++j)
      for (int i = 0; i < src.width(); ++i) img.at(i, src.height() - 1 - j) = src.texel(i, j);
    return img;
  }
};

void check_options(const Scene& scene, const RenderJob& job) {
  const std::string name = scene.source_name.empty() ? "render" : scene.source_name;
  if (job.width < 1 || job.height < 1 || job.width > kMaxViewportSize || job.height > kMaxViewportSize)
    throw Error(name + ": image size " + std::to_string(job.width) + "x" + std::to_string(job.height) +
                " is out of range (1 to " + std::to_string(kMaxViewportSize) + " per side)");
  if (job.samples != 1 && job.samples != 4 && job.samples != 16 && job.samples != 64)
    throw Error(name + ": samples must be 1, 4, 16 or 64 (a square grid per pixel); got " + std::to_string(job.samples));
  if (std::int64_t(job.width) * job.factor > kMaxViewportSize || std::int64_t(job.height) * job.factor > kMaxViewportSize)
    throw Error(name + ": " + std::to_string(job.width) + "x" + std::to_string(job.height) + " at " +
                std::to_string(job.samples) + " samples needs a " + std::to_string(job.width * job.factor) + "x" +
                std::to_string(job.height * job.factor) + " target, over the " + std::to_string(kMaxViewportSize) +
                " limit per side");
  if (job.threads < 0 || job.threads > kMaxThreads)
    throw Error(name + ": threads must be 0 (all cores) to " + std::to_string(kMaxThreads) + "; got " +
                std::to_string(job.threads));
  if (job.options.trace_pixel) {
    const ivec2 p = *job.options.trace_pixel;
    if (p.x < 0 || p.y < 0 || p.x >= job.width || p.y >= job.height)
      throw Error(name + ": traced pixel (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                  ") is outside the " + std::to_string(job.width) + "x" + std::to_string(job.height) + " image");
    if (job.samples != 1)
      throw Error(name + ": a pixel trace follows one sample per pixel: render it with samples 1 (got " +
                  std::to_string(job.samples) + ")");
  }
}

void check_material(const Scene& scene, std::size_t i, const MaterialDesc& m) {
  const bool has_map = m.normal_map || m.height_map;
  const bool maps_allowed = m.shading == ShadingModel::normal_mapped || m.shading == ShadingModel::pbr;
  if (m.shading == ShadingModel::normal_mapped && !has_map)
    throw Error(where(scene, i) + ": shading normal_mapped needs a normal_map or a height_map");
  if (!maps_allowed && has_map)
    throw Error(where(scene, i) + ": a normal or height map needs shading normal_mapped or pbr (the material says " +
                shading_model_name(m.shading) + ")");
  if (m.shading != ShadingModel::pbr && (m.metallic_roughness || m.occlusion || m.emissive_map))
    throw Error(where(scene, i) + ": a metallic_roughness, occlusion or emissive_map texture needs shading pbr (the "
                "material says " + shading_model_name(m.shading) + ")");
}

// One object's assets as render() draws them, loaded through `textures`: its meshes, with
// tangents generated where its normal map uses them (or `tangents_for_view`, a view that shows
// tangents, and it has a map), its base colour, and its normal map (a height map's, converted)
// with the sampler that samples it. begin_render and prepare_scene both load with it.
struct ObjectAssets {
  std::vector<std::shared_ptr<const Mesh>> meshes{};
  std::shared_ptr<const Texture> base_color{}, normal_map{}, metallic_roughness{}, occlusion{}, emissive{};
  SamplerState normal_sampler{};
};

ObjectAssets load_object(const Scene& scene, std::size_t i, const SceneObject& object,
                         std::vector<std::shared_ptr<const Mesh>> meshes, TextureCache& textures, bool tangents_for_view,
                         std::vector<std::string>& warnings) {
  const MaterialDesc& m = object.material;
  check_material(scene, i, m);
  if (m.shading != ShadingModel::pbr)
    for (const std::optional<TextureSlot>* t : {&m.base_color, &m.normal_map, &m.height_map})
      if (*t && !(*t)->transform.identity()) {
        warnings.push_back(((*t)->origin.empty() ? where(scene, i) : (*t)->origin) +
                           ": its uv transform (KHR_texture_transform) is applied by shading pbr only; drawn "
                           "untransformed under " + shading_model_name(m.shading));
        break;
      }
  ObjectAssets a;
  a.meshes = std::move(meshes);
  if (m.base_color) a.base_color = textures.texture(scene, *m.base_color, ColorRole::color);
  if (m.normal_map) {
    a.normal_map = textures.texture(scene, *m.normal_map, ColorRole::data);
    a.normal_sampler = m.normal_map->sampler;
  } else if (m.height_map) {
    a.normal_map = textures.normal_map_from_heights(scene, *m.height_map, m.height_strength);
    a.normal_sampler = m.height_map->sampler;
  }
  if (m.metallic_roughness) a.metallic_roughness = textures.texture(scene, *m.metallic_roughness, ColorRole::data);
  if (m.occlusion) a.occlusion = textures.texture(scene, *m.occlusion, ColorRole::data);
  if (m.emissive_map) a.emissive = textures.texture(scene, *m.emissive_map, ColorRole::color);
  // Tangents only where a normal map will use them (or a tangent view shows them).
  const bool mapped = m.shading == ShadingModel::normal_mapped || (m.shading == ShadingModel::pbr && a.normal_map);
  if (mapped || (tangents_for_view && a.normal_map)) {
    for (auto& mesh : a.meshes) {
      if (has_tangents(*mesh)) continue;
      Mesh copy = *mesh;
      generate_tangents(copy, m.tangents);
      mesh = std::make_shared<const Mesh>(std::move(copy));
    }
  }
  return a;
}

// What render() draws for scene object i: the object with all its meshes, or, for a mesh file
// drawn with its own materials, a SceneObject for each mesh with the file's material (the scene's
// overrides applied).
struct ObjectPart {
  std::shared_ptr<const SceneObject> owned{};  // null: the scene's object itself
  std::vector<std::shared_ptr<const Mesh>> meshes{};
};

std::vector<ObjectPart> object_parts(const Scene& scene, std::size_t i, std::vector<std::string>& warnings) {
  const SceneObject& object = scene.objects[i];
  std::vector<FileMesh> meshes = load_meshes(scene, i, warnings);
  std::vector<ObjectPart> parts;
  if (!object.file_materials) {
    ObjectPart p;
    for (FileMesh& f : meshes) p.meshes.push_back(std::move(f.mesh));
    parts.push_back(std::move(p));
    return parts;
  }
  for (FileMesh& f : meshes) {
    auto part = std::make_shared<SceneObject>(object);
    char index[40];  // snprintf: GCC 12's -Wrestrict misfires on "..." + std::to_string
    std::snprintf(index, sizeof index, "objects[%zu]", i);
    part->name = (object.name.empty() ? std::string(index) : object.name) + " / " + f.material_name;
    part->mesh = f.mesh;
    part->file_materials = false;
    part->material_overrides.clear();
    part->material = std::move(*f.material);
    override_material(part->material, object.material, object.material_overrides, where(scene, i));
    parts.push_back(ObjectPart{std::move(part), {std::move(f.mesh)}});
  }
  return parts;
}

}  // namespace

std::unique_ptr<RenderJob> begin_render(const Scene& scene, const RenderOptions& options) {
  auto job = std::make_unique<RenderJob>();
  job->counters_at_start = counters();
  job->start_seconds = now_seconds();
  job->scene = &scene;
  job->options = options;
  job->width = options.width.value_or(scene.settings.width);
  job->height = options.height.value_or(scene.settings.height);
  job->samples = options.samples.value_or(scene.settings.samples);
  job->threads = options.threads.value_or(scene.settings.threads);
  job->factor = job->samples == 64 ? 8 : job->samples == 16 ? 4 : job->samples == 4 ? 2 : 1;
  check_options(scene, *job);
  check_scene(scene);  // every numeric setting (settings.hpp), also for a Scene built in C++

  TextureCache textures;
  const bool view_needs_tangents =
      options.view == View::tangents || options.view == View::bitangents || options.view == View::handedness;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    for (ObjectPart& part : object_parts(scene, i, job->warnings)) {
      const SceneObject& object = part.owned ? *part.owned : scene.objects[i];
      ObjectAssets a =
          load_object(scene, i, object, std::move(part.meshes), textures, view_needs_tangents, job->warnings);
      const MaterialDesc& m = object.material;
      if (!part.owned && m.shading == ShadingModel::pbr && m.alpha_mode == AlphaMode::blend)
        job->warnings.push_back(where(scene, i) + ": alpha_mode blend is drawn opaque (Glass has no blending yet)");
      PreparedObject o;
      o.object = &object;
      o.index = i;
      o.owned = std::move(part.owned);
      o.meshes = std::move(a.meshes);
      o.vertex_colors = std::any_of(o.meshes.begin(), o.meshes.end(), [](const auto& mesh) { return has_vertex_colors(*mesh); });
      if (o.vertex_colors && !has_vertex_color_variants(m.shading))
        job->warnings.push_back(where(scene, i) + (part.owned ? " (" + object.name + ")" : std::string()) +
                                ": its vertex colours (glTF's COLOR_0, OBJ's v x y z r g b) are not drawn under shading " +
                                shading_model_name(m.shading) + " (unlit, phong and pbr draw them)");
      if (a.base_color) o.base_color = Sampler2D{a.base_color.get(), m.base_color->sampler};
      if (a.normal_map) o.normal_map = Sampler2D{a.normal_map.get(), a.normal_sampler};
      if (a.metallic_roughness) o.metallic_roughness = Sampler2D{a.metallic_roughness.get(), m.metallic_roughness->sampler};
      if (a.occlusion) o.occlusion = Sampler2D{a.occlusion.get(), m.occlusion->sampler};
      if (a.emissive) o.emissive = Sampler2D{a.emissive.get(), m.emissive_map->sampler};
      job->draws_total += o.meshes.size();
      job->objects.push_back(std::move(o));
    }
  }
  for (auto& [key, texture] : textures.loaded) job->textures.push_back(texture);  // the samplers point into these

  job->view = scene.camera.view();
  job->projection = scene.camera.projection(float(job->width) / float(job->height));
  const bool debug_view = options.view != View::color && options.view != View::wireframe;
  // A debug view's values are read back (the depth view normalises the depths it wrote): floats.
  job->color_format = debug_view ? ColorFormat::rgba32f : options.color_format.value_or(scene.settings.color_format);
  job->target = std::make_unique<RenderTarget>(
      job->width * job->factor, job->height * job->factor,
      TargetOptions{.depth = scene.settings.depth_test, .color_format = job->color_format});
  job->target->clear(debug_view ? vec4(0, 0, 0, 0) : scene.settings.background);
  if (options.trace_pixel) job->trace = PixelTrace{.pixel = *options.trace_pixel, .fragments = {}, .draws = 0};
  return job;
}

}  // namespace detail

Scene prepare_scene(const Scene& scene, std::vector<std::string>* warnings) {
  check_scene(scene);
  Scene prepared = scene;
  prepared.objects.clear();
  detail::TextureCache textures;
  std::vector<std::string> ignored;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    for (detail::ObjectPart& part : detail::object_parts(scene, i, warnings ? *warnings : ignored)) {
      const SceneObject& object = part.owned ? *part.owned : scene.objects[i];
      // Tangents for every object with a map: the shading it has (check_material), or a tangent view.
      const detail::ObjectAssets a =
          detail::load_object(scene, i, object, std::move(part.meshes), textures, true, warnings ? *warnings : ignored);
      MaterialDesc m = object.material;
      if (a.base_color) m.base_color->texture = a.base_color;
      if (a.normal_map) {  // a height map's too: the normal map begin_render binds, with its sampler
        const UvTransform transform = m.normal_map ? m.normal_map->transform : m.height_map->transform;
        m.normal_map =
            TextureSlot{.path = {}, .texture = a.normal_map, .sampler = a.normal_sampler, .origin = {}, .transform = transform};
        m.height_map.reset();
      }
      if (a.metallic_roughness) m.metallic_roughness->texture = a.metallic_roughness;
      if (a.occlusion) m.occlusion->texture = a.occlusion;
      if (a.emissive) m.emissive_map->texture = a.emissive;
      for (const std::shared_ptr<const Mesh>& mesh : a.meshes)
        prepared.objects.push_back(SceneObject{.name = object.name,
                                               .mesh = mesh,
                                               .transform = object.transform,
                                               .material = m,
                                               .file_materials = false,
                                               .material_overrides = {}});
    }
  }
  return prepared;
}

}  // namespace glass

namespace glass {
namespace detail {

ObjectContext object_context(const RenderJob& job, std::size_t object, std::size_t mesh) {
  const PreparedObject& o = job.objects[object];
  const mat4 model = o.object->transform.to_matrix();
  return ObjectContext{.object = *o.object,
                       .index = int(o.index),
                       .mesh = *o.meshes[mesh],
                       .model = model,
                       .view = job.view,
                       .projection = job.projection,
                       .view_projection = job.projection * job.view,
                       .normals = normal_matrix(model),
                       .eye = job.scene->camera.eye,
                       .lights = job.scene->lights,
                       .material = o.object->material.material,
                       .base_color = o.base_color,
                       .normal_map = o.normal_map,
                       .metallic_roughness = o.metallic_roughness,
                       .occlusion = o.occlusion,
                       .emissive = o.emissive};
}

DrawOptions object_draw_options(RenderJob& job, std::size_t object) {
  DrawOptions d;
  d.cull = job.objects[object].object->material.cull;
  d.depth_test = job.scene->settings.depth_test;
  d.threads = job.threads;
  d.shading = job.options.shading;
  d.rasterizer = job.options.rasterizer;
  if (job.trace) {
    d.trace = &*job.trace;
    d.label = job.objects[object].object->name.c_str();
  }
  return d;
}

void draw_done(RenderJob& job, const DrawStats& stats) {
  job.stats += stats;
  ++job.draws_done;
  if (job.options.progress && job.draws_total > 0)
    job.options.progress(double(job.draws_done) / double(job.draws_total));
}

RenderResult finish_render(RenderJob& job) {
  RenderResult r;
  const RenderTarget& t = *job.target;
  // The resolve: each output pixel the mean of its factor × factor samples (a box filter over
  // the pixel's square, the samples at the centres of a regular grid of sub-pixels).
  // An 8-bit target's samples are decoded, averaged the same way, and the mean encoded once.
  const int f = job.factor;
  if (t.color_format() == ColorFormat::srgb8_alpha8 && f == 1) {
    r.srgb8 = t.srgb8_image();
  } else {
    r.image = Image(job.width, job.height);
    for (int y = 0; y < job.height; ++y)
      for (int x = 0; x < job.width; ++x) {
        if (f == 1) {
          r.image.at(x, y) = t.read_color(x, y);
          continue;
        }
        vec4 sum(0);
        for (int j = 0; j < f; ++j)
          for (int i = 0; i < f; ++i) sum += t.read_color(x * f + i, y * f + j);
        r.image.at(x, y) = sum / float(f * f);
      }
    if (t.color_format() == ColorFormat::srgb8_alpha8) r.srgb8 = encode_srgb8_image(r.image);
  }
  if (r.srgb8) r.image = decode_srgb8_image(*r.srgb8);
  r.stats = job.stats;
  r.trace = std::move(job.trace);
  r.variants = std::move(job.variants);
  for (std::string& w : job.warnings)  // each once, however many objects or passes met it
    if (std::find(r.warnings.begin(), r.warnings.end(), w) == r.warnings.end()) r.warnings.push_back(std::move(w));
  for (const PreparedObject& o : job.objects) r.drawn.push_back(o.object->name);
  r.counters = counters() - job.counters_at_start;
  r.seconds = now_seconds() - job.start_seconds;
  return r;
}

}  // namespace detail

namespace {

Features features_of(const Scene& scene, const MaterialDesc& m, bool vertex_colors) {
  Features f;
  f.model = m.shading;
  f.vertex_color = vertex_colors && detail::has_vertex_color_variants(m.shading);
  f.textured = m.base_color.has_value();
  if (m.shading == ShadingModel::pbr) {
    f.textured = m.base_color || m.metallic_roughness || m.occlusion || m.emissive_map;
    f.normal_map = m.normal_map || m.height_map;
    f.point_lights = !scene.lights.points.empty();
    f.directional_lights = !scene.lights.directionals.empty();
  } else if (m.shading != ShadingModel::unlit) {
    f.specular = m.material.specular_model != Specular::none && m.material.specular != vec3(0);
    f.point_lights = !scene.lights.points.empty();
    f.directional_lights = !scene.lights.directionals.empty();
  }
  return f;
}

void draw_scene_materials(detail::RenderJob& job) {
  for (std::size_t i = 0; i < job.objects.size(); ++i) {
    const detail::PreparedObject& o = job.objects[i];
    const Features features = features_of(*job.scene, o.object->material, o.vertex_colors);
    job.variants.push_back(variant_name(features));
    for (std::size_t m = 0; m < o.meshes.size(); ++m) {
      switch (features.model) {  // one translation unit per model (render_variants_*.cpp): they compile in parallel
        case ShadingModel::unlit: detail::draw_variant<ShadingModel::unlit>(job, i, m, features); break;
        case ShadingModel::flat: detail::draw_variant<ShadingModel::flat>(job, i, m, features); break;
        case ShadingModel::gouraud: detail::draw_variant<ShadingModel::gouraud>(job, i, m, features); break;
        case ShadingModel::phong: detail::draw_variant<ShadingModel::phong>(job, i, m, features); break;
        case ShadingModel::normal_mapped: detail::draw_variant<ShadingModel::normal_mapped>(job, i, m, features); break;
        case ShadingModel::pbr: detail::draw_variant<ShadingModel::pbr>(job, i, m, features); break;
      }
    }
  }
}

void draw_debug_view(detail::RenderJob& job, View view) {
  RenderTarget& target = *job.target;
  std::vector<std::uint32_t> overdraw;
  const bool counts = view == View::overdraw || view == View::quads;  // a count per pixel, then a ramp
  if (counts) overdraw.assign(std::size_t(target.width()) * std::size_t(target.height()), 0);
  std::uint32_t id_base = 0;
  for (std::size_t i = 0; i < job.objects.size(); ++i) {
    const detail::PreparedObject& o = job.objects[i];
    job.variants.push_back(std::string("debug:") + view_name(view));
    for (std::size_t m = 0; m < o.meshes.size(); ++m) {
      const ObjectContext c = detail::object_context(job, i, m);
      DebugViewShader shader;
      shader.view = view;
      shader.model = c.model;
      shader.view_projection = c.view_projection;
      shader.normals = c.normals;
      shader.mirror = glm::determinant(mat3(c.model)) < 0 ? -1.0f : 1.0f;
      shader.id_base = id_base;
      shader.lod_texture = c.base_color ? c.base_color : c.normal_map;
      if (o.object->material.shading == ShadingModel::normal_mapped || o.object->material.shading == ShadingModel::pbr)
        shader.normal_map = c.normal_map;
      shader.convention = o.object->material.normal_map_convention;
      shader.overdraw = &overdraw;
      shader.overdraw_width = target.width();
      shader.overdraw_height = target.height();
      DrawOptions d = detail::object_draw_options(job, i);
      if (counts) d.depth_test = false;  // every fragment counts, hidden or not
      if (view == View::wireframe) {  // over the colour pass: the same depths, so less_equal passes
        d.depth_compare = CompareOp::less_equal;
        d.depth_write = false;
      }
      detail::draw_done(job, draw(target, c.mesh, shader, d));
      id_base += std::uint32_t(c.mesh.indices.size() / 3);
    }
  }
  // Post-processing: ramps over what the pass wrote.
  if (counts) {
    std::uint32_t most = 1;
    for (std::uint32_t n : overdraw) most = std::max(most, n);
    for (int y = 0; y < target.height(); ++y)
      for (int x = 0; x < target.width(); ++x) {
        const std::uint32_t n = overdraw[std::size_t(y) * std::size_t(target.width()) + std::size_t(x)];
        target.color(x, y) = n == 0 ? vec4(0, 0, 0, 1) : vec4(heat_ramp(float(n - 1) / float(std::max(most - 1, 1u))), 1);
      }
  }
  if (view == View::depth) {  // near white to far black over the depths present
    float lo = 1, hi = 0;
    for (int y = 0; y < target.height(); ++y)
      for (int x = 0; x < target.width(); ++x)
        if (target.color(x, y).a > 0) lo = std::min(lo, target.color(x, y).r), hi = std::max(hi, target.color(x, y).r);
    const float range = hi > lo ? hi - lo : 1.0f;
    for (int y = 0; y < target.height(); ++y)
      for (int x = 0; x < target.width(); ++x) {
        vec4& c = target.color(x, y);
        const float g = c.a > 0 ? 1.0f - (c.r - lo) / range : 0.0f;
        c = vec4(g, g, g, 1);
      }
  }
  if (view != View::wireframe && view != View::depth && !counts)
    for (int y = 0; y < target.height(); ++y)
      for (int x = 0; x < target.width(); ++x) target.color(x, y).a = 1;  // the background black, opaque
}

}  // namespace

RenderResult render(const Scene& scene, const RenderOptions& options) {
  const std::unique_ptr<detail::RenderJob> job = detail::begin_render(scene, options);
  if (options.view == View::color || options.view == View::wireframe) {
    if (options.view == View::wireframe) job->draws_total *= 2;
    draw_scene_materials(*job);
  }
  if (options.view == View::wireframe) {
    // The overlay is not the scene's shading: the trace keeps the colour pass only.
    std::optional<PixelTrace> trace = std::move(job->trace);
    job->trace.reset();
    draw_debug_view(*job, options.view);
    job->trace = std::move(trace);
  } else if (options.view != View::color) {
    draw_debug_view(*job, options.view);  // traced too: what the debug shader saw at the pixel
  }
  return detail::finish_render(*job);
}

void save_result(const std::filesystem::path& path, const RenderResult& result) {
  if (result.srgb8)
    save_image(path, *result.srgb8);
  else
    save_image(path, result.image);
}

RenderResult render_outputs(const Scene& scene, const RenderOptions& options) {
  std::optional<RenderResult> first;
  for (const SceneOutput& out : scene.outputs) {
    RenderOptions o = options;
    o.view = out.view;
    RenderResult r = render(scene, o);
    save_result(out.path, r);
    if (!first || (out.view == View::color && first->variants.size() && first->variants[0].rfind("debug:", 0) == 0))
      first = std::move(r);
  }
  if (!first) throw Error((scene.source_name.empty() ? std::string("scene") : scene.source_name) + ": no outputs to render");
  return std::move(*first);
}

}  // namespace glass

namespace glass {

PbrMaps pbr_maps(const ObjectContext& c) {
  const MaterialDesc& m = c.object.material;
  PbrMaps maps;
  if (c.base_color) maps.base_color = *c.base_color;
  if (c.metallic_roughness) maps.metallic_roughness = *c.metallic_roughness;
  if (c.occlusion) maps.occlusion = *c.occlusion;
  if (c.emissive) maps.emissive = *c.emissive;
  if (c.normal_map) maps.normal = *c.normal_map;
  if (m.base_color) maps.base_color_uv = m.base_color->transform;
  if (m.metallic_roughness) maps.metallic_roughness_uv = m.metallic_roughness->transform;
  if (m.occlusion) maps.occlusion_uv = m.occlusion->transform;
  if (m.emissive_map) maps.emissive_uv = m.emissive_map->transform;
  if (m.normal_map) maps.normal_uv = m.normal_map->transform;
  if (m.height_map) maps.normal_uv = m.height_map->transform;
  maps.normal_scale = m.normal_scale;
  maps.occlusion_strength = m.occlusion_strength;
  maps.convention = m.normal_map_convention;
  return maps;
}

PbrShader pbr_shader(const ObjectContext& c) {
  const MaterialDesc& m = c.object.material;
  PbrShader s;
  s.model = c.model;
  s.view_projection = c.view_projection;
  s.normals = c.normals;
  s.mirror = glm::determinant(mat3(c.model)) < 0 ? -1.0f : 1.0f;
  s.lights = &c.lights;
  s.material = PbrMaterial{.base_color = m.material.diffuse,
                           .metallic = m.metallic,
                           .roughness = m.roughness,
                           .occlusion = 1.0f,
                           .emissive = m.emissive};
  s.maps = pbr_maps(c);
  s.opacity = m.opacity;
  s.alpha_cutoff = m.alpha_mode == AlphaMode::mask ? m.alpha_cutoff : -1.0f;
  s.two_sided = m.cull == Cull::none;
  s.eye = c.eye;
  return s;
}

}  // namespace glass
