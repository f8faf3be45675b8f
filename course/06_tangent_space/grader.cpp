// The grader of assignment 6: the student's tangent frames and tangent-space normal mapping
// (tangent_space.hpp) against Glass's (rasterizer/geometry/tangents.hpp: triangle_tangents,
// orthonormalize, generate_tangents with the lecture's method, tangent_frame). Vectors are
// checked within 1e-4 of Glass's (relative to their length for the unnormalised T and B, whose
// formula divides by a determinant); the handedness w exactly.
#include <cmath>
#include <string>

#include "grader.hpp"
#include "tangent_space.hpp"

namespace {

constexpr float kTolerance = 1e-4f, kPictureTolerance = 1e-3f;

glm::vec3 random_point(course::Random& rng) { return {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)}; }

// A frame's inputs: a normal of any length, a t well away from it, and a b on either side.
struct FrameCase {
  glm::vec3 n, t, b;
  glm::vec4 expected;
};
FrameCase frame_case(course::Random& rng) {
  for (;;) {
    const glm::vec3 n = rng.unit_vector() * rng.uniform(0.5f, 2), t = rng.unit_vector() * rng.uniform(0.5f, 2);
    const glm::vec3 b = (rng.unit_vector() * 0.5f + glm::cross(n, t) * (rng.integer(0, 1) ? 1.0f : -1.0f));
    if (std::abs(glm::dot(glm::normalize(n), glm::normalize(t))) > 0.95f) continue;  // t nearly along n
    if (std::abs(glm::dot(glm::normalize(glm::cross(n, t)), b)) < 0.05f) continue;  // b nearly in the (n, t) plane
    if (const std::optional<glm::vec4> e = glass::orthonormalize(n, t, b)) return {n, t, b, *e};
  }
}

std::string frame_call(const FrameCase& c) {
  return "student::orthonormalize(" + course::str(c.n) + ", " + course::str(c.t) + ", " + course::str(c.b) + ")";
}

// The grader's meshes: a torus, a plane, and the plane with its texture mirrored in u (w = −1).
std::vector<std::pair<std::string, glass::Mesh>> meshes() {
  glass::Mesh mirrored = glass::make_plane(3, 3);
  for (glass::MeshVertex& v : mirrored.vertices) v.uv.x = 1 - v.uv.x;
  return {{"glass::make_torus(1, 0.35f, 24, 12)", glass::make_torus(1, 0.35f, 24, 12)},
          {"glass::make_plane(3, 3)", glass::make_plane(3, 3)},
          {"glass::make_plane(3, 3) with u mirrored (u = 1 - u)", mirrored}};
}

// The mesh with the tangents the lecture's method gives, checking it needed none of Glass's
// repairs (split vertices, fallback frames), which the assignment does not ask for.
glass::Mesh with_glass_tangents(glass::Mesh mesh) {
  const glass::TangentReport r = glass::generate_tangents(mesh);
  if (r.split_vertices || r.fallback_vertices || r.degenerate_triangles)
    throw glass::Error("the grader's mesh needed Glass's repairs; the grader is wrong");
  return mesh;
}

glass::Mesh with_student_tangents(glass::Mesh mesh, const std::string& name) {
  const std::vector<glm::vec4> t = STUDENT_CALL(student::vertex_tangents(mesh));
  if (t.size() != mesh.vertices.size())
    throw glass::Error("student::vertex_tangents(" + name + ") returned " + std::to_string(t.size()) +
                       " tangents; Glass's generate_tangents gives one a vertex, " + std::to_string(mesh.vertices.size()));
  for (std::size_t i = 0; i < t.size(); ++i) mesh.vertices[i].tangent = t[i];
  return mesh;
}

