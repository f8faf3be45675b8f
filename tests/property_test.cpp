// Property-based tests of the pipeline (issue 6): random scenes from fixed seeds, each
// property checked over many of them. A failure prints the seed and the scene's number, so
// it can be replayed.
//
// Random numbers: std::mt19937 (its output is standardised) mapped by hand to [lo, hi),
// since the std distributions differ between standard libraries.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::vec3;
using glass::vec4;

double uniform(std::mt19937& rng, double lo, double hi) { return lo + (hi - lo) * (double(rng()) / 4294967296.0); }

struct Vertex {
  vec4 clip;
  vec4 color;
};

// Writes the interpolated colour; counts each shaded pixel in `counts` when given, +1 for a
// front face and -1 for a back face when `signed_count`.
struct SceneShader {
  struct Varyings {
    vec4 color;
  };
  int* counts = nullptr;
  int width = 0;
  bool signed_count = false;
  glass::VertexOut<Varyings> vertex(const Vertex& v) const { return {v.clip, {v.color}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const {
    if (counts)
      counts[std::size_t(f.pixel.y) * std::size_t(width) + std::size_t(f.pixel.x)] += signed_count && !f.front_facing ? -1 : 1;
    return f.varyings.color;
  }
};

const glm::mat4 kProjection = glm::perspective(glm::radians(55.0f), 1.0f, 0.5f, 60.0f);

// A random scene: `count` triangles in front of the camera, between the near and far planes
// (each vertex at eye distance 1 to 40), of every size and orientation, intersecting one
// another; one random colour per vertex.
std::vector<Vertex> random_scene(std::mt19937& rng, int count) {
  std::vector<Vertex> v;
  for (int t = 0; t < count; ++t) {
    const double d = uniform(rng, 2, 30), size = uniform(rng, 0.05, 1.0) * d;
    // One call at a time, last first (GCC's order): see extreme_triangle.
    const double cy = uniform(rng, -0.5, 0.5) * d, cx = uniform(rng, -0.5, 0.5) * d;
    const glm::dvec3 c(cx, cy, -d);
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 offset;
      for (int i = 2; i >= 0; --i) offset[i] = uniform(rng, -1, 1);
      glm::dvec3 p = c + size * offset;
      p.z = std::clamp(p.z, -40.0, -1.0);
      vec4 color(1);
      for (int i = 2; i >= 0; --i) color[i] = float(uniform(rng, 0, 1));
      v.push_back({kProjection * vec4(vec3(p), 1.0f), color});
    }
  }
  return v;
}

std::vector<std::uint32_t> identity_indices(std::size_t n) {
  std::vector<std::uint32_t> i(n);
  for (std::size_t k = 0; k < n; ++k) i[k] = std::uint32_t(k);
  return i;
}

// (1) Depth-order invariance: for opaque triangles with a strict depth test (less), the
// image does not depend on the order they are drawn in, wherever the nearest surface at a
// pixel is unique (no exact depth tie, found by drawing each triangle alone): there it is
// exactly the colour of the triangle with the least depth, in every one of 6 random orders.
TEST(Property, DepthOrderInvariance) {
  const unsigned seed = 60201;
  std::mt19937 rng(seed);
  constexpr int kSize = 48, kTriangles = 30;
  const glass::DrawOptions options{.interpolation = glass::Interpolation::flat};  // a colour per triangle
  int judged = 0, ties = 0;
  for (int scene = 0; scene < 12; ++scene) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", scene " + std::to_string(scene));
    std::vector<Vertex> v = random_scene(rng, kTriangles);
    for (int t = 0; t < kTriangles; ++t)  // flat shading uses the first vertex: make each triangle's colour its own
      v[std::size_t(3 * t)].color = vec4(float(t + 1) / kTriangles, float(scene) / 16, 0.5f, 1);
    // Each triangle alone: its depth at each pixel, if it covers it.
    std::vector<float> best(kSize * kSize, 1.0f);
    std::vector<int> winner(kSize * kSize, -1), winners(kSize * kSize, 0);
    for (int t = 0; t < kTriangles; ++t) {
      glass::RenderTarget alone(kSize, kSize);
      alone.clear(vec4(0, 0, 0, 1), 1.0f);
      const std::vector<std::uint32_t> one{std::uint32_t(3 * t), std::uint32_t(3 * t + 1), std::uint32_t(3 * t + 2)};
      glass::draw(alone, v, one, SceneShader{}, options);
      for (int i = 0; i < kSize * kSize; ++i) {
        const float d = alone.depth(i % kSize, i / kSize);
        if (alone.color(i % kSize, i / kSize) == vec4(0, 0, 0, 1) || d >= 1.0f) continue;
        if (d < best[std::size_t(i)]) best[std::size_t(i)] = d, winner[std::size_t(i)] = t, winners[std::size_t(i)] = 1;
        else if (d == best[std::size_t(i)]) ++winners[std::size_t(i)];
      }
    }
    std::vector<std::uint32_t> order = identity_indices(kTriangles);
    for (int permutation = 0; permutation < 6; ++permutation) {
      for (std::size_t k = order.size() - 1; k > 0; --k) std::swap(order[k], order[rng() % (k + 1)]);  // Fisher-Yates
      std::vector<std::uint32_t> indices;
      for (const std::uint32_t t : order) indices.insert(indices.end(), {3 * t, 3 * t + 1, 3 * t + 2});
      glass::RenderTarget target(kSize, kSize);
      target.clear(vec4(0, 0, 0, 1), 1.0f);
      glass::draw(target, v, indices, SceneShader{}, options);
      for (int i = 0; i < kSize * kSize; ++i) {
        if (winners[std::size_t(i)] > 1) {
          ties += permutation == 0;
          continue;
        }
        judged += permutation == 0;
        const vec4 expected = winner[std::size_t(i)] < 0 ? vec4(0, 0, 0, 1) : v[std::size_t(3 * winner[std::size_t(i)])].color;
        ASSERT_EQ(target.color(i % kSize, i / kSize), expected)
            << "permutation " << permutation << ", pixel " << i % kSize << "," << i / kSize;
      }
    }
  }
  EXPECT_GT(judged, 12 * kSize * kSize * 9 / 10);
  EXPECT_LT(ties, judged / 100) << "exact ties are rare";
}

