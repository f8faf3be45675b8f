#include "obj.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include "../error.hpp"

namespace glass {

namespace {

using Path = std::filesystem::path;
using glm::dvec3;

using detail::in_quotes;

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) {
      if (line[start] == '#') break;  // a trailing comment
      tokens.push_back(line.substr(start, i - start));
    }
  }
  return tokens;
}

// The checks tinyobjloader does not make (it warns about an out-of-range index only once, with
// the last line's number, reads "nan" or "1.x" as some number, and drops short faces), made
// line by line before it parses, so an error can say `file:line`.
struct Scan {
  int positions = 0, uvs = 0, normals = 0;
  long long triangles = 0;  // what the faces triangulate to, Σ (corners − 2)
  std::map<std::string, Path> material_dir;  // material name → directory of its MTL file
  std::vector<std::string> warnings;
};

class Scanner {
 public:
  explicit Scanner(const Path& path) : path_(path) {}

  Scan run() {
    // A folder opens as a stream on Linux (and then reads as empty): say what it is.
    if (std::filesystem::is_directory(path_))
      throw Error("load_obj: " + in_quotes(path_.string()) + " is a folder, not an OBJ file");
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw Error("load_obj: cannot open OBJ file '" + path_.string() + "'");
    std::vector<std::pair<int, std::string>> usemtl;  // checked once every mtllib is read
    std::string line;
    while (std::getline(in, line)) {
      ++line_;
      const std::vector<std::string_view> t = split(line);
      if (t.empty()) continue;
      const std::string_view key = t[0];
      if (key == "v") {
        fail_unless(t.size() == 4 || t.size() == 5 || t.size() == 7,
                    "a position needs x y z (and optionally w, or r g b)");
        numbers(t);
        ++scan_.positions;
      } else if (key == "vt") {
        fail_unless(t.size() >= 2 && t.size() <= 4, "a texture coordinate needs u (v (w))");
        numbers(t);
        ++scan_.uvs;
      } else if (key == "vn") {
        fail_unless(t.size() == 4, "a normal needs x y z");
        const std::vector<double> n = numbers(t);
        // Zero as tinyobjloader stores it, in float: 1e-50 is not zero in double but is in float.
        // Real files have them (assimp's spider.obj): its corners get the computed normal.
        if (float(n[0]) == 0 && float(n[1]) == 0 && float(n[2]) == 0)
          scan_.warnings.push_back(where() + ": a normal of zero length; the corners that use it get the computed normal");
        ++scan_.normals;
      } else if (key == "f") {
        fail_unless(t.size() >= 4, "a face needs at least three corners");
        for (std::size_t i = 1; i < t.size(); ++i) corner(t[i]);
        scan_.triangles += static_cast<long long>(t.size()) - 3;
      } else if (key == "mtllib") {
        fail_unless(t.size() >= 2, "mtllib names no file");
        mtllib(t);
      } else if (key == "usemtl") {
        fail_unless(t.size() >= 2, "usemtl names no material");
        usemtl.emplace_back(line_, std::string(t[1]));
      } else if (key == "l" || key == "p") {
        scan_.warnings.push_back(where() + ": " + in_quotes(key) + " (lines and points) skipped");
      }
    }
    for (const auto& [line_no, name] : usemtl)
      if (!scan_.material_dir.count(name))
        throw Error(path_.string() + ":" + std::to_string(line_no) + ": usemtl '" + name +
                    "' names a material no mtllib file defines");
    if (scan_.triangles == 0) throw Error(path_.string() + ": no faces (an OBJ file with nothing to draw)");
    return std::move(scan_);
  }

 private:
  std::string where() const { return path_.string() + ":" + std::to_string(line_); }

  void fail_unless(bool ok, const std::string& what) const {
    if (!ok) throw Error(where() + ": " + what);
  }

  std::vector<double> numbers(const std::vector<std::string_view>& t) const {
    std::vector<double> out;
    for (std::size_t i = 1; i < t.size(); ++i) {
      double x = 0;
      const std::string_view s = t[i].starts_with('+') ? t[i].substr(1) : t[i];
#if defined(__cpp_lib_to_chars)
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
      const bool parsed = ec == std::errc() && end == s.data() + s.size();
#else  // libc++ 14 has no floating-point std::from_chars: strtod, in the "C" locale Glass runs in
      const std::string copy(s);
      char* end = nullptr;
      x = std::strtod(copy.c_str(), &end);
      const bool parsed = end == copy.c_str() + copy.size();
#endif
      fail_unless(!s.empty() && parsed, in_quotes(t[i]) + " is not a number");
      fail_unless(std::isfinite(x), in_quotes(t[i]) + " is not finite");
      // tinyobjloader keeps floats: 1e39 would become infinity.
      fail_unless(std::isfinite(float(x)), in_quotes(t[i]) + " is too large for a float");
      out.push_back(x);
    }
    return out;
  }

