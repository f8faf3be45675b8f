// Pixel traces (pipeline/trace.hpp): every fragment at the traced pixel, in draw order, with
// values this test recomputes on its own (the viewport transform, the snap, the edge
// functions, both barycentrics, the sampler's bilinear weights), and proof that a trace
// changes nothing: the same image, the same statistics, no allocation when none is active.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include <glass.hpp>
#include <pipeline/trace.hpp>
#include <scene/render.hpp>

#include "test_util.hpp"

// Every allocation of this binary counted, so "trace() costs no allocation" is measured. Kept
// out of line: inlined, g++ 12 pairs the malloc in new with the free in delete and warns
// (-Wmismatched-new-delete), though replacing both is exactly what [replacement.functions] allows.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
}
[[gnu::noinline]] void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new[](std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace glass {
namespace {

constexpr int kSize = 32;

// A vertex that is already in clip space, with two attributes to interpolate.
struct ClipVertexIn {
  vec4 clip;
  vec3 a;
  vec2 b;
};

// Passes the clip position through; records the fragment's varyings at `watch` so the
// trace's copy can be compared with what the shader really received.
struct RecordingShader {
  struct Varyings {
    vec3 a;
    vec2 b;
    static constexpr const char* names[] = {"a", "b"};
  };
  ivec2 watch{-1, -1};
  std::vector<Varyings>* seen = nullptr;
  bool discard = false;
  bool throw_at_watch = false;
  bool report = false;  // make trace() calls

  VertexOut<Varyings> vertex(const ClipVertexIn& v) const { return {v.clip, {v.a, v.b}}; }
  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    if (f.pixel == watch) {
      if (seen) seen->push_back(f.varyings);
      if (throw_at_watch) throw std::runtime_error("shader failed at the watched pixel");
    }
    if (report) {
      trace("first", f.position.x);
      trace("second", vec3(f.varyings.a.x, 2.0f, f.position.y));
      trace("third", vec2(f.varyings.b));
      trace("frame", mat3(1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f, 8.0f, f.depth));
    }
    if (discard) return std::nullopt;
    return vec4(f.varyings.a, 1.0f);
  }
};

// Clip position of the NDC point (x, y, z) with the given w: (x·w, y·w, z·w, w).
vec4 at_w(float x, float y, float z, float w) { return vec4(x * w, y * w, z * w, w); }

// The viewport transform of the whole kSize² target, in double, as GL states it.
glm::dvec2 window_of(const vec4& c) {
  return {(double(c.x) / double(c.w) + 1.0) * 0.5 * kSize, (1.0 - double(c.y) / double(c.w)) * 0.5 * kSize};
}

// Two triangles of one draw over the same pixels: the first near (z 0.25), the second far (z 0.75).
// NDC-clockwise (so setup keeps the vertex order).
std::vector<ClipVertexIn> two_triangles() {
  return {
      {at_w(-0.9137f, 0.9021f, 0.25f, 1), {1, 0, 0}, {0, 0}},  {at_w(0.8813f, 0.9071f, 0.25f, 1), {0, 1, 0}, {1, 0}},
      {at_w(-0.9033f, -0.8917f, 0.25f, 1), {0, 0, 1}, {0, 1}}, {at_w(-0.8713f, 0.8621f, 0.75f, 1), {1, 1, 0}, {0, 0}},
      {at_w(0.8419f, 0.8571f, 0.75f, 1), {0, 1, 1}, {1, 0}},   {at_w(-0.8733f, -0.8517f, 0.75f, 1), {1, 0, 1}, {0, 1}},
  };
}
const std::vector<std::uint32_t> kSix = {0, 1, 2, 3, 4, 5};

TEST(Trace, OverlappingTrianglesInDrawOrderWithTheDepthTest) {
  const auto vertices = two_triangles();
  const ivec2 pixel{8, 9};
  RenderTarget traced(kSize, kSize), plain(kSize, kSize);
  traced.clear(), plain.clear();
  PixelTrace trace{.pixel = pixel};
  const DrawStats with = draw(traced, vertices, kSix, RecordingShader{}, {.trace = &trace, .label = "pair"});
  const DrawStats without = draw(plain, vertices, kSix, RecordingShader{});

  ASSERT_EQ(trace.fragments.size(), 2u) << trace.to_text();
  EXPECT_EQ(trace.draws, 1);
  const FragmentTrace& near = trace.fragments[0];
  const FragmentTrace& far = trace.fragments[1];
  EXPECT_EQ(near.draw, 0);
  EXPECT_EQ(far.draw, 0);
  EXPECT_EQ(near.draw_label, "pair");
  EXPECT_EQ(near.triangle, 0u);
  EXPECT_EQ(far.triangle, 1u);
  EXPECT_NEAR(near.depth, 0.25f, 1e-6f);
  EXPECT_NEAR(far.depth, 0.75f, 1e-6f);
  ASSERT_TRUE(near.stored_depth && far.stored_depth);
  EXPECT_EQ(*near.stored_depth, 1.0f);  // the cleared buffer
  EXPECT_TRUE(near.depth_passed);
  EXPECT_TRUE(near.written);
  EXPECT_EQ(*far.stored_depth, near.depth);  // what the first fragment wrote
  EXPECT_FALSE(far.depth_passed);
  EXPECT_FALSE(far.written);
  EXPECT_FALSE(far.color.has_value());
  EXPECT_TRUE(far.varyings.empty());  // never interpolated: the test failed first
  ASSERT_TRUE(near.color.has_value());
  EXPECT_EQ(*near.color, traced.color(pixel.x, pixel.y));

  // Tracing changes nothing: the same pixels bit for bit, the same statistics.
  EXPECT_EQ(with, without);
  EXPECT_EQ(traced.image().pixels, plain.image().pixels);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) ASSERT_EQ(traced.depth(x, y), plain.depth(x, y)) << x << ", " << y;
}

// A fragment that fails the depth test is never interpolated, but its trace still shows
// both barycentrics: μ is λ weighted by 1/w (here every w is 1, so μ = λ), not (0, 0, 0).
// trace_coverage (trace_record.hpp) records λ only; μ is set by trace_varyings, after the test.
TEST(Trace, DepthFailedFragmentStillReportsPerspectiveBarycentrics) {
  const auto vertices = two_triangles();
  RenderTarget target(kSize, kSize);
  target.clear();
  PixelTrace trace{.pixel = {8, 9}};
  draw(target, vertices, kSix, RecordingShader{}, {.trace = &trace});
  ASSERT_EQ(trace.fragments.size(), 2u);
  const FragmentTrace& far = trace.fragments[1];
  ASSERT_FALSE(far.depth_passed);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(far.perspective_barycentrics[i], far.screen_barycentrics[i], 1e-6f) << "μ" << i;
}

TEST(Trace, SecondDrawCountsAsDrawOne) {
  const auto vertices = two_triangles();
  RenderTarget target(kSize, kSize);
  target.clear();
  PixelTrace trace{.pixel = {8, 9}};
  draw(target, vertices, std::vector<std::uint32_t>{3, 4, 5}, RecordingShader{}, {.trace = &trace, .label = "far"});
  draw(target, vertices, std::vector<std::uint32_t>{0, 1, 2}, RecordingShader{}, {.trace = &trace, .label = "near"});
  ASSERT_EQ(trace.fragments.size(), 2u);
  EXPECT_EQ(trace.draws, 2);
  EXPECT_EQ(trace.fragments[0].draw, 0);
  EXPECT_EQ(trace.fragments[0].draw_label, "far");
  EXPECT_EQ(trace.fragments[1].draw, 1);
  EXPECT_EQ(trace.fragments[1].draw_label, "near");
  EXPECT_EQ(trace.fragments[1].triangle, 0u);      // the index in its own draw's list
  EXPECT_TRUE(trace.fragments[1].depth_passed);  // nearer than the far one drawn before it
  EXPECT_EQ(*trace.fragments[1].stored_depth, trace.fragments[0].depth);
}

// Checks one traced fragment of an unclipped triangle against this test's own arithmetic.
// The trace may list the vertices in either winding (the submitted order, or the order setup
// rasterizes in), but v_i's clip position, window position, edge (opposite v_i), λ_i and μ_i
// must all be the same vertex's.
void check_geometry(const FragmentTrace& f, const std::array<vec4, 3>& submitted, ivec2 pixel,
                    const std::vector<RecordingShader::Varyings>& seen, const std::array<vec3, 3>& submitted_a,
                    const std::array<vec2, 3>& submitted_b) {
  // Which submitted vertex each traced v_i is, by its clip position.
  std::array<vec4, 3> clip;
  std::array<vec3, 3> a;
  std::array<vec2, 3> b;
  std::set<std::size_t> used;
  for (std::size_t i = 0; i < 3; ++i) {
    std::size_t k = 0;
    while (k < 3 && f.clip[i] != submitted[k]) ++k;
    ASSERT_LT(k, 3u) << "v" << i << "'s clip position is none of the triangle's";
    used.insert(k);
    clip[i] = submitted[k], a[i] = submitted_a[k], b[i] = submitted_b[k];
  }
  ASSERT_EQ(used.size(), 3u) << "the traced clip positions are not the triangle's three vertices";
  std::array<glm::dvec2, 3> w;
  for (std::size_t i = 0; i < 3; ++i) {
    w[i] = window_of(clip[i]);
    // The window position, and its snap to 1/256 pixel (round(window × 256)).
    EXPECT_NEAR(f.window[i].x, w[i].x, 1.0 / 512 + 1e-6) << "v" << i;
    EXPECT_NEAR(f.window[i].y, w[i].y, 1.0 / 512 + 1e-6) << "v" << i;
    EXPECT_EQ(f.fixed[i][0], std::llround(w[i].x * 256)) << "v" << i;
    EXPECT_EQ(f.fixed[i][1], std::llround(w[i].y * 256)) << "v" << i;
    EXPECT_EQ(double(f.window[i].x), double(f.fixed[i][0]) / 256) << "v" << i;
    EXPECT_EQ(double(f.window[i].y), double(f.fixed[i][1]) / 256) << "v" << i;
  }
  // Edge i, opposite vertex i, at the pixel centre, from the snapped vertices: the signed
  // doubled area of (v_{i+1}, v_{i+2}, p), in 1/256² pixel (Pineda's edge function), its sign
  // made that of a covered pixel (positive) whichever the winding.
  const std::int64_t px = std::int64_t(pixel.x) * 256 + 128, py = std::int64_t(pixel.y) * 256 + 128;
  std::int64_t area2 = 0;
  std::array<std::int64_t, 3> edges{};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& p = f.fixed[(i + 1) % 3];
    const auto& q = f.fixed[(i + 2) % 3];
    edges[i] = (q[0] - p[0]) * (py - p[1]) - (q[1] - p[1]) * (px - p[0]);
    area2 += edges[i];
  }
  ASSERT_NE(area2, 0);
  if (area2 < 0) {
    area2 = -area2;
    for (auto& e : edges) e = -e;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_GE(f.edges[i], 0) << "E" << i;
    EXPECT_EQ(f.edges[i], edges[i]) << "E" << i;
  }
  // Screen barycentrics: E_i / 2A, summing to 1, reconstructing the pixel centre.
  const vec3 l = f.screen_barycentrics;
  EXPECT_NEAR(l.x + l.y + l.z, 1.0f, 1e-6f);
  glm::dvec2 centre(0);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(l[int(i)], double(edges[i]) / double(area2), 1e-6) << "λ" << i;
    centre += double(l[int(i)]) * glm::dvec2(f.window[i]);
  }
  EXPECT_NEAR(centre.x, pixel.x + 0.5, 1e-4);
  EXPECT_NEAR(centre.y, pixel.y + 0.5, 1e-4);
  // Perspective-correct weights: (λ_i / w_i) / Σ (λ_j / w_j).
  glm::dvec3 mu(double(l.x) / clip[0].w, double(l.y) / clip[1].w, double(l.z) / clip[2].w);
  mu /= mu.x + mu.y + mu.z;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f.perspective_barycentrics[i], mu[i], 1e-6) << "μ" << i;
  // Depth: z/w interpolated linearly in screen space.
  double depth = 0;
  for (std::size_t i = 0; i < 3; ++i) depth += double(l[int(i)]) * double(clip[i].z) / double(clip[i].w);
  EXPECT_NEAR(f.depth, depth, 1e-6);
  // The varyings: what the shader received, and Σ μ_i a_i by this test's μ.
  ASSERT_EQ(seen.size(), 1u);
  ASSERT_EQ(f.varyings.size(), 2u);
  EXPECT_EQ(f.varyings[0].name, "a");
  EXPECT_EQ(f.varyings[1].name, "b");
  EXPECT_EQ(f.varyings[0].value, (std::vector<float>{seen[0].a.x, seen[0].a.y, seen[0].a.z}));
  EXPECT_EQ(f.varyings[1].value, (std::vector<float>{seen[0].b.x, seen[0].b.y}));
  const glm::dvec3 expect_a = mu.x * glm::dvec3(a[0]) + mu.y * glm::dvec3(a[1]) + mu.z * glm::dvec3(a[2]);
  const glm::dvec2 expect_b = mu.x * glm::dvec2(b[0]) + mu.y * glm::dvec2(b[1]) + mu.z * glm::dvec2(b[2]);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.varyings[0].value[std::size_t(k)], expect_a[k], 1e-5) << "a" << k;
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(f.varyings[1].value[std::size_t(k)], expect_b[k], 1e-5) << "b" << k;
}