// (2) Translating a scene by whole pixels, by moving the viewport by (dx, dy), translates the
// image exactly: the same colour and depth bits at every pixel that stays within the target,
// for random scenes and random shifts (some pushing the viewport past the target's edges).
TEST(Property, WholePixelTranslationTranslatesTheImageExactly) {
  const unsigned seed = 60202;
  std::mt19937 rng(seed);
  constexpr int kTarget = 96, kViewport = 64, kOrigin = 16;
  for (int scene = 0; scene < 12; ++scene) {
    const std::vector<Vertex> v = random_scene(rng, 40);
    const std::vector<std::uint32_t> indices = identity_indices(v.size());
    const auto render = [&](int ox, int oy) {
      glass::RenderTarget t(kTarget, kTarget);
      t.clear(vec4(0, 0, 0, 1), 1.0f);
      glass::draw(t, v, indices, SceneShader{}, {.viewport = glass::Rect{ox, oy, ox + kViewport, oy + kViewport}});
      return t;
    };
    const glass::RenderTarget reference = render(kOrigin, kOrigin);
    for (int shift = 0; shift < 4; ++shift) {
      const int ox = int(rng() % 81) - 24, oy = int(rng() % 81) - 24;  // in [-24, 56]
      SCOPED_TRACE("seed " + std::to_string(seed) + ", scene " + std::to_string(scene) + ", viewport at " +
                   std::to_string(ox) + "," + std::to_string(oy));
      const glass::RenderTarget moved = render(ox, oy);
      int compared = 0;
      for (int j = 0; j < kViewport; ++j)
        for (int i = 0; i < kViewport; ++i) {
          const int x = ox + i, y = oy + j;
          if (x < 0 || y < 0 || x >= kTarget || y >= kTarget) continue;
          ++compared;
          ASSERT_EQ(moved.color(x, y), reference.color(kOrigin + i, kOrigin + j)) << "viewport pixel " << i << "," << j;
          ASSERT_EQ(moved.depth(x, y), reference.depth(kOrigin + i, kOrigin + j)) << "viewport pixel " << i << "," << j;
        }
      EXPECT_GT(compared, 0);
    }
  }
}