  // v, v/vt, v//vn or v/vt/vn; indices count from 1, negative ones back from the last so far.
  void corner(std::string_view c) const {
    const int counts[3] = {scan_.positions, scan_.uvs, scan_.normals};
    const char* names[3] = {"position", "texture coordinate", "normal"};
    std::size_t start = 0;
    for (int k = 0; k < 3; ++k) {
      const std::size_t slash = std::min(c.find('/', start), c.size());
      const std::string_view field = c.substr(start, slash - start);
      if (field.empty()) {
        fail_unless(k == 1 && slash < c.size(), "bad face corner " + in_quotes(c));  // only v//vn
      } else {
        int i = 0;
        const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), i);
        fail_unless(ec == std::errc() && end == field.data() + field.size(), "bad face corner " + in_quotes(c));
        fail_unless(i != 0, "face index 0 in " + in_quotes(c) + " (OBJ counts from 1)");
        const long long resolved = i > 0 ? i - 1LL : counts[k] + static_cast<long long>(i);
        fail_unless(resolved >= 0 && resolved < counts[k], std::string(names[k]) + " index " + std::to_string(i) +
                                                               " out of range in " + in_quotes(c) + " (" +
                                                               std::to_string(counts[k]) + " so far)");
      }
      if (slash >= c.size()) return;
      start = slash + 1;
    }
    fail_unless(false, "bad face corner " + in_quotes(c));
  }

  // Like tinyobjloader: the first of the named files that opens, relative to the OBJ's folder.
  void mtllib(const std::vector<std::string_view>& t) {
    for (std::size_t i = 1; i < t.size(); ++i) {
      const Path mtl = path_.parent_path() / Path(std::string(t[i]));
      std::ifstream in(mtl, std::ios::binary);
      if (!in) continue;
      std::string line;
      while (std::getline(in, line)) {
        const std::vector<std::string_view> m = split(line);
        if (m.size() >= 2 && m[0] == "newmtl") scan_.material_dir[std::string(m[1])] = mtl.parent_path();
      }
      return;
    }
    std::string names;
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (i > 1) names.append("', '");
      names.append(t[i]);
    }
    fail_unless(false, "cannot open MTL file '" + names + "' (looked in '" +
                           (path_.parent_path().empty() ? std::string(".") : path_.parent_path().string()) + "')");
  }

  const Path& path_;
  int line_ = 0;
  Scan scan_;
};

dvec3 position_of(const tinyobj::attrib_t& a, int i) {
  return {a.vertices[3 * i], a.vertices[3 * i + 1], a.vertices[3 * i + 2]};
}

// Vertex normals as the angle-weighted average of the unit normals of the faces around each
// position: n_v = Σ α_f n_f, α_f the face's interior angle at v (Thürmer and Wüthrich,
// "Computing vertex normals from polygonal facets", JGT 3(1), 1998). Unlike area weighting it
// does not change when a polygon is split into more triangles. Degenerate triangles add
// nothing; where the sum vanishes the first non-degenerate face's normal stands in, and
// where there is none, (0, 0, 1), so no normal is NaN.
std::vector<vec3> angle_weighted_normals(const tinyobj::attrib_t& a, const std::vector<std::array<int, 3>>& tris) {
  const std::size_t n = a.vertices.size() / 3;
  std::vector<dvec3> sum(n, dvec3(0));
  std::vector<dvec3> fallback(n, dvec3(0));
  for (const std::array<int, 3>& t : tris) {
    const dvec3 p[3] = {position_of(a, t[0]), position_of(a, t[1]), position_of(a, t[2])};
    const dvec3 c = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double len = glm::length(c);
    if (!(len > 0) || !std::isfinite(len)) continue;
    const dvec3 face = c / len;
    for (int k = 0; k < 3; ++k) {
      const dvec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
      const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
      sum[t[k]] += angle * face;
      if (fallback[t[k]] == dvec3(0)) fallback[t[k]] = face;
    }
  }
  std::vector<vec3> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double len = glm::length(sum[i]);
    out[i] = len > 1e-12 ? vec3(sum[i] / len) : fallback[i] != dvec3(0) ? vec3(fallback[i]) : vec3(0, 0, 1);
  }
  return out;
}

