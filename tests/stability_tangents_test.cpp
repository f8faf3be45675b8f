// The stability suite, tangent space: every degenerate case the generators meet, for BOTH
// generators (TangentMethod::lecture and TangentMethod::mikktspace), set inside a good surface
// (sharing its vertices) so that a bad triangle next to good ones is tested, not only alone; then
// one mesh mixing them all, with random perturbations from fixed seeds, drawn with both
// normal-mapping shaders.
//
// What must hold everywhere: every frame finite, unit, orthogonal to its (usable) normal, w = ±1
// (glass::testing::well_formed_frames); the report plausible (see plausible()); and every render
// finite (glass::testing::all_finite).
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::Mesh;
using glass::MeshVertex;
using glass::TangentMethod;
using glass::TangentReport;
using glass::vec2;
using glass::vec3;
using glass::vec4;
using glass::testing::all_finite;
using glass::testing::well_formed_frames;

constexpr TangentMethod kMethods[2] = {TangentMethod::lecture, TangentMethod::mikktspace};
const char* name(TangentMethod m) { return m == TangentMethod::lecture ? "lecture" : "mikktspace"; }

// A grid of n × n cells over [−1, 1]² in z = 0 facing +z, uv = (x + 1)/2, (y + 1)/2: T = +x, w = +1.
// Vertex (i, j) is index j·(n + 1) + i.
Mesh grid(int n) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const vec2 uv(float(i) / float(n), float(j) / float(n));
      m.vertices.push_back({vec3(uv * 2.0f - 1.0f, 0), vec3(0, 0, 1), uv, vec4(0)});
    }
  const auto at = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      for (std::uint32_t v : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)})
        m.indices.push_back(v);
  return m;
}

std::uint32_t add_vertex(Mesh& m, vec3 p, vec2 uv, vec3 n = vec3(0, 0, 1)) {
  m.vertices.push_back({p, n, uv, vec4(0)});
  return std::uint32_t(m.vertices.size() - 1);
}
void add_triangle(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) { m.indices.insert(m.indices.end(), {a, b, c}); }

// The report is plausible: at most every triangle degenerate and every vertex a fallback; the
// vertices grew by exactly the splits, each copy equal to a vertex of the input in position,
// normal and uv; the indices kept their count and stay in range.
::testing::AssertionResult plausible(const Mesh& before, const Mesh& after, const TangentReport& r) {
  if (after.indices.size() != before.indices.size()) return ::testing::AssertionFailure() << "index count changed";
  if (after.vertices.size() != before.vertices.size() + r.split_vertices)
    return ::testing::AssertionFailure() << "vertices " << after.vertices.size() << " != " << before.vertices.size()
                                         << " + " << r.split_vertices << " splits";
  if (r.degenerate_triangles > before.indices.size() / 3)
    return ::testing::AssertionFailure() << r.degenerate_triangles << " degenerate of " << before.indices.size() / 3;
  if (r.fallback_vertices > after.vertices.size())
    return ::testing::AssertionFailure() << r.fallback_vertices << " fallbacks of " << after.vertices.size();
  for (std::uint32_t i : after.indices)
    if (i >= after.vertices.size()) return ::testing::AssertionFailure() << "index " << i << " out of range";
  for (std::size_t c = 0; c < after.indices.size(); ++c) {
    const MeshVertex &a = after.vertices[after.indices[c]], &b = before.vertices[before.indices[c]];
    const auto same = [](vec3 x, vec3 y) { return x == y || (x != x && y != y); };  // NaN counts as itself
    if (!same(a.position, b.position) || !same(a.normal, b.normal) || !(a.uv == b.uv || (a.uv != a.uv && b.uv != b.uv)))
      return ::testing::AssertionFailure() << "corner " << c << " no longer reads its vertex's attributes";
  }
  return ::testing::AssertionSuccess();
}

std::size_t unused(const Mesh& m) {
  std::vector<bool> used(m.vertices.size(), false);
  for (std::uint32_t i : m.indices) used[i] = true;
  return std::size_t(std::count(used.begin(), used.end(), false));
}

struct Generated {
  Mesh mesh;
  TangentReport report;
};

// Generates with `method`, checking well-formed frames and a plausible report.
Generated generate(const Mesh& m, TangentMethod method) {
  Generated g{m, {}};
  g.report = glass::generate_tangents(g.mesh, method);
  EXPECT_TRUE(well_formed_frames(g.mesh)) << name(method);
  EXPECT_TRUE(plausible(m, g.mesh, g.report)) << name(method);
  return g;
}