// A closed mesh: a sphere or a torus with its surface pushed in and out by a smooth function of
// the position (so the seam's duplicated vertices stay identical), randomly turned and placed
// in front of the camera, wholly between the near and far planes.
std::vector<Vertex> random_closed_mesh(std::mt19937& rng, int which, std::vector<std::uint32_t>& indices) {
  const glass::Mesh m = which == 0 ? glass::make_uv_sphere(24, 12) : glass::make_torus(1.0f, 0.4f, 32, 16);
  const double angle = uniform(rng, 0, 6.3);
  // One call at a time, last first (GCC's order): see extreme_triangle.
  const float az = float(uniform(rng, 0.1, 1)), ay = float(uniform(rng, -1, 1)), ax = float(uniform(rng, -1, 1));
  const glm::vec3 axis = glm::normalize(vec3(ax, ay, az));
  const double d = uniform(rng, 3, 7);
  const float ty = float(uniform(rng, -0.3, 0.3) * d), tx = float(uniform(rng, -0.3, 0.3) * d);
  const glm::mat4 model = glm::translate(glm::mat4(1), vec3(tx, ty, float(-d))) * glm::rotate(glm::mat4(1), float(angle), axis);
  const glm::mat4 mvp = kProjection * model;
  std::vector<Vertex> v;
  for (const glass::MeshVertex& mv : m.vertices) {
    const vec3 p = mv.position;
    const float bump = 1.0f + 0.15f * std::sin(3 * p.x + 2) * std::cos(2 * p.y + 1) * std::sin(4 * p.z + 0.5f);
    v.push_back({mvp * vec4(p * bump, 1.0f), vec4(1)});
  }
  indices = m.indices;
  return v;
}

// (3) Watertightness on random meshes: for a closed mesh in front of the eye, the ray through
// every pixel centre enters the surface through front faces as often as it leaves through back
// faces, so the count of front-facing minus back-facing fragments is 0 at every pixel: one
// crack or one doubly covered pixel on any shared edge (silhouettes included) breaks it.
TEST(Property, ClosedMeshesAreWatertight) {
  const unsigned seed = 60203;
  std::mt19937 rng(seed);
  constexpr int kSize = 64;
  for (int scene = 0; scene < 40; ++scene) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", scene " + std::to_string(scene) + (scene % 2 ? " (torus)" : " (sphere)"));
    std::vector<std::uint32_t> indices;
    const std::vector<Vertex> v = random_closed_mesh(rng, scene % 2, indices);
    std::vector<int> counts(kSize * kSize, 0);
    glass::RenderTarget target(kSize, kSize);
    const glass::DrawStats stats =
        glass::draw(target, v, indices, SceneShader{counts.data(), kSize, true}, {.depth_test = false});
    ASSERT_EQ(stats.triangles_clipped, 0u) << "the mesh is wholly inside the view volume's planes";
    for (int i = 0; i < kSize * kSize; ++i) ASSERT_EQ(counts[std::size_t(i)], 0) << "pixel " << i % kSize << "," << i / kSize;
    EXPECT_GT(stats.fragments_generated, 150u);
  }
}

// A coordinate from every scale float has: zero (either sign), denormals, 1e-30 .. 3e38, and
// ordinary values, either sign; when not `wild`, only zero, 1e-7, 1e7 and ordinary values.
float extreme(std::mt19937& rng, bool wild) {
  const float magnitudes[] = {0.0f, 1e-7f, 1e7f, std::numeric_limits<float>::denorm_min(), 1e-40f, 1e-30f, 1e-20f,
                              1e20f, 1e30f, 3e38f, std::numeric_limits<float>::max()};
  const unsigned pick = rng() % (wild ? 20 : 12);
  const float m = pick < (wild ? 11u : 3u) ? magnitudes[pick] : float(uniform(rng, 0, 2));
  return rng() & 1 ? -m : m;
}

// Random scenes for (4): each coordinate of each vertex drawn from every scale float has
// (`wild`), or from zero, 1e-7, 1e7 and ordinary values; one random colour per vertex.
std::vector<Vertex> extreme_triangle(std::mt19937& rng, bool wild) {
  std::vector<Vertex> v;
  for (int k = 0; k < 3; ++k) {
    // One call at a time: the order a function's arguments are evaluated in is unspecified (GCC
    // goes right to left, clang left to right), and a seed must name the same scenes under both.
    // Right to left, the order these seeds' scenes were first drawn in (by GCC).
    vec4 p;
    for (int k = 3; k >= 0; --k) p[k] = extreme(rng, wild);
    if (rng() % 4 == 0) p.z = p.w * float(uniform(rng, 0, 1));  // often inside the depth range
    if (rng() % 4 == 0) p.w = std::abs(p.w);
    vec4 color(1);
    for (int k = 2; k >= 0; --k) color[k] = float(uniform(rng, 0, 1));
    v.push_back({p, color});
  }
  return v;
}