// The line of the index-th (from 0) `key` statement ("v", "vt", "vn"), read again: only for an
// error message, so the scan need not keep a line number per element.
int line_of(const Path& path, std::string_view key, std::size_t index) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::vector<std::string_view> t = split(line);
    if (!t.empty() && t[0] == key && index-- == 0) return line_no;
  }
  return 0;
}

// tinyobjloader parses numbers its own way: "1" with 400 zeros then "e-400" is 1 to the scan
// (std::from_chars) but infinity to it (its mantissa overflows a double first). So the values
// it stored are checked as well: finite everywhere.
void check_parsed_values(const tinyobj::attrib_t& a, const Path& path) {
  const auto fail = [&](std::string_view key, std::size_t index, const std::string& what) {
    const int line = line_of(path, key, index);
    throw Error(path.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": tinyobjloader reads " +
                what + " (a number with too many digits?)");
  };
  const auto check = [&](const std::vector<tinyobj::real_t>& values, std::size_t arity, std::string_view key,
                         const char* name) {
    for (std::size_t i = 0; i + arity <= values.size(); i += arity) {
      bool finite = true;
      std::string text = "(";
      for (std::size_t k = 0; k < arity; ++k) {
        const double x = values[i + k];
        finite &= std::isfinite(x);
        char number[32];
        std::snprintf(number, sizeof number, "%s%.9g", k ? ", " : "", x);
        text += number;
      }
      text += ")";
      if (!finite) fail(key, i / arity, std::string(name) + " " + text + ": not finite");
    }
  };
  // A normal of zero length is no normal: its corners get the computed one (the scan warns).
  check(a.vertices, 3, "v", "position");
  check(a.texcoords, 2, "vt", "texture coordinate");
  check(a.normals, 3, "vn", "normal");
  // The colours of `v x y z r g b` (tinyobjloader gives every other position white): as glTF's
  // COLOR_0, a colour is finite and at least 0.
  check(a.colors, 3, "v", "vertex colour");
  for (std::size_t i = 0; i < a.colors.size(); ++i)
    if (a.colors[i] < 0) {
      char number[32];
      std::snprintf(number, sizeof number, "%.9g", double(a.colors[i]));
      const int line = line_of(path, "v", i / 3);
      throw Error(path.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": vertex colour component " +
                  std::to_string(i % 3) + " is " + number + " (a colour is finite and at least 0)");
    }
}

void add_warnings(std::vector<std::string>& out, const std::string& text, const Path& path) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line != ".") out.push_back(path.string() + ": " + line);
}

}  // namespace