// A perspective triangle (w 1, 2.5, 4): NDC-clockwise, so setup keeps the order given.
TEST(Trace, GeometryMatchesIndependentComputation) {
  const std::array<vec4, 3> clip = {at_w(-0.8137f, 0.7021f, 0.3f, 1.0f), at_w(0.7813f, 0.6071f, 0.6f, 2.5f),
                                    at_w(-0.6033f, -0.8917f, 0.8f, 4.0f)};
  const std::array<vec3, 3> a = {vec3(1, 0, 0.5f), vec3(0, 1, 0.25f), vec3(0.2f, 0.3f, 1)};
  const std::array<vec2, 3> b = {vec2(0, 0), vec2(3, 0), vec2(0, 5)};
  const std::vector<ClipVertexIn> v = {{clip[0], a[0], b[0]}, {clip[1], a[1], b[1]}, {clip[2], a[2], b[2]}};
  for (const ivec2 pixel : {ivec2(7, 9), ivec2(12, 14), ivec2(5, 22), ivec2(20, 8)}) {
    SCOPED_TRACE(::testing::Message() << "pixel " << pixel.x << ", " << pixel.y);
    RenderTarget target(kSize, kSize);
    target.clear();
    PixelTrace trace{.pixel = pixel};
    std::vector<RecordingShader::Varyings> seen;
    draw(target, v, std::vector<std::uint32_t>{0, 1, 2}, RecordingShader{.watch = pixel, .seen = &seen},
         {.trace = &trace});
    ASSERT_EQ(trace.fragments.size(), 1u);
    EXPECT_EQ(trace.fragments[0].fan_triangle, 0);
    EXPECT_EQ(trace.fragments[0].clip, clip);  // NDC-clockwise: setup keeps the order given
    check_geometry(trace.fragments[0], clip, pixel, seen, a, b);
  }
}

