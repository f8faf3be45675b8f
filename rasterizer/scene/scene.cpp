#include "scene.hpp"

#include <array>
#include <utility>

#include "../error.hpp"

namespace glass {

namespace {
struct ViewInfo {
  View view;
  const char* name;
  const char* description;  // one line, for `glass views`
};
constexpr std::array<ViewInfo, 12> kViews{{
    {View::color, "color", "the scene as lit"},
    {View::depth, "depth", "window depth, near white to far black"},
    {View::normals, "normals", "world-space shading normal, n*0.5 + 0.5"},
    {View::tangents, "tangents", "world-space tangent, t*0.5 + 0.5 (black without tangents)"},
    {View::bitangents, "bitangents", "world-space bitangent, b*0.5 + 0.5"},
    {View::handedness, "handedness", "tangent w: +1 green, -1 red, no tangent black"},
    {View::uvs, "uvs", "texture coordinates (u, v, 0), wrapped into [0, 1)"},
    {View::mip_level, "mip_level", "the texture's level of detail, a colour per level"},
    {View::overdraw, "overdraw", "fragments per pixel before the depth test, a heat ramp"},
    {View::triangle_ids, "triangle_ids", "a colour per triangle"},
    {View::wireframe, "wireframe", "the colour image with the triangle edges drawn over it"},
    {View::quads, "quads", "2x2-quad lanes shaded per pixel (covered and helpers) before the depth test, a heat ramp"},
}};
}  // namespace

const char* view_name(View view) {
  for (const auto& [v, name, description] : kViews)
    if (v == view) return name;
  return "?";
}

const char* view_description(View view) {
  for (const auto& [v, name, description] : kViews)
    if (v == view) return description;
  return "?";
}

View parse_view(const std::string& name) {
  std::string names;
  for (const auto& [v, n, description] : kViews) {
    if (name == n) return v;
    names += names.empty() ? "" : ", ";
    names += n;
  }
  std::string message = "unknown view ";
  message += detail::in_quotes(name);
  message += " (views: " + names + ")";
  throw Error(message);
}

const char* shading_model_name(ShadingModel model) {
  switch (model) {
    case ShadingModel::unlit: return "unlit";
    case ShadingModel::flat: return "flat";
    case ShadingModel::gouraud: return "gouraud";
    case ShadingModel::phong: return "phong";
    case ShadingModel::normal_mapped: return "normal_mapped";
    case ShadingModel::pbr: return "pbr";
  }
  return "?";
}

}  // namespace glass