std::string describe(unsigned seed, int scene, const std::vector<Vertex>& v) {
  std::string trace = "seed " + std::to_string(seed) + ", scene " + std::to_string(scene) + ":";
  for (const Vertex& p : v) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, " (%.9g, %.9g, %.9g, %.9g)", p.clip.x, p.clip.y, p.clip.z, p.clip.w);
    trace += buffer;
  }
  return trace;
}

// (4) Every random scene, extreme ones included (every other scene's coordinates drawn from
// every scale float has: ±0, denormals, 1e-40 .. 3.4e38; the others' from 0, 1e-7, 1e7 and
// ordinary values), gives finite colour and depth everywhere (all_finite), and drops no
// triangle as non-finite (the inputs are finite).
TEST(Property, EveryRandomSceneGivesFiniteColourAndDepth) {
  const unsigned seed = 60204;
  std::mt19937 rng(seed);
  constexpr int kSize = 32;
  std::uint64_t drawn = 0;
  for (int scene = 0; scene < 3000; ++scene) {
    const std::vector<Vertex> v = extreme_triangle(rng, scene % 2 == 0);
    SCOPED_TRACE(describe(seed, scene, v));
    glass::RenderTarget target(kSize, kSize);
    target.clear(vec4(0, 0, 0, 1), 1.0f);
    const glass::DrawStats stats = glass::draw(target, v, {0, 1, 2}, SceneShader{});
    drawn += stats.fragments_generated > 0;
    ASSERT_EQ(stats.triangles_nonfinite, 0u);
    ASSERT_TRUE(glass::testing::all_finite(target));
  }
  EXPECT_GT(drawn, 300u) << "some of the scenes do draw";
}

// (5) The same random triangles, 100,000 of them, each cover no pixel more than once. Until the
// clipper cut extreme edges exactly (clip.hpp, "Exact cuts"), 8 of the first 3,000 did: all mixed
// coordinates near 1e20 to 3.4e38 with ones near 1, where float's spacing exceeds the guard band,
// so cut points landed off their plane and clamp_to_volume squashed them into a polygon that was
// no longer convex (scene 268: (3.4e38, 1e-30, -0.516, 3e38) (-1.39, -1.03, -1e-20, -0.751)
// (1e-30, 0.551, 1.93, -1.03), pixel 31,21 covered twice).
TEST(Property, EveryRandomTriangleCoversNoPixelTwice) {
  const unsigned seed = 60204;
  std::mt19937 rng(seed);
  constexpr int kSize = 32, kScenes = 100000;
  std::vector<int> counts(kSize * kSize);
  glass::RenderTarget target(kSize, kSize);
  std::uint64_t drawn = 0;
  for (int scene = 0; scene < kScenes; ++scene) {
    const std::vector<Vertex> v = extreme_triangle(rng, scene % 2 == 0);
    std::fill(counts.begin(), counts.end(), 0);
    const glass::DrawStats stats = glass::draw(target, v, {0, 1, 2}, SceneShader{counts.data(), kSize}, {.depth_test = false});
    drawn += stats.fragments_generated > 0;
    const auto most = std::max_element(counts.begin(), counts.end());
    ASSERT_LE(*most, 1) << describe(seed, scene, v) << ": pixel " << (most - counts.begin()) % kSize << ","
                        << (most - counts.begin()) / kSize;
  }
  EXPECT_GT(drawn, std::uint64_t(kScenes) / 10) << "some of the scenes do draw";
}