// The same triangle wound the other way (NDC-counter-clockwise: GL's front face, what a
// closed mesh's visible triangles are). v_i's clip position and its window position must be
// the same vertex. Setup swaps vertices 1 and 2 of such a triangle to rasterize it with a
// positive area; the trace's window, fixed, edges and barycentrics come from the swapped
// Triangle while clip comes from the corners in the submitted order, so v1 and v2 pair one
// vertex's clip position with the other's window position (trace_record.hpp,
// begin_fragment_trace).
TEST(Trace, FrontFacingTrianglePairsEachClipPositionWithItsOwnWindowPosition) {
  const std::array<vec4, 3> clip = {at_w(-0.8137f, 0.7021f, 0.3f, 1.0f), at_w(-0.6033f, -0.8917f, 0.8f, 4.0f),
                                    at_w(0.7813f, 0.6071f, 0.6f, 2.5f)};
  const std::array<vec3, 3> a = {vec3(1, 0, 0.5f), vec3(0.2f, 0.3f, 1), vec3(0, 1, 0.25f)};
  const std::array<vec2, 3> b = {vec2(0, 0), vec2(0, 5), vec2(3, 0)};
  const std::vector<ClipVertexIn> v = {{clip[0], a[0], b[0]}, {clip[1], a[1], b[1]}, {clip[2], a[2], b[2]}};
  const ivec2 pixel{12, 14};
  RenderTarget target(kSize, kSize);
  target.clear();
  PixelTrace trace{.pixel = pixel};
  std::vector<RecordingShader::Varyings> seen;
  draw(target, v, std::vector<std::uint32_t>{0, 1, 2}, RecordingShader{.watch = pixel, .seen = &seen},
       {.trace = &trace});
  ASSERT_EQ(trace.fragments.size(), 1u);
  check_geometry(trace.fragments[0], clip, pixel, seen, a, b);
}

