// What `glass render` and `glass view` change in a loaded scene: the shading model and the texture
// filter of every object, so the viewer's keys and the command line's options are one rule, and
// a screenshot's printed `glass render` command gives its bits.
#pragma once

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <error.hpp>
#include <scene/scene.hpp>

namespace glass_cli {

inline constexpr std::array<glass::ShadingModel, 6> kShadingModels{
    glass::ShadingModel::unlit, glass::ShadingModel::flat,          glass::ShadingModel::gouraud,
    glass::ShadingModel::phong, glass::ShadingModel::normal_mapped, glass::ShadingModel::pbr};
inline constexpr std::array<std::string_view, 4> kFilters{"nearest", "bilinear", "trilinear", "anisotropic"};
// RenderOptions::rasterizer by name, in the order glass view's key cycles them.
inline constexpr std::array<std::pair<std::string_view, glass::Rasterizer>, 2> kRasterizers{
    {{"halfspace", glass::Rasterizer::halfspace}, {"scanline", glass::Rasterizer::scanline}}};

inline std::optional<glass::Rasterizer> parse_rasterizer(std::string_view name) {
  for (const auto& [n, r] : kRasterizers)
    if (name == n) return r;
  return std::nullopt;
}

inline std::string_view rasterizer_name(glass::Rasterizer r) {
  for (const auto& [n, value] : kRasterizers)
    if (value == r) return n;
  return "?";
}

// The first point light moved to `position` (glass view's right drag, glass render's --light).
inline void move_first_light(glass::Scene& scene, const glass::vec3& position) {
  if (scene.lights.points.empty())
    throw glass::Error((scene.source_name.empty() ? std::string("the scene") : scene.source_name) +
                       " has no point light to move");
  scene.lights.points.front().position = position;
}

inline std::optional<glass::ShadingModel> parse_shading(std::string_view name) {
  for (const glass::ShadingModel m : kShadingModels)
    if (name == glass::shading_model_name(m)) return m;
  return std::nullopt;
}

// Every object drawn with `model`. normal_mapped applies to the objects with a normal or height
// map, which keep it; the others are drawn with phong. pbr keeps the maps. Any other model drops an
// object's maps (a map needs normal_mapped or pbr shading). An object drawn with its mesh file's
// materials gets the model as an override of "shading" (file_materials.hpp drops what it cannot use).
inline void override_shading(glass::Scene& scene, const glass::Scene& loaded, glass::ShadingModel model) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    glass::SceneObject& object = scene.objects[i];
    glass::MaterialDesc& m = object.material;
    const glass::MaterialDesc& original = loaded.objects[i].material;
    if (object.file_materials) {
      object.material_overrides = loaded.objects[i].material_overrides;
      if (std::find(object.material_overrides.begin(), object.material_overrides.end(), "shading") ==
          object.material_overrides.end())
        object.material_overrides.push_back("shading");
      m.shading = model;
      continue;
    }
    const bool has_map = original.normal_map || original.height_map;
    m.normal_map = original.normal_map, m.height_map = original.height_map;
    // pbr's own textures (a prepared glTF material's) only under pbr.
    m.metallic_roughness = original.metallic_roughness, m.occlusion = original.occlusion;
    m.emissive_map = original.emissive_map;
    if (model != glass::ShadingModel::pbr) m.metallic_roughness.reset(), m.occlusion.reset(), m.emissive_map.reset();
    if (model == glass::ShadingModel::pbr) {
      m.shading = model;
    } else if (model == glass::ShadingModel::normal_mapped && has_map) {
      m.shading = model;
    } else {
      m.shading = model == glass::ShadingModel::normal_mapped ? glass::ShadingModel::phong : model;
      m.normal_map.reset(), m.height_map.reset();
    }
  }
}

// Every texture's sampler set to a filter preset: nearest, bilinear, trilinear (as scene files
// spell them), or anisotropic (trilinear with 16x anisotropy). Wrap modes and lod settings stay.
inline void override_filter(glass::Scene& scene, std::string_view filter) {
  const auto set = [&](glass::SamplerState& s) {
    using glass::Filter, glass::MipFilter;
    if (filter == "nearest") {
      s.mag_filter = s.min_filter = Filter::nearest, s.mip_filter = MipFilter::none, s.max_anisotropy = 1;
    } else if (filter == "bilinear") {
      s.mag_filter = s.min_filter = Filter::linear, s.mip_filter = MipFilter::none, s.max_anisotropy = 1;
    } else if (filter == "trilinear" || filter == "anisotropic") {
      s.mag_filter = s.min_filter = Filter::linear, s.mip_filter = MipFilter::linear;
      s.max_anisotropy = filter == "anisotropic" ? 16 : 1;
    } else {
      throw glass::Error("unknown filter '" + std::string(filter) + "' (nearest, bilinear, trilinear, anisotropic)");
    }
  };
  for (glass::SceneObject& o : scene.objects)
    for (auto* slot : {&o.material.base_color, &o.material.normal_map, &o.material.height_map})
      if (*slot) set((*slot)->sampler);
}

}  // namespace glass_cli