// (5b) A needle from the centre of the viewport to the guard band, found by running (5) with
// more seeds: its clipped polygon's five vertices lie within 0.01 pixel of one line, and snapped
// to the subpixel grid it crosses itself, so it is star-shaped from none of them: every fan
// held a triangle of the opposite winding, and pixel 2,1 was covered twice, once front-facing and
// once back-facing, where the polygon's winding number is 0. Drawn through its winding number
// (setup.hpp, FanWinding) it covers no pixel: it is thinner than their spacing.
TEST(Property, ANeedleThatSnapsToASelfCrossingPolygonCoversEachPixelByItsWinding) {
  constexpr int kSize = 32;
  const std::vector<Vertex> v{{vec4(-9.9999461e-41f, -1e-30f, -0.119076781f, -1.3411001f), vec4(1)},
                              {vec4(-1.20080733f, 1.28978562f, 0.455589831f, 0.610547543f), vec4(1)},
                              {vec4(-1.93249083f, 1.00000002e+30f, -1.80399334f, 3.40282347e+38f), vec4(1)}};
  for (const int threads : {1, 2}) {
    for (const glass::Rasterizer rasterizer : {glass::Rasterizer::halfspace, glass::Rasterizer::scanline}) {
      SCOPED_TRACE("threads " + std::to_string(threads) + (rasterizer == glass::Rasterizer::scanline ? ", scanline" : ""));
      std::vector<int> counts(kSize * kSize);
      glass::RenderTarget target(kSize, kSize);
      const glass::DrawOptions options{.depth_test = false, .threads = threads, .rasterizer = rasterizer};
      const glass::DrawStats stats = glass::draw(target, v, {0, 1, 2}, SceneShader{counts.data(), kSize}, options);
      EXPECT_EQ(stats.triangles_clipped, 1u);
      EXPECT_EQ(stats.triangles_rasterized, 3u) << "a pentagon, as three triangles";
      EXPECT_EQ(stats.fragments_generated, 0u);
      EXPECT_EQ(*std::max_element(counts.begin(), counts.end()), 0);
    }
  }
}

// (6) Shared edges at every scale: a random tetrahedron whose vertices mix coordinates from every
// scale float has (x and y as in (4); w positive, from 1e-7 to 3.4e38 or ordinary; z in [0, w], so
// the whole solid lies in front of the eye between the near and far planes). Its four faces share
// every edge, and every ray from the eye enters it once and leaves it once, so at every pixel the
// front-facing count minus the back-facing one is 0, and a pixel is covered twice or not at all:
// a crack or an overlap along any shared edge, cut at the guard band or not, shows as ±1. (The
// cuts at the guard band leave the solid open there, but no ray through the viewport passes it.)
TEST(Property, RandomExtremeTetrahedraAreWatertight) {
  const unsigned seed = 60206;
  std::mt19937 rng(seed);
  constexpr int kSize = 32, kScenes = 100000;
  const float positive_w[] = {1e-7f, 1e7f, 1e20f, 1e30f, 3e38f, std::numeric_limits<float>::max()};
  std::vector<int> signed_counts(kSize * kSize), counts(kSize * kSize);
  glass::RenderTarget target(kSize, kSize);
  std::uint64_t drawn = 0, clipped = 0;
  for (int scene = 0; scene < kScenes; ++scene) {
    std::vector<Vertex> v;
    for (int k = 0; k < 4; ++k) {
      const unsigned pick = rng() % 12;
      const float w = pick < 6 ? positive_w[pick] : float(uniform(rng, 0.01, 2));
      const float x = extreme(rng, scene % 2 == 0), y = extreme(rng, scene % 2 == 0);
      v.push_back({vec4(x, y, float(double(w) * uniform(rng, 0, 1)), w), vec4(1)});
    }
    const std::vector<std::uint32_t> faces{0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    std::fill(signed_counts.begin(), signed_counts.end(), 0);
    std::fill(counts.begin(), counts.end(), 0);
    glass::DrawStats stats = glass::draw(target, v, faces, SceneShader{signed_counts.data(), kSize, true}, {.depth_test = false});
    glass::draw(target, v, faces, SceneShader{counts.data(), kSize}, {.depth_test = false});
    drawn += stats.fragments_generated > 0;
    clipped += stats.triangles_clipped > 0;
    for (int i = 0; i < kSize * kSize; ++i) {
      const int n = counts[std::size_t(i)], s = signed_counts[std::size_t(i)];
      ASSERT_TRUE(s == 0 && (n == 0 || n == 2))
          << describe(seed, scene, v) << ": pixel " << i % kSize << "," << i / kSize << " covered " << n
          << " times, front minus back " << s;
    }
  }
  EXPECT_GT(drawn, std::uint64_t(kScenes) / 10) << "some of the solids are seen";
  EXPECT_GT(clipped, std::uint64_t(kScenes) / 10) << "some are cut at the guard band";
}

}  // namespace
