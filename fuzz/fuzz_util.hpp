// What the loader targets share: a per-process scratch directory and the mesh checks.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <mesh.hpp>

#include "fuzz_targets.hpp"

namespace glass::fuzz {

// Appends the pieces (GCC 12 warns falsely, -Wrestrict, on "(" + std::to_string(...)).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(parts), ...);
  return out;
}

// A directory of this process's own under temp_directory_path() (the pid in its name, so
// parallel fuzzers and parallel ctest processes never share a file), removed at exit.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / cat("glass_fuzz_", name, "_", std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_file(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  if (!out) throw FuzzFinding(cat("cannot write the scratch file ", path.string()));
}

inline void check(bool ok, const std::string& what) {
  if (!ok) throw FuzzFinding(what);
}

inline bool finite(const vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
inline bool finite(const vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
inline bool finite(const vec4& v) { return finite(vec3(v)) && std::isfinite(v.w); }

inline std::string str(const vec3& v) {
  return cat("(", std::to_string(v.x), ", ", std::to_string(v.y), ", ", std::to_string(v.z), ")");
}

// What every loader promises of a mesh it returns (mesh.hpp, obj.hpp, gltf.hpp): whole
// triangles, indices in range, finite positions and uvs, unit normals, and tangents either
// zero (not generated) or unit with w = ±1. Tolerance 1e-4 on lengths: float normalisation.
// Messages are built only on failure (this runs for every vertex of every input).
inline void check_mesh(const Mesh& m, const std::string& who) {
  if (m.indices.empty() || m.indices.size() % 3 != 0)
    check(false, cat(who, ": ", std::to_string(m.indices.size()), " indices, not whole triangles"));
  for (std::uint32_t i : m.indices)
    if (i >= m.vertices.size())
      check(false, cat(who, ": index ", std::to_string(i), " of ", std::to_string(m.vertices.size())));
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const MeshVertex& v = m.vertices[i];
    const auto at = [&] { return cat(who, ": vertex ", std::to_string(i)); };
    if (!finite(v.position)) check(false, cat(at(), " has position ", str(v.position)));
    if (!(finite(v.normal) && std::abs(glm::length(v.normal) - 1.0f) < 1e-4f))
      check(false, cat(at(), " has normal ", str(v.normal)));
    if (!finite(v.uv)) check(false, cat(at(), " has a non-finite uv"));
    if (!(finite(v.color) && v.color.r >= 0 && v.color.g >= 0 && v.color.b >= 0 && v.color.a >= 0))
      check(false, cat(at(), " has colour ", str(vec3(v.color)), ", alpha ", std::to_string(v.color.a)));
    const bool zero = v.tangent == vec4(0);
    if (!(zero || (finite(v.tangent) && std::abs(glm::length(vec3(v.tangent)) - 1.0f) < 1e-4f &&
                   std::abs(v.tangent.w) == 1.0f)))
      check(false, cat(at(), " has tangent ", str(vec3(v.tangent)), ", w ", std::to_string(v.tangent.w)));
  }
}

}  // namespace glass::fuzz