TEST(Trace, ShaderTraceCallsInOrderWithTheirValues) {
  const auto vertices = two_triangles();
  const ivec2 pixel{8, 9};
  RenderTarget target(kSize, kSize);
  target.clear();
  PixelTrace trace{.pixel = pixel};
  std::vector<RecordingShader::Varyings> seen;
  draw(target, vertices, std::vector<std::uint32_t>{0, 1, 2},
       RecordingShader{.watch = pixel, .seen = &seen, .report = true}, {.trace = &trace});
  ASSERT_EQ(trace.fragments.size(), 1u);
  ASSERT_EQ(seen.size(), 1u);
  const auto& s = trace.fragments[0].shader;
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].name, "first");
  EXPECT_EQ(s[0].value, std::vector<float>{8.5f});
  EXPECT_EQ(s[1].name, "second");
  EXPECT_EQ(s[1].value, (std::vector<float>{seen[0].a.x, 2.0f, 9.5f}));
  EXPECT_EQ(s[2].name, "third");
  EXPECT_EQ(s[2].value, (std::vector<float>{seen[0].b.x, seen[0].b.y}));
  EXPECT_EQ(s[3].name, "frame");
  EXPECT_EQ(s[3].value, (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, trace.fragments[0].depth}));  // column by column
}

TEST(Trace, UncoveredPixelHasNoFragments) {
  const auto vertices = two_triangles();
  RenderTarget target(kSize, kSize);
  target.clear();
  PixelTrace trace{.pixel = {30, 30}};  // below the triangles' hypotenuses
  draw(target, vertices, kSix, RecordingShader{}, {.trace = &trace});
  EXPECT_TRUE(trace.fragments.empty());
  EXPECT_EQ(trace.draws, 1);
  EXPECT_THAT(trace.to_text(), ::testing::HasSubstr("pixel (30, 30): 0 fragments in 1 draw"));
}

TEST(Trace, DiscardedFragmentHasNoColourAndIsNotWritten) {
  const auto vertices = two_triangles();
  const ivec2 pixel{8, 9};
  RenderTarget target(kSize, kSize);
  target.clear(vec4(0.125f, 0.25f, 0.5f, 1));
  PixelTrace trace{.pixel = pixel};
  draw(target, vertices, std::vector<std::uint32_t>{0, 1, 2}, RecordingShader{.discard = true, .report = true},
       {.trace = &trace});
  ASSERT_EQ(trace.fragments.size(), 1u);
  const FragmentTrace& f = trace.fragments[0];
  EXPECT_TRUE(f.depth_passed);
  EXPECT_FALSE(f.color.has_value());
  EXPECT_FALSE(f.written);
  EXPECT_EQ(f.varyings.size(), 2u);  // shaded, then discarded
  EXPECT_EQ(f.shader.size(), 4u);
  EXPECT_EQ(target.color(pixel.x, pixel.y), vec4(0.125f, 0.25f, 0.5f, 1));
  EXPECT_EQ(target.depth(pixel.x, pixel.y), 1.0f);
  EXPECT_THAT(trace.to_text(), ::testing::HasSubstr("discarded"));
}

// A triangle whose apex is behind the near plane (z < 0): clipped to a quad, drawn as a fan of
// two triangles. Every pixel's fragment keeps the unclipped clip positions; the pixels of the
// second fan triangle say so.
TEST(Trace, ClippedTriangleTracedWithItsFanTriangle) {
  const std::array<vec4, 3> clip = {vec4(-0.7f, -0.6f, 0.5f, 1), vec4(0.8f, -0.7f, 0.5f, 1), vec4(0.1f, 0.8f, -0.5f, 1)};
  const std::vector<ClipVertexIn> v = {{clip[0], {1, 0, 0}, {0, 0}}, {clip[1], {0, 1, 0}, {1, 0}},
                                       {clip[2], {0, 0, 1}, {0, 1}}};
  const std::vector<std::uint32_t> tri = {0, 1, 2};
  std::set<int> fans;
  int covered = 0;
  std::string text_of_second;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      RenderTarget target(kSize, kSize);
      target.clear();
      PixelTrace trace{.pixel = {x, y}};
      const DrawStats stats = draw(target, v, tri, RecordingShader{}, {.trace = &trace});
      ASSERT_EQ(stats.triangles_clipped, 1u);
      ASSERT_LE(trace.fragments.size(), 1u);
      if (trace.fragments.empty()) continue;
      ++covered;
      const FragmentTrace& f = trace.fragments[0];
      EXPECT_EQ(f.triangle, 0u);
      EXPECT_EQ(f.clip, clip);
      EXPECT_GE(f.depth, 0.0f);  // the clipped part only: no fragment from behind the near plane
      EXPECT_TRUE(f.clipped);
      fans.insert(f.fan_triangle);
      if (f.fan_triangle == 1 && text_of_second.empty()) text_of_second = trace.to_text();
    }
  EXPECT_GT(covered, 50);
  EXPECT_EQ(fans, (std::set<int>{0, 1}));
  EXPECT_THAT(text_of_second, ::testing::HasSubstr("(clipped: fan triangle 1 of the cut polygon)"));
}

