#include "scene.hpp"

#include <array>
#include <utility>

#include "../error.hpp"

namespace glass {

namespace {
constexpr std::array<std::pair<View, const char*>, 11> kViews{{
    {View::color, "color"},
    {View::depth, "depth"},
    {View::normals, "normals"},
    {View::tangents, "tangents"},
    {View::bitangents, "bitangents"},
    {View::handedness, "handedness"},
    {View::uvs, "uvs"},
    {View::mip_level, "mip_level"},
    {View::overdraw, "overdraw"},
    {View::triangle_ids, "triangle_ids"},
    {View::wireframe, "wireframe"},
}};
}  // namespace

const char* view_name(View view) {
  for (const auto& [v, name] : kViews)
    if (v == view) return name;
  return "?";
}

View parse_view(const std::string& name) {
  std::string names;
  for (const auto& [v, n] : kViews) {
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
  }
  return "?";
}

}  // namespace glass
