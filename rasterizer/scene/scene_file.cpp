// Scene files: JSON read by JsonReader (json_reader.hpp: nlohmann-json's tree, and where each
// value and key starts), then checked here key by key against the schema in
// examples/scenes/README.md, so every message reads  <file>:<line>:<column>: <key path>: <what>.
#include "scene_file.hpp"

#include "file_materials.hpp"
#include "json_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../error.hpp"
#include "../pipeline/setup.hpp"
#include "../pipeline/tiles.hpp"  // kMaxThreads
#include "settings.hpp"

namespace glass {

namespace {

using json = nlohmann::json;

// A scene file is a page of text; anything this large is a mistake (or an attack), refused
// before it is read into memory.
constexpr std::uintmax_t kMaxSceneBytes = 64u << 20;

// Limits, as RenderTarget (kMaxViewportSize), draw (kMaxThreads), the sampler and the shapes check them.
constexpr int kMaxImageSide = kMaxViewportSize;
constexpr int kMaxShapeDivisions = 65536;
constexpr int kMaxAnisotropy = 16;

// Levenshtein distance, for "did you mean".
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// 'a', 'b' or 'c'
std::string quoted_list(std::initializer_list<std::string_view> names) {
  std::string out;
  std::size_t i = 0;
  for (std::string_view n : names) {
    if (i > 0) out += i + 1 == names.size() ? (names.size() > 2 ? ", or " : " or ") : ", ";
    out += detail::in_quotes(n);
    ++i;
  }
  return out;
}

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "a value";
  }
}

// What a value is, for "got ...": numbers and short strings as written, the rest by type.
std::string describe(const json& j) {
  if (j.is_number() || j.is_boolean()) return j.dump();
  if (j.is_string()) {
    std::string s = j.get<std::string>();
    if (s.size() > 40) return "a string";
    return "the string " + detail::in_quotes(s);
  }
  return type_name(j);
}

class Parser {
 public:
  Parser(const std::string& text, std::string name) : doc_(text, std::move(name)) {}

  Scene parse(const std::filesystem::path& base_dir) const {
    Scene scene;
    scene.source_name = doc_.name();
    scene.base_dir = base_dir;
    read_scene(doc_.root(), scene);
    return scene;
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& what) const { doc_.fail(path, what); }
  [[noreturn]] void fail_key(const std::string& object_path, std::string_view member, const std::string& what) const {
    doc_.fail_key(object_path, member, what);
  }

  // ---- checked reads ----------------------------------------------------------------------