ObjModel load_obj(const std::filesystem::path& path) {
  Scan scan = Scanner(path).run();

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = true;  // `v x y z r g b`; a position without a colour is white
  config.mtl_search_path = path.parent_path().empty() ? "." : path.parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path.string(), config) || !reader.Valid())
    throw Error(path.string() + ": " + (reader.Error().empty() ? "tinyobjloader failed" : reader.Error()));
  ObjModel model;
  model.warnings = std::move(scan.warnings);
  add_warnings(model.warnings, reader.Warning(), path);
  add_warnings(model.warnings, reader.Error(), path);  // with Valid(), errors are only notes

  const tinyobj::attrib_t& a = reader.GetAttrib();
  if (a.vertices.size() != 3 * std::size_t(scan.positions) || a.texcoords.size() != 2 * std::size_t(scan.uvs) ||
      a.normals.size() != 3 * std::size_t(scan.normals))
    throw Error(path.string() + ": tinyobjloader read " + std::to_string(a.vertices.size() / 3) + " positions, " +
                std::to_string(a.texcoords.size() / 2) + " uvs, " + std::to_string(a.normals.size() / 3) +
                " normals where the file has " + std::to_string(scan.positions) + ", " + std::to_string(scan.uvs) +
                ", " + std::to_string(scan.normals));

  check_parsed_values(a, path);

  for (const tinyobj::material_t& m : reader.GetMaterials()) {
    const auto dir = scan.material_dir.find(m.name);
    const Path base = dir != scan.material_dir.end() ? dir->second : path.parent_path();
    // Windows-made MTL files often write `map_Kd .\wood.jpg`: a backslash is a folder separator.
    const auto resolve = [&](std::string name) {
      std::replace(name.begin(), name.end(), '\\', '/');
      return name.empty() ? Path() : base / Path(name);
    };
    model.materials.push_back({m.name, vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]),
                               vec3(m.specular[0], m.specular[1], m.specular[2]), float(m.shininess),
                               resolve(m.diffuse_texname), resolve(m.normal_texname), resolve(m.bump_texname),
                               float(m.dissolve)});
  }

  // Every triangle's corners, with its material, in file order.
  struct Corner {
    int v, vt, vn;
  };
  std::vector<std::array<Corner, 3>> tris;
  std::vector<int> tri_material;
  std::vector<std::array<int, 3>> tri_positions;
  for (const tinyobj::shape_t& s : reader.GetShapes()) {
    std::size_t offset = 0;
    for (std::size_t f = 0; f < s.mesh.num_face_vertices.size(); ++f) {
      const std::size_t n = s.mesh.num_face_vertices[f];
      if (n != 3)
        throw Error(path.string() + ": tinyobjloader left a face of " + std::to_string(n) + " corners untriangulated");
      std::array<Corner, 3> t;
      for (std::size_t k = 0; k < 3; ++k) {
        const tinyobj::index_t& i = s.mesh.indices[offset + k];
        if (i.vertex_index < 0 || i.vertex_index >= scan.positions || i.texcoord_index >= scan.uvs ||
            i.normal_index >= scan.normals)
          throw Error(path.string() + ": face index out of range after parsing (shape '" + s.name + "')");
        t[k] = {i.vertex_index, i.texcoord_index, i.normal_index};
        if (t[k].vn >= 0) {  // a normal of zero length (warned about by the scan) is no normal
          const tinyobj::real_t* n = &a.normals[3 * std::size_t(t[k].vn)];
          if (!(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2] > 0)) t[k].vn = -1;
        }
      }
      offset += 3;
      const int material = f < s.mesh.material_ids.size() ? s.mesh.material_ids[f] : -1;
      tris.push_back(t);
      tri_material.push_back(material >= 0 && std::size_t(material) < model.materials.size() ? material : -1);
      tri_positions.push_back({t[0].v, t[1].v, t[2].v});
    }
  }
  if (static_cast<long long>(tris.size()) != scan.triangles)
    model.warnings.push_back(path.string() + ": the faces make " + std::to_string(scan.triangles) +
                             " triangles but tinyobjloader produced " + std::to_string(tris.size()));
  if (tris.empty()) throw Error(path.string() + ": no faces left after triangulation");

  bool any_missing_normal = false;
  for (const auto& t : tris)
    for (const Corner& c : t) any_missing_normal |= c.vn < 0;
  const std::vector<vec3> computed = any_missing_normal ? angle_weighted_normals(a, tri_positions) : std::vector<vec3>();

  // One mesh per material used, in ascending material index (none = −1 first).
  const std::set<int> used(tri_material.begin(), tri_material.end());
  for (const int material : used) {
    ObjMesh part;
    part.material = material;
    part.has_uvs = part.has_normals = true;
    std::map<std::array<int, 3>, std::uint32_t> vertex_of;  // (v, vt, vn) → index in part.mesh
    for (std::size_t t = 0; t < tris.size(); ++t) {
      if (tri_material[t] != material) continue;
      for (const Corner& c : tris[t]) {
        const auto [it, inserted] = vertex_of.try_emplace({c.v, c.vt, c.vn}, std::uint32_t(part.mesh.vertices.size()));
        if (inserted) {
          MeshVertex v{vec3(position_of(a, c.v)), vec3(0), vec2(0), vec4(0)};
          if (c.vn >= 0)  // in double: a float dot product underflows for (1e-30, 0, 0), overflows for 1e30
            v.normal =
                vec3(glm::normalize(dvec3(a.normals[3 * c.vn], a.normals[3 * c.vn + 1], a.normals[3 * c.vn + 2])));
          else
            v.normal = computed[c.v];
          if (c.vt >= 0) v.uv = vec2(a.texcoords[2 * c.vt], a.texcoords[2 * c.vt + 1]);
          if (a.colors.size() == a.vertices.size())
            v.color = vec4(a.colors[3 * c.v], a.colors[3 * c.v + 1], a.colors[3 * c.v + 2], 1.0f);
          part.mesh.vertices.push_back(v);
        }
        part.has_uvs &= c.vt >= 0;
        part.has_normals &= c.vn >= 0;
        part.mesh.indices.push_back(it->second);
      }
    }
    model.meshes.push_back(std::move(part));
  }
  return model;
}

}  // namespace glass
