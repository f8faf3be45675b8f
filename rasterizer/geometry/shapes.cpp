#include "shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "../error.hpp"

namespace glass {

namespace {

// Appends the face with centre c·h, facing n, with `right` and `up` spanning it as
// seen from outside: corners (−r −u), (r −u), (r u), (−r u), counter-clockwise.
void add_face(Mesh& m, vec3 n, vec3 right, vec3 up, float h) {
  const auto base = std::uint32_t(m.vertices.size());
  const vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const vec3 corner[4] = {-right - up, right - up, right + up, -right + up};
  for (int i = 0; i < 4; ++i) m.vertices.push_back({(n + corner[i]) * h, n, uv[i], vec4(0)});
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

}  // namespace

Mesh make_cube(float h) {
  if (!(h > 0)) throw Error("make_cube: needs half_extent > 0; got " + std::to_string(h));
  Mesh m;
  add_face(m, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, h);    // front (+z)
  add_face(m, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}, h);   // right (+x)
  add_face(m, {0, 0, -1}, {-1, 0, 0}, {0, 1, 0}, h);  // back (−z)
  add_face(m, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, h);   // left (−x)
  add_face(m, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}, h);   // top (+y)
  add_face(m, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}, h);   // bottom (−y)
  return m;
}

Mesh make_quad() {
  Mesh m;
  add_face(m, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 1.0f);
  for (MeshVertex& v : m.vertices) v.position.z = 0;
  return m;
}

namespace {

void require(bool ok, const char* shape, const std::string& what) {
  if (!ok) throw Error(std::string(shape) + ": " + what);
}

// Two triangles for the grid cell whose corners are a (lower left), b, c, d (counter-clockwise).
void add_cell(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  for (std::uint32_t i : {a, b, c, a, c, d}) m.indices.push_back(i);
}

}  // namespace

Mesh make_uv_sphere(int segments, int rings, float radius) {
  require(segments >= 3 && rings >= 2 && segments <= 65536 && rings <= 65536 && radius > 0, "make_uv_sphere",
          "needs segments >= 3, rings >= 2 (at most 65536) and radius > 0; got " + std::to_string(segments) + ", " +
              std::to_string(rings) + ", " + std::to_string(radius));
  Mesh m;
  const double pi = std::numbers::pi;
  // Rows j = 0 (south pole) .. rings (north pole); columns i = 0 .. segments (the seam twice).
  for (int j = 0; j <= rings; ++j) {
    const double theta = pi * double(j) / rings;  // from the south pole
    for (int i = 0; i <= segments; ++i) {
      const bool pole = j == 0 || j == rings;
      // A pole vertex sits at the middle of its segment; the pole row's last column is
      // unused by any triangle and kept at u = 1 so every u lies in [0, 1].
      const double u = pole ? std::min(double(i) + 0.5, double(segments)) / segments : double(i) / segments;
      // The seam column (i = segments) takes column 0's angle, so its positions are equal bit for bit.
      const double phi = 2 * pi * (pole ? u : double(i % segments) / segments);
      const double s = pole ? 0.0 : std::sin(theta);
      // Longitude grows towards −x from −z: to the right seen from outside, so the texture
      // reads the right way round (tangent along +u, w = +1).
      const vec3 n(float(-s * std::sin(phi)), float(pole ? (j == 0 ? -1.0 : 1.0) : -std::cos(theta)),
                   float(-s * std::cos(phi)));
      const vec3 unit = glm::normalize(n);
      m.vertices.push_back({unit * radius, unit, vec2(float(u), float(double(j) / rings)), vec4(0)});
    }
  }
  const auto at = [segments](int i, int j) { return std::uint32_t(j * (segments + 1) + i); };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      if (j == 0)  // the south cap: one triangle per segment, apex at the pole
        for (std::uint32_t k : {at(i, 0), at(i + 1, 1), at(i, 1)}) m.indices.push_back(k);
      else if (j == rings - 1)  // the north cap
        for (std::uint32_t k : {at(i, j), at(i + 1, j), at(i, j + 1)}) m.indices.push_back(k);
      else
        add_cell(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

Mesh make_plane(int nx, int nz, float h) {
  require(nx >= 1 && nz >= 1 && nx <= 65536 && nz <= 65536 && h > 0, "make_plane",
          "needs 1..65536 cells per side and half_extent > 0; got " + std::to_string(nx) + " x " + std::to_string(nz) +
              ", half_extent " + std::to_string(h));
  Mesh m;
  for (int k = 0; k <= nz; ++k)
    for (int i = 0; i <= nx; ++i) {
      const float u = float(i) / float(nx), v = float(k) / float(nz);
      m.vertices.push_back({vec3((2 * u - 1) * h, 0, (1 - 2 * v) * h), vec3(0, 1, 0), vec2(u, v), vec4(0)});
    }
  const auto at = [nx](int i, int k) { return std::uint32_t(k * (nx + 1) + i); };
  // Seen from above (+y), +x right and −z (growing v) up: counter-clockwise is i, i+1, then up.
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) add_cell(m, at(i, k), at(i + 1, k), at(i + 1, k + 1), at(i, k + 1));
  return m;
}

Mesh make_torus(float major, float minor, int segments, int sides) {
  require(major > 0 && minor > 0 && segments >= 3 && sides >= 3 && segments <= 65536 && sides <= 65536, "make_torus",
          "needs major, minor > 0 and segments, sides in 3..65536; got major " + std::to_string(major) + ", minor " +
              std::to_string(minor) + ", segments " + std::to_string(segments) + ", sides " + std::to_string(sides));
  Mesh m;
  const double pi = std::numbers::pi;
  for (int j = 0; j <= sides; ++j) {
    const double b = 2 * pi * j / sides;  // around the tube, from the outside, upwards
    for (int i = 0; i <= segments; ++i) {
      const double a = 2 * pi * i / segments;  // around the y axis
      const glm::dvec3 radial(std::sin(a), 0, std::cos(a));
      const glm::dvec3 n = radial * std::cos(b) + glm::dvec3(0, std::sin(b), 0);
      const glm::dvec3 p = radial * double(major) + n * double(minor);
      m.vertices.push_back({vec3(p), vec3(glm::normalize(n)), vec2(float(i) / segments, float(j) / sides), vec4(0)});
    }
  }
  const auto at = [segments](int i, int j) { return std::uint32_t(j * (segments + 1) + i); };
  for (int j = 0; j < sides; ++j)
    for (int i = 0; i < segments; ++i) add_cell(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return m;
}

}  // namespace glass