// A torus with bumps, normal-mapped in tangent space and lit by a point light from the upper
// left: base colour · (0.1 + 0.9 · max(n·l, 0)), n from the map through the interpolated frame.
template <bool Student>
struct BumpShader {
  struct Varyings {
    glm::vec3 position, normal;
    glm::vec4 tangent;
    glm::vec2 uv;
  };
  glm::mat4 model{1}, view_projection{1};
  glm::mat3 normals{1};
  glm::vec3 light{0};
  glass::Sampler2D normal_map;
  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    const glm::vec4 p = model * glm::vec4(in.position, 1);
    const glm::vec3 t = glm::mat3(model) * glm::vec3(in.tangent);
    return {view_projection * p, {glm::vec3(p), normals * in.normal, glm::vec4(t, in.tangent.w), in.uv}};
  }
  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    const glm::vec3 m = glass::decode_normal(glass::texture(normal_map, f.varyings.uv));
    glm::vec3 n;
    if constexpr (Student) n = STUDENT_CALL(student::tangent_to_world(f.varyings.normal, f.varyings.tangent, m));
    else n = glass::safe_normalize(glass::tangent_frame(f.varyings.normal, glm::vec3(f.varyings.tangent), f.varyings.tangent.w) * m);
    const glm::vec3 l = glm::normalize(light - f.varyings.position);
    return glm::vec4(glm::vec3(0.8f, 0.7f, 0.5f) * (0.1f + 0.9f * std::max(glm::dot(n, l), 0.0f)), 1);
  }
};

glass::Texture bumps() {  // round bumps, 8 x 4 of them, as a tangent-space normal map
  glass::Image heights(128, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 128; ++x) {
      const float dx = float(x % 16) - 7.5f, dy = float(y % 16) - 7.5f;
      heights.at(x, y) = glm::vec4(glm::vec3(std::max(0.0f, 1 - (dx * dx + dy * dy) / 49)), 1);
    }
  glass::HeightToNormalOptions options;
  options.wrap = glass::Wrap::repeat;
  return glass::Texture(glass::height_to_normal_map(heights, 3.0f, options));
}

template <bool Student>
glass::Image bumpy_torus(const glass::Mesh& mesh, const glass::Texture& map) {
  glass::RenderTarget target(320, 200);
  target.clear(glm::vec4(0.05f, 0.05f, 0.08f, 1));
  const glass::Camera camera{.eye = {0, 2.2f, 2.4f}, .target = glm::vec3(0), .fov_y_degrees = 45};
  const glm::mat4 model(1);
  glass::SamplerState s;
  s.mag_filter = s.min_filter = glass::Filter::linear;
  const BumpShader<Student> shader{.model = model, .view_projection = camera.view_projection(1.6f),
                                   .normals = glass::normal_matrix(model), .light = {-3, 3, 2}, .normal_map = {&map, s}};
  glass::draw(target, mesh, shader, {.cull = glass::Cull::back, .threads = 1});
  return target.image();
}

}  // namespace