TEST(Trace, TextNamesEverySection) {
  const auto vertices = two_triangles();
  RenderTarget target(kSize, kSize);
  target.clear();
  PixelTrace trace{.pixel = {8, 9}};
  draw(target, vertices, kSix, RecordingShader{.report = true}, {.trace = &trace, .label = "pair"});
  const std::string text = trace.to_text();
  for (const char* part : {"pixel (8, 9): 2 fragments in 1 draw", "fragment 0: draw 0 (pair), triangle 0",
                           "fragment 1: draw 0 (pair), triangle 1", "clip (", "window (", "fixed (", "edges E0 ",
                           "barycentrics screen (", "perspective (", "depth 0.25 vs stored 1: passed",
                           ": failed", "varying a = (", "varying b = (", "trace   first = (8.5)", "trace   second",
                           "trace   third", "trace   frame", "color (", ", written"})
    EXPECT_THAT(text, ::testing::HasSubstr(part));
  // The edge values as recorded.
  const FragmentTrace& f = trace.fragments[0];
  EXPECT_THAT(text, ::testing::HasSubstr("edges E0 " + std::to_string(f.edges[0]) + ", E1 " + std::to_string(f.edges[1]) +
                                          ", E2 " + std::to_string(f.edges[2])));
}

std::vector<float> floats_of(const nlohmann::json& j) {
  std::vector<float> v;
  for (const auto& x : j) v.push_back(x.get<float>());
  return v;
}

void expect_values(const nlohmann::json& j, const std::vector<TraceValue>& values) {
  ASSERT_EQ(j.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(j[i]["name"].get<std::string>(), values[i].name);
    EXPECT_EQ(floats_of(j[i]["value"]), values[i].value);
  }
}

TEST(Trace, JsonParsesAndHoldsTheStructsNumbers) {
  const auto vertices = two_triangles();
  RenderTarget target(kSize, kSize);
  target.clear();
  PixelTrace trace{.pixel = {8, 9}};
  draw(target, vertices, kSix, RecordingShader{.report = true}, {.trace = &trace, .label = "pair"});
  ASSERT_EQ(trace.fragments.size(), 2u);
  const nlohmann::json j = nlohmann::json::parse(trace.to_json());
  EXPECT_EQ(j["pixel"], (nlohmann::json{8, 9}));
  EXPECT_EQ(j["draws"].get<int>(), 1);
  ASSERT_EQ(j["fragments"].size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    SCOPED_TRACE(::testing::Message() << "fragment " << k);
    const FragmentTrace& f = trace.fragments[k];
    const nlohmann::json& o = j["fragments"][k];
    EXPECT_EQ(o["draw"].get<int>(), f.draw);
    EXPECT_EQ(o["draw_label"].get<std::string>(), "pair");
    EXPECT_EQ(o["triangle"].get<std::uint64_t>(), f.triangle);
    EXPECT_EQ(o["fan_triangle"].get<int>(), f.fan_triangle);
    ASSERT_EQ(o["vertices"].size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const nlohmann::json& v = o["vertices"][i];
      EXPECT_EQ(floats_of(v["clip"]), (std::vector<float>{f.clip[i].x, f.clip[i].y, f.clip[i].z, f.clip[i].w}));
      EXPECT_EQ(floats_of(v["window"]), (std::vector<float>{f.window[i].x, f.window[i].y}));
      EXPECT_EQ(v["fixed"][0].get<std::int64_t>(), f.fixed[i][0]);
      EXPECT_EQ(v["fixed"][1].get<std::int64_t>(), f.fixed[i][1]);
      EXPECT_EQ(o["edges"][i].get<std::int64_t>(), f.edges[i]);
      EXPECT_EQ(o["screen_barycentrics"][i].get<float>(), f.screen_barycentrics[int(i)]);
      EXPECT_EQ(o["perspective_barycentrics"][i].get<float>(), f.perspective_barycentrics[int(i)]);
    }
    EXPECT_EQ(o["depth"].get<float>(), f.depth);
    ASSERT_TRUE(f.stored_depth);
    EXPECT_EQ(o["stored_depth"].get<float>(), *f.stored_depth);
    EXPECT_EQ(o["depth_passed"].get<bool>(), f.depth_passed);
    EXPECT_EQ(o["written"].get<bool>(), f.written);
    expect_values(o["varyings"], f.varyings);
    expect_values(o["shader"], f.shader);
    if (f.color)
      EXPECT_EQ(floats_of(o["color"]), (std::vector<float>{f.color->x, f.color->y, f.color->z, f.color->w}));
    else
      EXPECT_TRUE(o["color"].is_null());
  }
  EXPECT_TRUE(j["fragments"][1]["color"].is_null());  // the far one failed the depth test
  EXPECT_EQ(j["fragments"][0]["shader"].size(), 4u);
}