  // Every key of the object at `path` must be one of `allowed`.
  void require_object(const json& j, const std::string& path, std::initializer_list<std::string_view> allowed) const {
    if (!j.is_object()) fail(path, "expected an object, got " + describe(j));
    // nlohmann keeps keys sorted: report the unknown key that comes first in the text.
    std::string key;
    std::size_t first = std::string::npos;
    for (const auto& item : j.items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) continue;
      const std::size_t key_at = doc_.key_offset(path_member(path, item.key()));
      const std::size_t at = key_at == std::string::npos ? 0 : key_at;
      if (first == std::string::npos || at < first) first = at, key = item.key();
    }
    if (first != std::string::npos) {
      std::string what = "unknown key " + detail::in_quotes(key);
      std::string_view best;
      std::size_t best_distance = std::string::npos;
      for (std::string_view a : allowed) {
        const std::size_t d = edit_distance(key, a);
        if (d < best_distance) best_distance = d, best = a;
      }
      if (!best.empty() && best_distance <= std::max<std::size_t>(2, best.size() / 3))
        what += " (did you mean " + detail::in_quotes(best) + "?)";
      else if (allowed.size() > 0)
        what += " (keys here: " + quoted_list(allowed) + ")";
      fail_key(path, key, what);
    }
  }
  void require_key(const json& j, const std::string& path, const char* key) const {
    if (!j.contains(key)) fail(path, "missing required key " + detail::in_quotes(key));
  }

  float read_float(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, std::string("expected a number, got ") + describe(j));
    const double d = j.get<double>();
    if (!std::isfinite(d) || std::abs(d) > double(FLT_MAX))
      fail(path, j.dump() + " is out of range for a float (at most about 3.4e38)");
    return float(d);
  }
  float read_float(const json& j, const std::string& path, double lo, double hi, const char* range) const {
    const float f = read_float(j, path);
    if (!(f >= lo && f <= hi)) fail(path, std::string("must be ") + range + ", got " + j.dump());
    return f;
  }
  float read_positive(const json& j, const std::string& path) const {
    const float f = read_float(j, path);
    if (!(f > 0)) fail(path, "must be greater than 0, got " + j.dump());
    return f;
  }
  int read_int(const json& j, const std::string& path, long long lo, long long hi) const {
    if (!j.is_number_integer()) fail(path, std::string("expected an integer, got ") + describe(j));
    // nlohmann stores a non-negative integer as unsigned, a negative one as signed.
    const bool in_range = j.is_number_unsigned() ? j.get<unsigned long long>() <= static_cast<unsigned long long>(hi) &&
                                                       static_cast<long long>(j.get<unsigned long long>()) >= lo
                                                 : (j.get<long long>() >= lo && j.get<long long>() <= hi);
    if (!in_range) fail(path, "must be " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + j.dump());
    return int(j.get<long long>());
  }
  bool read_bool(const json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, std::string("expected true or false, got ") + describe(j));
    return j.get<bool>();
  }
  std::string read_string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, std::string("expected a string, got ") + describe(j));
    return j.get<std::string>();
  }
  std::string read_file_name(const json& j, const std::string& path) const {
    std::string s = read_string(j, path);
    if (s.empty()) fail(path, "expected a file name, got an empty string");
    return s;
  }
  // Exactly n numbers.
  std::vector<float> read_numbers(const json& j, const std::string& path, std::size_t n, const char* what) const {
    if (!j.is_array() || j.size() != n)
      fail(path, std::string("expected ") + what + ", got " +
                     (j.is_array() ? "an array of " + std::to_string(j.size()) : std::string(describe(j))));
    std::vector<float> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(read_float(j[i], path_index(path, i)));
    return out;
  }
  vec3 read_vec3(const json& j, const std::string& path) const {
    const std::vector<float> v = read_numbers(j, path, 3, "an array of 3 numbers [x, y, z]");
    return {v[0], v[1], v[2]};
  }
  vec3 read_color(const json& j, const std::string& path) const {
    const std::vector<float> v = read_numbers(j, path, 3, "a colour: an array of 3 numbers [r, g, b]");
    for (std::size_t i = 0; i < 3; ++i)
      if (v[i] < 0) fail(path_index(path, i), "a colour is never negative, got " + j[i].dump());
    return {v[0], v[1], v[2]};
  }
  vec4 read_rgba(const json& j, const std::string& path) const {
    if (!j.is_array() || (j.size() != 3 && j.size() != 4))
      fail(path, "expected a colour: [r, g, b] or [r, g, b, a], got " +
                     (j.is_array() ? "an array of " + std::to_string(j.size()) : std::string(describe(j))));
    vec4 c(0, 0, 0, 1);
    for (std::size_t i = 0; i < j.size(); ++i) {
      c[int(i)] = read_float(j[i], path_index(path, i));
      if (c[int(i)] < 0) fail(path_index(path, i), "a colour is never negative, got " + j[i].dump());
    }
    return c;
  }

  template <class Enum, std::size_t N>
  Enum read_enum(const json& j, const std::string& path, const std::pair<const char*, Enum> (&names)[N]) const {
    const std::string s = read_string(j, path);
    std::string list;
    for (const auto& [n, e] : names) {
      if (s == n) return e;
      if (!list.empty()) list += ", ";
      list += n;
    }
    fail(path, "unknown value " + detail::in_quotes(s) + " (one of: " + list + ")");
  }

  // ---- the schema -------------------------------------------------------------------------

  void read_scene(const json& j, Scene& scene) const {
    require_object(j, "", {"description", "camera", "lights", "objects", "render", "outputs"});
    if (j.contains("description")) read_string(j["description"], "description");
    if (j.contains("camera")) scene.camera = read_camera(j["camera"], "camera");
    if (j.contains("lights")) scene.lights = read_lights(j["lights"], "lights");
    if (j.contains("objects")) {
      const json& objects = j["objects"];
      if (!objects.is_array()) fail("objects", "expected an array of objects, got " + describe(objects));
      for (std::size_t i = 0; i < objects.size(); ++i)
        scene.objects.push_back(read_object(objects[i], path_index("objects", i)));
    }
    if (j.contains("render")) scene.settings = read_settings(j["render"], "render");
    if (j.contains("outputs")) {
      const json& outputs = j["outputs"];
      if (!outputs.is_array()) fail("outputs", "expected an array of outputs, got " + describe(outputs));
      for (std::size_t i = 0; i < outputs.size(); ++i) {
        const std::string p = path_index("outputs", i);
        SceneOutput out = read_output(outputs[i], p);
        for (const SceneOutput& before : scene.outputs)
          if (before.path == out.path)
            fail(p, "writes " + detail::in_quotes(out.path.string()) + ", as an earlier output does");
        scene.outputs.push_back(std::move(out));
      }
    }
  }

  Camera read_camera(const json& j, const std::string& path) const {
    require_object(j, path, {"eye", "target", "up", "fov_y", "orthographic", "height", "near", "far"});
    Camera c;
    if (j.contains("orthographic")) c.orthographic = read_bool(j["orthographic"], path_member(path, "orthographic"));
    if (j.contains("eye")) c.eye = read_vec3(j["eye"], path_member(path, "eye"));
    if (j.contains("target")) c.target = read_vec3(j["target"], path_member(path, "target"));
    if (j.contains("up")) c.up = read_vec3(j["up"], path_member(path, "up"));
    if (j.contains("fov_y")) {
      if (c.orthographic)
        fail_key(path, "fov_y", "'fov_y' is for perspective cameras; an orthographic one has 'height'");
      c.fov_y_degrees = read_float(j["fov_y"], path_member(path, "fov_y"));
      if (!(c.fov_y_degrees > 0 && c.fov_y_degrees < 180))
        fail(path_member(path, "fov_y"), "must be between 0 and 180 degrees (exclusive), got " + j["fov_y"].dump());
    }
    if (j.contains("height")) {
      if (!c.orthographic) fail_key(path, "height", "'height' is for orthographic cameras (\"orthographic\": true)");
      c.ortho_height = read_positive(j["height"], path_member(path, "height"));
    }
    if (j.contains("near")) c.near = read_float(j["near"], path_member(path, "near"));
    if (j.contains("far")) c.far = read_float(j["far"], path_member(path, "far"));
    if (!c.orthographic && !(c.near > 0))
      fail(j.contains("near") ? path_member(path, "near") : path,
           "a perspective camera needs near > 0, got " + std::to_string(c.near));
    if (!(c.far > c.near))
      fail(j.contains("far") ? path_member(path, "far") : path_member(path, "near"),
           "needs far > near, got near " + std::to_string(c.near) + " and far " + std::to_string(c.far));
    if (!camera_looks_somewhere(c))
      fail(j.contains("target") ? path_member(path, "target") : path, "the eye and the target are the same point");
    if (!camera_up_is_usable(c))
      fail(j.contains("up") ? path_member(path, "up") : path,
           "'up' must not be zero or parallel to the view direction (target − eye)");
    return c;
  }

  Lights read_lights(const json& j, const std::string& path) const {
    require_object(j, path, {"ambient", "points", "directionals"});
    Lights lights;
    if (j.contains("ambient")) lights.ambient = read_color(j["ambient"], path_member(path, "ambient"));
    if (j.contains("points")) {
      const std::string p = path_member(path, "points");
      const json& points = j["points"];
      if (!points.is_array()) fail(p, "expected an array of point lights, got " + describe(points));
      for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string lp = path_index(p, i);
        const json& l = points[i];
        require_object(l, lp, {"position", "color", "attenuation"});
        PointLight light;
        if (l.contains("position")) light.position = read_vec3(l["position"], path_member(lp, "position"));
        if (l.contains("color")) light.color = read_color(l["color"], path_member(lp, "color"));
        if (l.contains("attenuation")) {
          const std::string ap = path_member(lp, "attenuation");
          const std::vector<float> a =
              read_numbers(l["attenuation"], ap, 3, "an array of 3 numbers [constant, linear, quadratic]");
          for (std::size_t k = 0; k < 3; ++k)
            if (a[k] < 0)
              fail(path_index(ap, k), "attenuation coefficients are never negative, got " + l["attenuation"][k].dump());
          if (!(a[0] + a[1] + a[2] > 0)) fail(ap, "at least one coefficient must be greater than 0");
          light.constant = a[0], light.linear = a[1], light.quadratic = a[2];
        }
        lights.points.push_back(light);
      }
    }
    if (j.contains("directionals")) {
      const std::string p = path_member(path, "directionals");
      const json& dirs = j["directionals"];
      if (!dirs.is_array()) fail(p, "expected an array of directional lights, got " + describe(dirs));
      for (std::size_t i = 0; i < dirs.size(); ++i) {
        const std::string lp = path_index(p, i);
        const json& l = dirs[i];
        require_object(l, lp, {"direction", "color"});
        DirectionalLight light;
        if (l.contains("direction")) {
          light.direction = read_vec3(l["direction"], path_member(lp, "direction"));
          if (light.direction == vec3(0)) fail(path_member(lp, "direction"), "a direction must not be [0, 0, 0]");
        }
        if (l.contains("color")) light.color = read_color(l["color"], path_member(lp, "color"));
        lights.directionals.push_back(light);
      }
    }
    return lights;
  }

  SceneObject read_object(const json& j, const std::string& path) const {
    require_object(j, path, {"name", "mesh", "transform", "material"});
    require_key(j, path, "mesh");
    SceneObject o;
    if (j.contains("name")) o.name = read_string(j["name"], path_member(path, "name"));
    o.mesh = read_mesh(j["mesh"], path_member(path, "mesh"));
    if (j.contains("transform")) o.transform = read_transform(j["transform"], path_member(path, "transform"));
    // A mesh file's own materials: with no material, "material": "from_file", or an object with
    // "from_file": true whose other keys override the file's.
    const bool mesh_file = std::holds_alternative<MeshFile>(o.mesh);
    const std::string mp = path_member(path, "material");
    if (!j.contains("material")) {
      o.file_materials = mesh_file;
    } else if (j["material"].is_string()) {
      if (j["material"].get<std::string>() != "from_file")
        fail(mp, "expected a material object or \"from_file\", got " + describe(j["material"]));
      if (!mesh_file) fail(mp, "\"from_file\" needs a mesh file: the mesh is a shape");
      o.file_materials = true;
    } else {
      const json& m = j["material"];
      const bool from_file = m.is_object() && m.contains("from_file") &&
                             read_bool(m["from_file"], path_member(mp, "from_file"));
      if (from_file && !mesh_file) fail(path_member(mp, "from_file"), "needs a mesh file: the mesh is a shape");
      o.material = read_material(m, mp, from_file);
      if (from_file) {
        o.file_materials = true;
        for (const char* key : material_keys())
          if (m.contains(key)) o.material_overrides.push_back(key);
      }
    }
    return o;
  }

  MeshSource read_mesh(const json& j, const std::string& path) const {
    static constexpr const char* kShapes = "'cube', 'quad', 'sphere', 'plane' or 'torus'";
    if (j.is_string()) {  // "mesh": "sphere" is the shape with its defaults
      const std::string s = j.get<std::string>();
      if (s == "cube") return ShapeCube{};
      if (s == "quad") return ShapeQuad{};
      if (s == "sphere") return ShapeSphere{};
      if (s == "plane") return ShapePlane{};
      if (s == "torus") return ShapeTorus{};
      fail(path, "unknown shape " + detail::in_quotes(s) + " (" + kShapes + "; a mesh file is {\"file\": \"...\"})");
    }
    if (!j.is_object())
      fail(path, "expected a shape name or an object {\"shape\": ...} or {\"file\": ...}, got " + describe(j));
    if (j.contains("file")) {
      if (j.contains("shape")) fail_key(path, "shape", "give 'shape' or 'file', not both");
      require_object(j, path, {"file"});
      const std::string p = path_member(path, "file");
      const std::string file = read_file_name(j["file"], p);
      if (!is_mesh_file(file))
        fail(p, "a mesh file is .obj, .gltf or .glb, got " + detail::in_quotes(file));
      return MeshFile{file};
    }
    if (!j.contains("shape")) fail(path, "missing required key 'shape' (" + std::string(kShapes) + ") or 'file'");
    const std::string sp = path_member(path, "shape");
    const std::string shape = read_string(j["shape"], sp);
    const auto divisions = [&](const char* key, int lo, int fallback) {
      return j.contains(key) ? read_int(j[key], path_member(path, key), lo, kMaxShapeDivisions) : fallback;
    };
    const auto size = [&](const char* key, float fallback) {
      return j.contains(key) ? read_positive(j[key], path_member(path, key)) : fallback;
    };
    if (shape == "cube") {
      require_object(j, path, {"shape", "half_extent"});
      return ShapeCube{.half_extent = size("half_extent", 1.0f)};
    }
    if (shape == "quad") {
      require_object(j, path, {"shape"});
      return ShapeQuad{};
    }
    if (shape == "sphere") {
      require_object(j, path, {"shape", "segments", "rings", "radius"});
      return ShapeSphere{
          .segments = divisions("segments", 3, 32), .rings = divisions("rings", 2, 16), .radius = size("radius", 1.0f)};
    }
    if (shape == "plane") {
      require_object(j, path, {"shape", "nx", "nz", "half_extent"});
      return ShapePlane{
          .nx = divisions("nx", 1, 1), .nz = divisions("nz", 1, 1), .half_extent = size("half_extent", 1.0f)};
    }
    if (shape == "torus") {
      require_object(j, path, {"shape", "major", "minor", "segments", "sides"});
      return ShapeTorus{.major = size("major", 1.0f),
                        .minor = size("minor", 0.35f),
                        .segments = divisions("segments", 3, 48),
                        .sides = divisions("sides", 3, 24)};
    }
    fail(sp, "unknown shape " + detail::in_quotes(shape) + " (" + kShapes + ")");
  }

  Transform read_transform(const json& j, const std::string& path) const {
    require_object(j, path, {"translate", "rotate", "scale", "matrix"});
    Transform t;
    if (j.contains("matrix")) {
      for (const char* other : {"translate", "rotate", "scale"})
        if (j.contains(other)) fail_key(path, other, "give either 'matrix' or translate/rotate/scale, not both");
      const std::string p = path_member(path, "matrix");
      const std::vector<float> m = read_numbers(j["matrix"], p, 16, "16 numbers (a 4x4 matrix, column by column)");
      mat4 matrix;
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) matrix[c][r] = m[std::size_t(c * 4 + r)];
      // Normals transform by the inverse transpose (normal_matrix): a singular matrix has none.
      if (!(std::abs(glm::determinant(mat3(matrix))) > 0))
        fail(p, "the upper-left 3x3 is singular (determinant 0): normals cannot be transformed");
      t.matrix = matrix;
      return t;
    }
    if (j.contains("translate")) t.translate = read_vec3(j["translate"], path_member(path, "translate"));
    if (j.contains("rotate")) t.rotate_degrees = read_vec3(j["rotate"], path_member(path, "rotate"));
    if (j.contains("scale")) {
      const std::string p = path_member(path, "scale");
      const json& s = j["scale"];
      if (s.is_number()) {
        t.scale = vec3(read_float(s, p));
      } else if (s.is_array()) {
        t.scale = read_vec3(s, p);
      } else {
        fail(p, "expected a number or an array of 3 numbers [x, y, z], got " + describe(s));
      }
      if (t.scale.x == 0 || t.scale.y == 0 || t.scale.z == 0)
        fail(p, "a scale of 0 flattens the object and leaves its normals undefined");
    }
    return t;
  }

  static constexpr std::pair<const char*, ShadingModel> kShadingModels[] = {
      {"unlit", ShadingModel::unlit},
      {"flat", ShadingModel::flat},
      {"gouraud", ShadingModel::gouraud},
      {"phong", ShadingModel::phong},
      {"normal_mapped", ShadingModel::normal_mapped},
      {"pbr", ShadingModel::pbr},
  };
  static constexpr std::pair<const char*, AlphaMode> kAlphaModes[] = {
      {"opaque", AlphaMode::opaque}, {"mask", AlphaMode::mask}, {"blend", AlphaMode::blend}};
  static constexpr std::pair<const char*, Specular> kSpeculars[] = {
      {"none", Specular::none}, {"phong", Specular::phong}, {"blinn_phong", Specular::blinn_phong}};
  static constexpr std::pair<const char*, NormalMapConvention> kConventions[] = {
      {"opengl", NormalMapConvention::opengl}, {"directx", NormalMapConvention::directx}};
  static constexpr std::pair<const char*, TangentMethod> kTangentMethods[] = {
      {"lecture", TangentMethod::lecture}, {"mikktspace", TangentMethod::mikktspace}};
  static constexpr std::pair<const char*, Cull> kCulls[] = {
      {"none", Cull::none}, {"back", Cull::back}, {"front", Cull::front}};
  static constexpr std::pair<const char*, Filter> kFilters[] = {{"nearest", Filter::nearest},
                                                                {"linear", Filter::linear}};
  static constexpr std::pair<const char*, MipFilter> kMipFilters[] = {
      {"none", MipFilter::none}, {"nearest", MipFilter::nearest}, {"linear", MipFilter::linear}};
  static constexpr std::pair<const char*, Wrap> kWraps[] = {{"repeat", Wrap::repeat},
                                                            {"mirrored_repeat", Wrap::mirrored_repeat},
                                                            {"clamp_to_edge", Wrap::clamp_to_edge},
                                                            {"clamp_to_border", Wrap::clamp_to_border}};
  static constexpr std::pair<const char*, ColorFormat> kColorFormats[] = {{"rgba32f", ColorFormat::rgba32f},
                                                                         {"srgb8_alpha8", ColorFormat::srgb8_alpha8}};
  static constexpr std::pair<const char*, View> kViews[] = {{"color", View::color},
                                                            {"depth", View::depth},
                                                            {"normals", View::normals},
                                                            {"tangents", View::tangents},
                                                            {"bitangents", View::bitangents},
                                                            {"handedness", View::handedness},
                                                            {"uvs", View::uvs},
                                                            {"mip_level", View::mip_level},
                                                            {"overdraw", View::overdraw}, {"quads", View::quads},
                                                            {"triangle_ids", View::triangle_ids},
                                                            {"wireframe", View::wireframe}};

  // `from_file`: the keys override a mesh file's materials, so the checks of a whole material wait
  // for render(), which applies them to the file's.
  MaterialDesc read_material(const json& j, const std::string& path, bool from_file = false) const {
    require_object(j, path,
                   {"from_file", "shading", "diffuse", "specular", "shininess", "specular_model", "base_color",
                    "normal_map", "normal_map_convention", "height_map", "height_strength", "tangents", "cull",
                    "metallic", "roughness", "metallic_roughness", "occlusion", "occlusion_strength", "emissive",
                    "emissive_map", "normal_scale", "opacity", "alpha_mode", "alpha_cutoff"});
    MaterialDesc m;
    const auto member = [&](const char* key) { return path_member(path, key); };
    const auto unit = [&](const char* key) { return read_float(j[key], member(key), 0, 1, "0 to 1"); };
    if (j.contains("shading")) m.shading = read_enum(j["shading"], member("shading"), kShadingModels);
    if (j.contains("diffuse")) m.material.diffuse = read_color(j["diffuse"], member("diffuse"));
    if (j.contains("specular")) m.material.specular = read_color(j["specular"], member("specular"));
    if (j.contains("shininess"))
      m.material.shininess = read_float(j["shininess"], member("shininess"), 0, 1e6, "0 to 1e6");
    if (j.contains("specular_model"))
      m.material.specular_model = read_enum(j["specular_model"], member("specular_model"), kSpeculars);
    if (j.contains("base_color")) m.base_color = read_texture(j["base_color"], member("base_color"));
    if (j.contains("normal_map")) m.normal_map = read_texture(j["normal_map"], member("normal_map"));
    if (j.contains("height_map")) m.height_map = read_texture(j["height_map"], member("height_map"));
    if (j.contains("normal_map_convention"))
      m.normal_map_convention = read_enum(j["normal_map_convention"], member("normal_map_convention"), kConventions);
    if (j.contains("height_strength")) m.height_strength = read_float(j["height_strength"], member("height_strength"));
    if (j.contains("tangents")) m.tangents = read_enum(j["tangents"], member("tangents"), kTangentMethods);
    if (j.contains("cull")) m.cull = read_enum(j["cull"], member("cull"), kCulls);
    if (j.contains("metallic")) m.metallic = unit("metallic");
    if (j.contains("roughness")) m.roughness = unit("roughness");
    if (j.contains("metallic_roughness"))
      m.metallic_roughness = read_texture(j["metallic_roughness"], member("metallic_roughness"));
    if (j.contains("occlusion")) m.occlusion = read_texture(j["occlusion"], member("occlusion"));
    if (j.contains("occlusion_strength")) m.occlusion_strength = unit("occlusion_strength");
    if (j.contains("emissive")) m.emissive = read_color(j["emissive"], member("emissive"));
    if (j.contains("emissive_map")) m.emissive_map = read_texture(j["emissive_map"], member("emissive_map"));
    if (j.contains("normal_scale")) m.normal_scale = read_float(j["normal_scale"], member("normal_scale"), -1e6, 1e6, "-1e6 to 1e6");
    if (j.contains("opacity")) m.opacity = unit("opacity");
    if (j.contains("alpha_mode")) m.alpha_mode = read_enum(j["alpha_mode"], member("alpha_mode"), kAlphaModes);
    if (j.contains("alpha_cutoff")) m.alpha_cutoff = unit("alpha_cutoff");
    if (from_file) return m;

    // A map only the normal-mapping shaders read is a mistake anywhere else, and normal_mapped
    // needs a map; pbr's own keys need pbr.
    const bool pbr = m.shading == ShadingModel::pbr;
    const std::string shading = std::string("shading is ") + detail::in_quotes(shading_model_name(m.shading));
    for (const char* key : {"normal_map", "height_map"})
      if (j.contains(key) && m.shading != ShadingModel::normal_mapped && !pbr)
        fail_key(path, key, detail::in_quotes(key) + " needs \"shading\": \"normal_mapped\" or \"pbr\" (" + shading + ")");
    for (const char* key : {"metallic", "roughness", "metallic_roughness", "occlusion", "occlusion_strength", "emissive",
                            "emissive_map", "normal_scale", "opacity", "alpha_mode", "alpha_cutoff"})
      if (j.contains(key) && !pbr) fail_key(path, key, detail::in_quotes(key) + " needs \"shading\": \"pbr\" (" + shading + ")");
    for (const char* key : {"specular", "shininess", "specular_model"})
      if (j.contains(key) && pbr)
        fail_key(path, key, detail::in_quotes(key) + " is Blinn-Phong's; pbr's highlight comes from 'metallic' and 'roughness'");
    if (m.shading == ShadingModel::normal_mapped && !m.normal_map && !m.height_map)
      fail(member("shading"), "'normal_mapped' needs a 'normal_map' or a 'height_map'");
    if (m.normal_map && m.height_map) fail_key(path, "height_map", "give a 'normal_map' or a 'height_map', not both");
    if (j.contains("normal_map_convention") && !m.normal_map)
      fail_key(path, "normal_map_convention", "'normal_map_convention' applies to a 'normal_map', and there is none");
    if (j.contains("height_strength") && !m.height_map)
      fail_key(path, "height_strength", "'height_strength' applies to a 'height_map', and there is none");
    if (j.contains("alpha_cutoff") && m.alpha_mode != AlphaMode::mask)
      fail_key(path, "alpha_cutoff", "'alpha_cutoff' applies to \"alpha_mode\": \"mask\"");
    return m;
  }

  TextureSlot read_texture(const json& j, const std::string& path) const {
    TextureSlot slot;
    if (j.is_string()) {
      slot.path = read_file_name(j, path);
      return slot;
    }
    if (!j.is_object()) fail(path, "expected a file name or {\"file\": ..., \"sampler\": {...}}, got " + describe(j));
    require_object(j, path, {"file", "sampler"});
    require_key(j, path, "file");
    slot.path = read_file_name(j["file"], path_member(path, "file"));
    if (j.contains("sampler")) slot.sampler = read_sampler(j["sampler"], path_member(path, "sampler"));
    return slot;
  }

  SamplerState read_sampler(const json& j, const std::string& path) const {
    require_object(j, path,
                   {"filter", "mag", "min", "mip", "wrap", "anisotropy", "lod_bias", "min_lod", "max_lod", "border"});
    SamplerState s;
    const auto member = [&](const char* key) { return path_member(path, key); };
    if (j.contains("filter")) {  // a preset, which mag, min and mip then refine
      const std::string p = member("filter");
      const std::string f = read_string(j["filter"], p);
      if (f == "nearest") {
        s.mag_filter = s.min_filter = Filter::nearest, s.mip_filter = MipFilter::none;
      } else if (f == "bilinear") {
        s.mag_filter = s.min_filter = Filter::linear, s.mip_filter = MipFilter::none;
      } else if (f == "trilinear") {
        s.mag_filter = s.min_filter = Filter::linear, s.mip_filter = MipFilter::linear;
      } else {
        fail(p, "unknown filter " + detail::in_quotes(f) + " (one of: nearest, bilinear, trilinear)");
      }
    }
    if (j.contains("mag")) s.mag_filter = read_enum(j["mag"], member("mag"), kFilters);
    if (j.contains("min")) s.min_filter = read_enum(j["min"], member("min"), kFilters);
    if (j.contains("mip")) s.mip_filter = read_enum(j["mip"], member("mip"), kMipFilters);
    if (j.contains("wrap")) {
      const std::string p = member("wrap");
      const json& w = j["wrap"];
      if (w.is_string()) {
        s.wrap_u = s.wrap_v = read_enum(w, p, kWraps);
      } else if (w.is_array() && w.size() == 2) {
        s.wrap_u = read_enum(w[0], path_index(p, 0), kWraps);
        s.wrap_v = read_enum(w[1], path_index(p, 1), kWraps);
      } else {
        fail(p, "expected a wrap mode or two [u, v], got " +
                    (w.is_array() ? "an array of " + std::to_string(w.size()) : std::string(describe(w))));
      }
    }
    if (j.contains("anisotropy")) s.max_anisotropy = read_int(j["anisotropy"], member("anisotropy"), 1, kMaxAnisotropy);
    if (j.contains("lod_bias"))
      s.lod_bias = read_float(j["lod_bias"], member("lod_bias"), -1000, 1000, "-1000 to 1000");
    if (j.contains("min_lod")) s.min_lod = read_float(j["min_lod"], member("min_lod"), -1000, 1000, "-1000 to 1000");
    if (j.contains("max_lod")) s.max_lod = read_float(j["max_lod"], member("max_lod"), -1000, 1000, "-1000 to 1000");
    if (!(s.min_lod <= s.max_lod))
      fail(j.contains("max_lod") ? member("max_lod") : member("min_lod"), "needs min_lod <= max_lod");
    if (j.contains("border")) s.border_color = read_rgba(j["border"], member("border"));
    return s;
  }

  RenderSettings read_settings(const json& j, const std::string& path) const {
    require_object(j, path, {"width", "height", "samples", "threads", "background", "depth_test", "color_format"});
    RenderSettings s;
    const auto member = [&](const char* key) { return path_member(path, key); };
    if (j.contains("width")) s.width = read_int(j["width"], member("width"), 1, kMaxImageSide);
    if (j.contains("height")) s.height = read_int(j["height"], member("height"), 1, kMaxImageSide);
    if (j.contains("samples")) {
      const json& v = j["samples"];
      const bool ok = v.is_number_integer() && (v == 1 || v == 4 || v == 16 || v == 64);
      if (!ok) fail(member("samples"), "must be 1, 4, 16 or 64 (samples per pixel), got " + describe(v));
      s.samples = v.get<int>();
    }
    if (j.contains("threads")) s.threads = read_int(j["threads"], member("threads"), 0, kMaxThreads);
    if (j.contains("background")) s.background = read_rgba(j["background"], member("background"));
    if (j.contains("depth_test")) s.depth_test = read_bool(j["depth_test"], member("depth_test"));
    if (j.contains("color_format")) s.color_format = read_enum(j["color_format"], member("color_format"), kColorFormats);
    return s;
  }

  SceneOutput read_output(const json& j, const std::string& path) const {
    SceneOutput out;
    std::string file_path = path;
    if (j.is_string()) {
      out.path = read_file_name(j, path);
    } else {
      require_object(j, path, {"file", "view"});
      require_key(j, path, "file");
      file_path = path_member(path, "file");
      out.path = read_file_name(j["file"], file_path);
      if (j.contains("view")) out.view = read_enum(j["view"], path_member(path, "view"), kViews);
    }
    // save_image's formats, checked now rather than after a long render.
    const std::string ext = lowercase_extension(out.path);
    static constexpr std::string_view kFormats[] = {".png", ".jpg", ".jpeg", ".tga", ".bmp", ".exr", ".tif", ".tiff"};
    if (std::find(std::begin(kFormats), std::end(kFormats), ext) == std::end(kFormats))
      fail(file_path, "an image file is .png, .jpg, .jpeg, .tga, .bmp, .exr, .tif or .tiff, got " +
                          detail::in_quotes(out.path.string()));
    return out;
  }

  JsonReader doc_;
};

[[noreturn]] void too_large(const std::string& name, std::uintmax_t size) {
  throw Error(name + ": the scene file is " + std::to_string(size) + " bytes; at most " +
              std::to_string(kMaxSceneBytes) + " (64 MiB) are read");
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& name, const std::filesystem::path& base_dir) {
  if (text.size() > kMaxSceneBytes) too_large(name, text.size());
  return Parser(text, name).parse(base_dir);
}

Scene load_scene(const std::filesystem::path& path, const ModelSceneOptions& options) {
  const std::string name = path.string();
  if (is_mesh_file(path)) return model_scene(path, options);
  if (options.camera)
    throw Error(name + ": a camera number picks a glTF file's own camera; this is a scene file (its camera is its "
                "\"camera\" key)");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(name + ": is a folder, not a scene file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(name + ": cannot read the scene file: " + ec.message());
  if (size > kMaxSceneBytes) too_large(name, size);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(name + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(name + ": cannot read the scene file");
  return parse_scene(text.str(), name, path.parent_path());
}

}  // namespace glass