int main(int argc, char** argv) {
  course::Grader grader("Assignment 6: the tangent frame, then normal mapping in tangent space", argc, argv);

  grader.seeded_check("triangle_tangents", 2, "T and B of 10000 random triangles (within 1e-4 of Glass's triangle_tangents, relative to their length)", 601, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(10000, [&](std::size_t) -> std::optional<std::string> {
      for (;;) {
        const glm::vec3 p1 = random_point(rng), p2 = random_point(rng), p3 = random_point(rng);
        const glm::vec2 uv1(rng.uniform(0, 1), rng.uniform(0, 1)), uv2(rng.uniform(0, 1), rng.uniform(0, 1)),
            uv3(rng.uniform(0, 1), rng.uniform(0, 1));
        const glm::vec2 d1 = uv2 - uv1, d2 = uv3 - uv1;
        if (std::abs(d1.x * d2.y - d1.y * d2.x) < 0.05f * glm::length(d1) * glm::length(d2)) continue;  // near-degenerate uvs
        const glass::TriangleTangents e = glass::triangle_tangents(p1, p2, p3, uv1, uv2, uv3);
        if (e.degenerate) continue;
        const student::TriangleTangents got = STUDENT_CALL(student::triangle_tangents(p1, p2, p3, uv1, uv2, uv3));
        const float scale = std::max({1.0f, glm::length(e.tangent), glm::length(e.bitangent)});
        if (course::near(got.tangent, e.tangent, kTolerance * scale) && course::near(got.bitangent, e.bitangent, kTolerance * scale))
          return std::nullopt;
        return "student::triangle_tangents(" + course::str(p1) + ", " + course::str(p2) + ", " + course::str(p3) + ", " +
               course::str(uv1) + ", " + course::str(uv2) + ", " + course::str(uv3) + ") returned T " +
               course::str(got.tangent) + ", B " + course::str(got.bitangent) + "; Glass: T " + course::str(e.tangent) +
               ", B " + course::str(e.bitangent);
      }
    });
  });

  grader.seeded_check("gram_schmidt", 2, "T of 10000 random frames: unit, orthogonal to N (within 1e-4 of Glass's orthonormalize)", 602, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(10000, [&](std::size_t) -> std::optional<std::string> {
      const FrameCase c = frame_case(rng);
      const glm::vec4 got = STUDENT_CALL(student::orthonormalize(c.n, c.t, c.b));
      if (course::near(glm::vec3(got), glm::vec3(c.expected), kTolerance)) return std::nullopt;
      return frame_call(c) + " returned T " + course::str(glm::vec3(got)) + "; Glass: T " + course::str(glm::vec3(c.expected));
    });
  });

  grader.seeded_check("handedness", 1, "w of 10000 random frames, half of them left-handed: exactly Glass's", 603, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(10000, [&](std::size_t) -> std::optional<std::string> {
      const FrameCase c = frame_case(rng);
      const glm::vec4 got = STUDENT_CALL(student::orthonormalize(c.n, c.t, c.b));
      if (got.w == c.expected.w) return std::nullopt;
      return frame_call(c) + " returned w = " + course::str(got.w) + "; Glass: w = " + course::str(c.expected.w);
    });
  });

  grader.check("vertex_tangents", 2, "every vertex of a torus, a plane and a mirrored plane (T within 1e-4, w exactly, of Glass's generate_tangents)", [] {
    std::size_t count = 0;
    std::vector<std::pair<std::string, glm::vec4>> expected_and_name;
    std::vector<glm::vec4> got;
    for (auto& [name, mesh] : meshes()) {
      const glass::Mesh reference = with_glass_tangents(mesh);
      const glass::Mesh student = with_student_tangents(mesh, name);
      for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        expected_and_name.push_back({"vertex " + std::to_string(i) + " of " + name, reference.vertices[i].tangent});
        got.push_back(student.vertices[i].tangent);
        ++count;
      }
    }
    return course::every_case(count, [&](std::size_t i) -> std::optional<std::string> {
      const glm::vec4 e = expected_and_name[i].second;
      if (course::near(glm::vec3(got[i]), glm::vec3(e), kTolerance) && got[i].w == e.w) return std::nullopt;
      return "student::vertex_tangents gave " + expected_and_name[i].first + " the tangent " + course::str(got[i]) +
             "; Glass: " + course::str(e);
    });
  });

  grader.seeded_check("tangent_to_world", 1, "10000 random interpolated frames and tangent-space normals (within 1e-4 of Glass's tangent_frame · m)", 605, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(10000, [&](std::size_t) -> std::optional<std::string> {
      const FrameCase c = frame_case(rng);
      const glm::vec4 tangent(c.t, rng.integer(0, 1) ? 1.0f : -1.0f);
      glm::vec3 m = rng.unit_vector();
      m.z = std::abs(m.z);  // a normal map's normals point out of the surface
      const glm::vec3 expected = glass::safe_normalize(glass::tangent_frame(c.n, c.t, tangent.w) * m);
      const glm::vec3 got = STUDENT_CALL(student::tangent_to_world(c.n, tangent, m));
      if (course::near(got, expected, kTolerance)) return std::nullopt;
      return "student::tangent_to_world(" + course::str(c.n) + ", " + course::str(tangent) + ", " + course::str(m) +
             ") returned " + course::str(got) + "; Glass: " + course::str(expected);
    });
  });

  grader.check("normal_mapped_picture", 3, "a torus with bumps, normal-mapped in tangent space, 320x200, through glass::draw with your vertex tangents and tangent_to_world (within 1e-3 of Glass's)", [&] {
    const glass::Mesh torus = glass::make_torus(1, 0.35f, 48, 24);
    const glass::Texture map = bumps();
    return grader.compare_pictures("normal_mapped_picture", bumpy_torus<false>(with_glass_tangents(torus), map),
                                   bumpy_torus<true>(with_student_tangents(torus, "glass::make_torus(1, 0.35f, 48, 24)"), map),
                                   kPictureTolerance);
  });

  return grader.finish();
}