TEST(Trace, TraceWithoutActiveTraceRecordsNothingAndAllocatesNothing) {
  ASSERT_EQ(detail::active_fragment_trace, nullptr);
  EXPECT_FALSE(tracing());
  const long before = g_allocations.load();
  float sum = 0;
  for (int i = 0; i < 10000; ++i) {
    trace("scalar", float(i));
    trace("vector", vec3(float(i), 1, 2));
    trace("vector4", vec4(float(i)));
    trace("frame", mat3(float(i)));
    sum += float(i);
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after, before) << "trace() allocated with no trace active";
  EXPECT_GT(sum, 0.0f);
  const PixelTrace fresh;
  EXPECT_TRUE(fresh.fragments.empty());
  EXPECT_EQ(fresh.draws, 0);

  // The allocation counter does count (so the zero above means something).
  const long start = g_allocations.load();
  auto* p = new std::vector<float>(100);
  EXPECT_GE(g_allocations.load() - start, 2);
  delete p;
}

TEST(Trace, ActiveTraceIsClearedAfterADrawAndWhenTheShaderThrows) {
  const auto vertices = two_triangles();
  const ivec2 pixel{8, 9};
  RenderTarget target(kSize, kSize);
  target.clear();
  PixelTrace trace{.pixel = pixel};
  draw(target, vertices, kSix, RecordingShader{.report = true}, {.trace = &trace});
  EXPECT_EQ(detail::active_fragment_trace, nullptr);
  EXPECT_FALSE(tracing());
  const std::size_t recorded = trace.fragments[0].shader.size();
  glass::trace("after", 1.0f);  // nothing lands in the finished trace
  EXPECT_EQ(trace.fragments[0].shader.size(), recorded);

  PixelTrace thrown{.pixel = pixel};
  target.clear();
  EXPECT_THROW(draw(target, vertices, kSix, RecordingShader{.watch = pixel, .throw_at_watch = true},
                    {.trace = &thrown}),
               std::runtime_error);
  EXPECT_EQ(detail::active_fragment_trace, nullptr);
  EXPECT_FALSE(tracing());
}

// Only the traced pixel's fragment sees an active trace.
struct TracingProbeShader {
  struct Varyings {
    float unused;
  };
  int* active = nullptr;
  int* inactive = nullptr;
  VertexOut<Varyings> vertex(const ClipVertexIn& v) const { return {v.clip, {0}}; }
  std::optional<vec4> fragment(const Fragment<Varyings>&) const {
    ++*(tracing() ? active : inactive);
    return vec4(1);
  }
};

TEST(Trace, OnlyTheTracedPixelIsTraced) {
  const auto vertices = two_triangles();
  RenderTarget target(kSize, kSize);
  target.clear();
  PixelTrace trace{.pixel = {8, 9}};
  int active = 0, inactive = 0;
  draw(target, vertices, std::vector<std::uint32_t>{0, 1, 2}, TracingProbeShader{&active, &inactive},
       {.trace = &trace});
  EXPECT_EQ(active, 1);
  EXPECT_GT(inactive, 100);
}

// A quad textured with a 4x4 texture of distinct texels, drawn by render() unlit: the
// sampler reports the uv, the level of detail and the four bilinear texels with weights.
Scene textured_quad_scene(std::shared_ptr<const Texture> texture) {
  Scene scene;
  scene.settings.width = 64, scene.settings.height = 48;
  scene.camera.eye = {0.1f, -0.05f, 3};
  scene.camera.target = {0.1f, -0.05f, 0};
  SceneObject quad{.name = "quad", .mesh = ShapeQuad{}};
  quad.material.shading = ShadingModel::unlit;
  quad.material.material.diffuse = vec3(1);
  quad.material.base_color = TextureSlot{.texture = std::move(texture)};
  scene.objects.push_back(quad);
  return scene;
}