// The good grid's own vertices keep T = +x, w = +1 (to 1e-6): a bad triangle beside them spoils nothing.
void expect_grid_untouched(const Generated& g, std::size_t grid_vertices, TangentMethod method) {
  for (std::size_t i = 0; i < grid_vertices; ++i)
    EXPECT_LT(glm::length(g.mesh.vertices[i].tangent - vec4(1, 0, 0, 1)), 1e-6f) << name(method) << " vertex " << i;
}

// A normal map with some relief and mipmaps, sampled trilinear and anisotropic, and the scene.
struct Scene {
  glass::Texture map;
  Scene() {
    glass::Image heights(32, 32);
    std::mt19937 rng(61);
    std::uniform_real_distribution<float> h(0, 4);
    for (vec4& p : heights.pixels) p = vec4(h(rng));
    map = glass::Texture(glass::height_to_normal_map(heights, 1.0f));
  }
  glass::Lights lights{.ambient = vec3(0.1f), .points = {{.position = vec3(0.5f, 0.5f, 1)}},
                       .directionals = {{.direction = vec3(-1, -1, -1)}}};

  template <class Shader>
  Shader shader() const {
    Shader s;
    s.view_projection = glass::Camera{}.view_projection(1.0f);
    s.lights = &lights;
    s.material = glass::Material{.specular = vec3(0.5f), .shininess = 20};
    glass::SamplerState state;
    state.mip_filter = glass::MipFilter::linear;
    state.max_anisotropy = 16;
    s.normal_map = glass::Sampler2D{&map, state};
    return s;
  }

  // Both normal-mapping shaders: every pixel finite, and some pixels drawn.
  void draw_both(const Mesh& m, const std::string& what) const {
    for (int k = 0; k < 2; ++k) {
      glass::RenderTarget target(64, 64);
      target.clear(vec4(-1));
      const glass::DrawStats stats = k == 0 ? glass::draw(target, m, shader<glass::TangentSpaceNormalMapShader>())
                                            : glass::draw(target, m, shader<glass::WorldSpaceNormalMapShader>());
      EXPECT_TRUE(all_finite(target)) << what << (k == 0 ? " tangent space" : " world space");
      EXPECT_GT(stats.fragments_shaded, 100u) << what;
    }
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

// ---------------------------------------------------------------------------------------

// Triangles with no uv area (collinear uvs), one sharing an edge with a good grid and one alone,
// are degenerate for both generators (2 counted), their vertices that touch no good triangle fall
// back (at least the lone triangle's 3 and the attached one's apex), and the grid keeps T = +x.
TEST(StabilityTangents, ZeroUvAreaTriangles) {
  Mesh m = grid(2);
  const std::size_t n = m.vertices.size();
  add_triangle(m, 0, add_vertex(m, vec3(0, -2, 0), vec2(0.25f, 0)), 1);  // uvs (0,0), (0.25,0), (0.5,0): collinear
  add_triangle(m, add_vertex(m, vec3(2, 2, 0), vec2(0.1f, 0.1f)), add_vertex(m, vec3(3, 2, 0), vec2(0.2f, 0.2f)),
               add_vertex(m, vec3(2, 3, 0), vec2(0.3f, 0.3f)));
  for (TangentMethod method : kMethods) {
    const Generated g = generate(m, method);
    EXPECT_EQ(g.report.degenerate_triangles, 2u) << name(method);
    EXPECT_GE(g.report.fallback_vertices, 4u) << name(method);
    EXPECT_EQ(g.report.split_vertices, 0u) << name(method);
    expect_grid_untouched(g, n, method);
    scene().draw_both(g.mesh, std::string("zero uv area, ") + name(method));
  }
}

// Coincident uvs (all three equal, and two of three equal), attached to the grid and alone:
// degenerate for both (3 counted), no split, the grid keeps T = +x.
TEST(StabilityTangents, CoincidentUvTriangles) {
  Mesh m = grid(2);
  const std::size_t n = m.vertices.size();
  add_triangle(m, 0, add_vertex(m, vec3(0, -2, 0), m.vertices[0].uv), add_vertex(m, vec3(1, -2, 0), m.vertices[0].uv));
  add_triangle(m, 2, add_vertex(m, vec3(2, -2, 0), vec2(0.9f, 0.1f)), add_vertex(m, vec3(2, -3, 0), vec2(0.9f, 0.1f)));
  const vec2 uv(0.4f, 0.6f);
  add_triangle(m, add_vertex(m, vec3(-3, 0, 0), uv), add_vertex(m, vec3(-2, 0, 0), uv), add_vertex(m, vec3(-3, 1, 0), uv));
  for (TangentMethod method : kMethods) {
    const Generated g = generate(m, method);
    EXPECT_EQ(g.report.degenerate_triangles, 3u) << name(method);
    EXPECT_EQ(g.report.split_vertices, 0u) << name(method);
    expect_grid_untouched(g, n, method);
    scene().draw_both(g.mesh, std::string("coincident uvs, ") + name(method));
  }
}

// A mirrored uv island beside a right-handed one (the grid's right half with u mirrored): the
// vertices on the mirror line are split, once each (3 for a 2x2 grid's middle column), every
// corner's w is its side's handedness (+1 left, −1 right), and T = ±x.
TEST(StabilityTangents, MirroredUvIslands) {
  Mesh m = grid(2);
  for (MeshVertex& v : m.vertices)
    if (v.uv.x > 0.5f) v.uv.x = 1.0f - v.uv.x;  // u = 1 − u on the right: mirrored at x = 0
  for (TangentMethod method : kMethods) {
    const Generated g = generate(m, method);
    EXPECT_EQ(g.report.split_vertices, 3u) << name(method);
    EXPECT_EQ(g.report.degenerate_triangles, 0u) << name(method);
    EXPECT_EQ(g.report.fallback_vertices, 0u) << name(method);
    for (std::size_t c = 0; c < g.mesh.indices.size(); ++c) {
      const bool right = (c / 3) % 4 >= 2;  // grid(2): cells (0,0) (1,0) (0,1) (1,1), two triangles each
      const vec4 want = right ? vec4(-1, 0, 0, -1) : vec4(1, 0, 0, 1);
      EXPECT_LT(glm::length(g.mesh.vertices[g.mesh.indices[c]].tangent - want), 1e-6f) << name(method) << " corner " << c;
    }
    scene().draw_both(g.mesh, std::string("mirrored, ") + name(method));
  }
}

// Seams. A uv seam with duplicated vertices (the grid's right half shifted by −0.5 in u, its
// middle column duplicated, as a wrapped texture is): u grows along +x on both sides, so every
// frame is T = +x, w = +1, no split. A seam left unsplit (u wraps from 0.75 to 0.25 inside a row
// of cells) makes those cells run backwards in u: frames still well-formed. A UV sphere's seam
// columns (equal positions, u = 0 and 1) get the same w and tangents within one segment's turn
// (each column sums only its own side's triangles, whose chords turn by 360°/24 = 15° across the
// seam: dot > cos 15°), off the poles' rings.
TEST(StabilityTangents, UvSeams) {
  {
    Mesh m = grid(4);
    const std::size_t n = m.vertices.size();
    std::vector<std::uint32_t> copy(n);
    for (std::uint32_t i = 0; i < n; ++i)
      if (m.vertices[i].uv.x >= 0.5f) {
        copy[i] = add_vertex(m, m.vertices[i].position, m.vertices[i].uv - vec2(0.5f, 0));
      }
    for (std::size_t f = 0; f < m.indices.size() / 3; ++f) {
      const bool right = m.vertices[m.indices[3 * f]].position.x + m.vertices[m.indices[3 * f + 1]].position.x +
                             m.vertices[m.indices[3 * f + 2]].position.x > 0;
      if (right)
        for (int k = 0; k < 3; ++k) m.indices[3 * f + k] = copy[m.indices[3 * f + k]];
    }
    for (TangentMethod method : kMethods) {
      const Generated g = generate(m, method);
      EXPECT_EQ(g.report.split_vertices, 0u) << name(method);
      EXPECT_EQ(g.report.fallback_vertices, unused(g.mesh)) << name(method) << ": the right half's unused originals";
      for (std::uint32_t i : g.mesh.indices)
        EXPECT_LT(glm::length(g.mesh.vertices[i].tangent - vec4(1, 0, 0, 1)), 1e-6f) << name(method) << " vertex " << i;
      scene().draw_both(g.mesh, std::string("split seam, ") + name(method));
    }
  }
  {
    Mesh m = grid(4);
    for (MeshVertex& v : m.vertices) v.uv.x = std::fmod(v.uv.x + 0.5f, 1.0f);  // not split: wraps inside a cell row
    for (TangentMethod method : kMethods) {
      const Generated g = generate(m, method);
      EXPECT_EQ(g.report.degenerate_triangles, 0u) << name(method);
      scene().draw_both(g.mesh, std::string("unsplit seam, ") + name(method));
    }
  }
  const Mesh sphere = glass::make_uv_sphere(24, 12);
  for (TangentMethod method : kMethods) {
    const Generated g = generate(sphere, method);
    int pairs = 0;
    for (const MeshVertex& a : g.mesh.vertices)
      for (const MeshVertex& b : g.mesh.vertices)
        if (a.uv.x == 0 && b.uv.x == 1 && a.position == b.position && std::abs(a.position.y) < 0.9f) {
          ++pairs;
          EXPECT_GT(glm::dot(vec3(a.tangent), vec3(b.tangent)), std::cos(glm::radians(15.0f))) << name(method);
          EXPECT_EQ(a.tangent.w, b.tangent.w) << name(method);
        }
    EXPECT_GE(pairs, 9) << name(method);
    EXPECT_EQ(g.report.split_vertices, 0u) << name(method);
  }
}

// Slivers: a triangle whose uv angle is ~4e-9 rad and one whose position angle is ~5e-7 rad, both
// sharing an edge with the grid (so MikkTSpace groups them with it), and a triangle with two
// corners at one position. The lecture method counts all three degenerate (relative thresholds);
// MikkTSpace at least the repeated position (its tests are equal positions and |uv area| <=
// FLT_MIN). Either way frames are well-formed, nothing splits, and the grid keeps T = +x to 1e-6.
TEST(StabilityTangents, SliverTriangles) {
  Mesh m = grid(2);
  const std::size_t n = m.vertices.size();
  add_triangle(m, 0, add_vertex(m, vec3(-0.5f, -1.5f, 0), vec2(0.25f, -1e-9f)), 1);  // uv sliver below the bottom edge
  add_triangle(m, 2, add_vertex(m, vec3(1 + 2.5e-7f, -0.5f, 0), vec2(1.25f, 0.25f)), 5);  // position sliver right of x = 1
  add_triangle(m, 6, add_vertex(m, vec3(-1, 1, 0), vec2(0.1f, 0.9f)), add_vertex(m, vec3(-1.5f, 2, 0), vec2(0, 1)));
  for (TangentMethod method : kMethods) {
    const Generated g = generate(m, method);
    EXPECT_EQ(g.report.split_vertices, 0u) << name(method);
    expect_grid_untouched(g, n, method);
    if (method == TangentMethod::lecture) {
      EXPECT_EQ(g.report.degenerate_triangles, 3u);
    } else {
      EXPECT_GE(g.report.degenerate_triangles, 1u);
      EXPECT_LE(g.report.degenerate_triangles, 3u);
    }
    scene().draw_both(g.mesh, std::string("slivers, ") + name(method));
  }
}

// Normals along the tangent (+u runs along the vertex normal, +x, so no part of T is left after
// Gram-Schmidt): those vertices get the frame from the normal alone (at least the 3 counted as
// fallbacks), orthogonal to it; the grid keeps T = +x.
TEST(StabilityTangents, TangentParallelToTheNormal) {
  Mesh m = grid(2);
  const std::size_t n = m.vertices.size();
  const vec3 x(1, 0, 0);
  add_triangle(m, add_vertex(m, vec3(2, 0, 0), vec2(0, 0), x), add_vertex(m, vec3(3, 0, 0), vec2(1, 0), x),
               add_vertex(m, vec3(2, 1, 0), vec2(0, 1), x));
  for (TangentMethod method : kMethods) {
    const Generated g = generate(m, method);
    EXPECT_GE(g.report.fallback_vertices, 3u) << name(method);
    for (std::size_t i = n; i < n + 3; ++i) EXPECT_LT(std::abs(g.mesh.vertices[i].tangent.x), 1e-6f) << name(method);
    expect_grid_untouched(g, n, method);
    scene().draw_both(g.mesh, std::string("tangent along the normal, ") + name(method));
  }
}

// Zero and denormal normals (a whole triangle, one grid vertex, a vertex beside the grid): their
// frames are built from (0, 0, 1), i.e. T = (1, 0, 0), w = +1, and the rest of the grid keeps +x.
TEST(StabilityTangents, ZeroNormals) {
  Mesh m = grid(2);
  const std::size_t n = m.vertices.size();
  m.vertices[4].normal = vec3(0);  // the grid's centre
  add_triangle(m, add_vertex(m, vec3(2, 0, 0), vec2(0, 0), vec3(0)), add_vertex(m, vec3(3, 0, 0), vec2(1, 0), vec3(0)),
               add_vertex(m, vec3(2, 1, 0), vec2(0, 1), vec3(1e-40f, 0, 0)));
  add_triangle(m, 0, add_vertex(m, vec3(-0.5f, -1.5f, 0), vec2(0.25f, -0.25f), vec3(0)), 1);
  for (TangentMethod method : kMethods) {
    const Generated g = generate(m, method);
    for (std::size_t i = 0; i < g.mesh.vertices.size(); ++i) {
      const MeshVertex& v = g.mesh.vertices[i];
      if (i < n || v.normal == vec3(0, 0, 1) || v.normal == vec3(0) || v.normal.x == 1e-40f) {
        EXPECT_LT(glm::length(v.tangent - vec4(1, 0, 0, 1)), 1e-6f) << name(method) << " vertex " << i;
      }
    }
    scene().draw_both(g.mesh, std::string("zero normals, ") + name(method));
  }
}

// All of the above in one mesh (an 8x8 grid with a coincident-uv patch, a mirrored strip, an
// unsplit seam, a sliver, normals along the tangent, zero and denormal normals, and extra
// zero-area and repeated-vertex triangles sharing its edges), then 24 random perturbations
// (std::mt19937 seeds 600..623: positions and uvs jittered by up to 1e-3, normals by up to 0.3,
// 5% of normals zeroed, 5% of uvs copied from another vertex). For both generators: frames
// well-formed, report plausible; both normal-mapping shaders draw every variant finite.
TEST(StabilityTangents, MixedMeshWithRandomPerturbations) {
  Mesh base = grid(8);
  const auto at = [](int i, int j) { return std::uint32_t(j * 9 + i); };
  for (std::uint32_t v : {at(2, 2), at(3, 2), at(2, 3)}) base.vertices[v].uv = vec2(0.3f);  // coincident uvs
  for (int j = 0; j <= 8; ++j)
    for (int i = 7; i <= 8; ++i) base.vertices[at(i, j)].uv.x = 2 * 0.875f - base.vertices[at(i, j)].uv.x;  // mirrored
  for (int j = 0; j <= 8; ++j) base.vertices[at(5, j)].uv.x -= 0.5f;  // an unsplit seam either side of column 5
  base.vertices[at(4, 5)].position = (base.vertices[at(3, 4)].position + base.vertices[at(5, 6)].position) * 0.5f +
                                     vec3(1e-9f, 0, 0);  // slivers around (4, 5)
  for (std::uint32_t v : {at(1, 6), at(2, 6)}) base.vertices[v].normal = vec3(1, 0, 0);  // along the tangent
  base.vertices[at(6, 1)].normal = vec3(0);
  base.vertices[at(7, 7)].normal = vec3(1e-40f, 0, 0);
  add_triangle(base, at(0, 0), add_vertex(base, vec3(-0.875f, -1.5f, 0), vec2(0.0625f, 0)), at(1, 0));  // zero uv area
  add_triangle(base, at(8, 8), at(8, 8), at(7, 8));                                                       // repeated vertex
  add_triangle(base, at(0, 8), at(1, 8), at(0, 8));
  for (unsigned seed = 600; seed < 624; ++seed) {
    Mesh m = base;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> jitter(-1, 1), unit(0, 1);
    std::uniform_int_distribution<std::size_t> pick(0, m.vertices.size() - 1);
    for (MeshVertex& v : m.vertices) {
      // Drawn one call at a time, last first (GCC's order), so a seed names the same mesh under GCC and clang.
      vec3 dp(0), dn(0);
      vec2 duv(0);
      for (int k = 2; k >= 0; --k) dp[k] = jitter(rng);
      for (int k = 1; k >= 0; --k) duv[k] = jitter(rng);
      for (int k = 2; k >= 0; --k) dn[k] = jitter(rng);
      v.position += dp * 1e-3f;
      v.uv += duv * 1e-3f;
      v.normal += dn * 0.3f;
      if (unit(rng) < 0.05f) v.normal = vec3(0);
    }
    for (MeshVertex& v : m.vertices)
      if (unit(rng) < 0.05f) v.uv = m.vertices[pick(rng)].uv;
    for (TangentMethod method : kMethods) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", " + name(method));
      const Generated g = generate(m, method);
      EXPECT_GE(g.report.degenerate_triangles, 2u) << "the repeated-vertex triangles are always degenerate";
      scene().draw_both(g.mesh, "mixed mesh");
    }
  }
}

}  // namespace