TEST(Trace, SamplerReportsBilinearTexelsWhoseWeightedSumIsTheSample) {
  Image picture(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) picture.at(x, y) = vec4(float(x) / 4 + 0.05f, float(y) / 4 + 0.1f, float(x * y) / 16, 1);
  const auto texture = std::make_shared<const Texture>(picture);
  const Scene scene = textured_quad_scene(texture);
  for (const ivec2 pixel : {ivec2(29, 20), ivec2(40, 30), ivec2(23, 13)}) {
    SCOPED_TRACE(::testing::Message() << "pixel " << pixel.x << ", " << pixel.y);
    const RenderResult r = render(scene, {.trace_pixel = pixel});
    const RenderResult untraced = render(scene);
    EXPECT_EQ(r.image.pixels, untraced.image.pixels);
    EXPECT_EQ(r.stats, untraced.stats);
    ASSERT_TRUE(r.trace);
    ASSERT_EQ(r.trace->fragments.size(), 1u) << r.trace->to_text();
    const FragmentTrace& f = r.trace->fragments[0];
    EXPECT_EQ(f.draw_label, "quad");
    ASSERT_EQ(f.varyings.size(), 1u);
    EXPECT_EQ(f.varyings[0].name, "uv");
    std::vector<std::string> names;
    for (const TraceValue& v : f.shader) names.push_back(v.name);
    ASSERT_EQ(names, (std::vector<std::string>{"sample.uv", "sample.lod", "texel", "texel", "texel", "texel",
                                                "base_color"}));
    const vec2 uv(f.shader[0].value[0], f.shader[0].value[1]);
    EXPECT_EQ(f.shader[0].value, f.varyings[0].value);  // the sample is at the interpolated uv
    EXPECT_LE(f.shader[1].value[0], 0.0f);  // a texel spans several pixels: magnified
    // The four texels: GL's bilinear filter (equation 8.10), i0 = floor(u·w − ½), weights from the fractions.
    const double x = double(uv.x) * 4 - 0.5, y = double(uv.y) * 4 - 0.5;
    const int i0 = int(std::floor(x)), j0 = int(std::floor(y));
    const double fx = x - i0, fy = y - j0;
    const int di[4] = {0, 1, 0, 1}, dj[4] = {0, 0, 1, 1};
    const double weights[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
    double weight_sum = 0;
    glm::dvec4 sum(0);
    for (int k = 0; k < 4; ++k) {
      const std::vector<float>& t = f.shader[std::size_t(2 + k)].value;
      ASSERT_EQ(t.size(), 9u);
      EXPECT_EQ(t[0], 4.0f);
      EXPECT_EQ(t[1], 4.0f);
      const int i = (i0 + di[k] + 4) % 4, j = (j0 + dj[k] + 4) % 4;  // repeat wrapping
      EXPECT_EQ(t[2], float(i)) << "texel " << k;
      EXPECT_EQ(t[3], float(j)) << "texel " << k;
      EXPECT_NEAR(t[4], weights[k], 1e-5) << "texel " << k;
      const vec4 stored = texture->texel(i, j);
      EXPECT_EQ(vec4(t[5], t[6], t[7], t[8]), stored) << "texel " << k;
      weight_sum += t[4];
      sum += double(t[4]) * glm::dvec4(t[5], t[6], t[7], t[8]);
    }
    EXPECT_NEAR(weight_sum, 1.0, 1e-6);
    const std::vector<float>& base = f.shader[6].value;
    ASSERT_EQ(base.size(), 4u);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(sum[c], base[std::size_t(c)], 1e-6) << "channel " << c;
    // Unlit: diffuse 1 × the texel is the colour.
    ASSERT_TRUE(f.color);
    EXPECT_EQ(vec3(*f.color), vec3(base[0], base[1], base[2]));
    EXPECT_EQ(*f.color, r.image.at(pixel.x, pixel.y));
  }
}

TEST(Trace, NearestSampleReportsOneTexelOfWeightOne) {
  Image picture(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) picture.at(x, y) = vec4(float(x) / 4 + 0.05f, float(y) / 4 + 0.1f, 0.5f, 1);
  const auto texture = std::make_shared<const Texture>(picture);
  Scene scene = textured_quad_scene(texture);
  scene.objects[0].material.base_color->sampler.mag_filter = Filter::nearest;
  const RenderResult r = render(scene, {.trace_pixel = ivec2(29, 20)});
  ASSERT_EQ(r.trace->fragments.size(), 1u);
  const auto& s = r.trace->fragments[0].shader;
  ASSERT_EQ(s.size(), 4u);  // sample.uv, sample.lod, texel, base_color
  EXPECT_EQ(s[2].name, "texel");
  const vec2 uv(s[0].value[0], s[0].value[1]);
  EXPECT_EQ(s[2].value[2], std::floor(uv.x * 4));
  EXPECT_EQ(s[2].value[3], std::floor(uv.y * 4));
  EXPECT_EQ(s[2].value[4], 1.0f);
  EXPECT_EQ(std::vector<float>(s[2].value.begin() + 5, s[2].value.end()), s[3].value);
}

// Minified with trilinear filtering: four texels of level d = floor(λ) and four of d + 1, each
// with its weight within its level; blended by the fraction of λ (GL 4.6, equation 8.27), they
// give the sample: the trace holds everything needed to redo it.
TEST(Trace, TrilinearSampleIsReconstructedFromTheTracedTexelsAndLod) {
  Image picture(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      picture.at(x, y) = vec4(float(x % 7) / 7, float(y % 5) / 5, float((x * y) % 11) / 11, 1);
  Scene scene = textured_quad_scene(std::make_shared<const Texture>(picture));
  scene.objects[0].material.base_color->sampler.mip_filter = MipFilter::linear;
  scene.camera.eye = {0.1f, -0.05f, 14};  // the quad about 8 pixels across: 64 texels minified
  const RenderResult r = render(scene, {.trace_pixel = ivec2(33, 24)});
  ASSERT_EQ(r.trace->fragments.size(), 1u);
  const auto& s = r.trace->fragments[0].shader;
  ASSERT_EQ(s.size(), 11u) << r.trace->to_text();
  const float lod = s[1].value[0];
  ASSERT_GT(lod, 1.0f);
  const int d = int(std::floor(lod));
  const double frac = double(lod) - d;
  // Which level a texel is from: its level's width (the first value).
  glm::dvec4 sum(0);
  double weights[2] = {0, 0};
  int per_level[2] = {0, 0};
  for (int k = 0; k < 8; ++k) {
    const std::vector<float>& t = s[std::size_t(2 + k)].value;
    ASSERT_EQ(s[std::size_t(2 + k)].name, "texel");
    ASSERT_TRUE(t[0] == float(64 >> d) || t[0] == float(64 >> (d + 1))) << "texel " << k << " of width " << t[0];
    const int upper = t[0] == float(64 >> d) ? 0 : 1;
    ++per_level[upper];
    weights[upper] += t[4];
    sum += (upper == 0 ? 1 - frac : frac) * double(t[4]) * glm::dvec4(t[5], t[6], t[7], t[8]);
  }
  EXPECT_EQ(per_level[0], 4);
  EXPECT_EQ(per_level[1], 4);
  EXPECT_NEAR(weights[0], 1.0, 1e-6);
  EXPECT_NEAR(weights[1], 1.0, 1e-6);
  EXPECT_EQ(s[10].name, "base_color");
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(sum[c], s[10].value[std::size_t(c)], 1e-5) << "channel " << c;
}

// The same trace reads finer level first: level d's four texels, then level d + 1's. minify()
// (sampler.cpp) filters both levels as the two operands of one `+`, whose evaluation order
// C++ leaves unspecified: g++ filters (and traces) level d + 1 first, so the order of the
// texels in a trace depends on the compiler.
TEST(Trace, TrilinearTexelsListedFinerLevelFirst) {
  Image picture(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) picture.at(x, y) = vec4(float(x % 7) / 7, float(y % 5) / 5, 0.5f, 1);
  Scene scene = textured_quad_scene(std::make_shared<const Texture>(picture));
  scene.objects[0].material.base_color->sampler.mip_filter = MipFilter::linear;
  scene.camera.eye = {0.1f, -0.05f, 14};
  const RenderResult r = render(scene, {.trace_pixel = ivec2(33, 24)});
  ASSERT_EQ(r.trace->fragments.size(), 1u);
  const auto& s = r.trace->fragments[0].shader;
  ASSERT_EQ(s.size(), 11u);
  const int d = int(std::floor(s[1].value[0]));
  for (int k = 0; k < 8; ++k)
    EXPECT_EQ(s[std::size_t(2 + k)].value[0], float(64 >> (d + k / 4))) << "texel " << k;
}

TEST(Trace, NormalMappedRenderReportsTheTangentFrameAndTheMappedNormal) {
  Scene scene;
  scene.settings.width = 48, scene.settings.height = 48;
  scene.lights.ambient = vec3(0.1f);
  scene.lights.points.push_back({.position = {2, 2, 3}});
  SceneObject ball{.name = "ball", .mesh = ShapeSphere{.segments = 24, .rings = 12}};
  ball.material.shading = ShadingModel::normal_mapped;
  Image bumps(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) bumps.at(x, y) = vec4(vec3(0.5f + 0.4f * std::sin(float(x + 2 * y))), 1);
  ball.material.normal_map = TextureSlot{.texture = std::make_shared<const Texture>(Texture(height_to_normal_map(bumps, 2.0f)))};
  scene.objects.push_back(ball);

  const RenderResult r = render(scene, {.trace_pixel = ivec2(26, 21)});
  ASSERT_TRUE(r.trace);
  // The sphere's front, then its back (no culling), which fails the depth test.
  ASSERT_EQ(r.trace->fragments.size(), 2u) << r.trace->to_text();
  EXPECT_FALSE(r.trace->fragments[1].depth_passed);
  EXPECT_TRUE(r.trace->fragments[1].shader.empty());
  const FragmentTrace& f = r.trace->fragments[0];
  ASSERT_TRUE(f.written);
  const auto find = [&](const std::vector<TraceValue>& values, const std::string& name) -> vec3 {
    for (const TraceValue& v : values)
      if (v.name == name && v.value.size() >= 3) return vec3(v.value[0], v.value[1], v.value[2]);
    ADD_FAILURE() << "no " << name << " in the trace:\n" << r.trace->to_text();
    return vec3(0);
  };
  const vec3 t = find(f.shader, "T"), b = find(f.shader, "B"), n = find(f.shader, "N");
  const vec3 mapped = find(f.shader, "normal_map.normal"), shading = find(f.shader, "n");
  const vec3 normal = find(f.varyings, "normal");
  EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(mapped), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(t, n), 0.0f, 1e-5f);
  const vec3 expect_n = glm::normalize(normal);  // N: the interpolated normal, renormalised
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(n[c], expect_n[c], 1e-5f);
  const vec3 expect = t * mapped.x + b * mapped.y + n * mapped.z;  // TBN · mapped
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(shading[c], expect[c], 1e-5f);
  EXPECT_GT(n.z, 0.5f);  // the sphere's front, seen from +z
}

TEST(Trace, WithoutADepthBufferNoDepthTestIsRecorded) {
  Scene scene = textured_quad_scene(std::make_shared<const Texture>(Image(2, 2, vec4(0.5f))));
  scene.settings.depth_test = false;
  const RenderResult r = render(scene, {.trace_pixel = ivec2(29, 20)});
  ASSERT_EQ(r.trace->fragments.size(), 1u);
  EXPECT_FALSE(r.trace->fragments[0].stored_depth.has_value());
  EXPECT_TRUE(r.trace->fragments[0].depth_passed);
  EXPECT_TRUE(r.trace->fragments[0].written);
  EXPECT_THAT(r.trace->to_text(), ::testing::HasSubstr("(no depth test)"));
  EXPECT_TRUE(nlohmann::json::parse(r.trace->to_json())["fragments"][0]["stored_depth"].is_null());
}

TEST(Trace, RenderRejectsATracedPixelOutsideTheImage) {
  const Scene scene = textured_quad_scene(std::make_shared<const Texture>(Image(2, 2)));
  EXPECT_THAT(testing::error_of([&] { render(scene, {.trace_pixel = ivec2(64, 3)}); }),
              ::testing::HasSubstr("traced pixel (64, 3) is outside the 64x48 image"));
  EXPECT_THAT(testing::error_of([&] { render(scene, {.samples = 4, .trace_pixel = ivec2(3, 3)}); }),
              ::testing::HasSubstr("a pixel trace follows one sample per pixel"));
}

}  // namespace
}  // namespace glass
