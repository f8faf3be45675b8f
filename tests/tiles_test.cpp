// rasterizer/pipeline/tiles: the image does not depend on the thread count or the tile size.
// Every comparison here is bit for bit (colour and depth buffers as raw floats, DrawStats,
// SimulationCounters, pixel traces), against the single-threaded mode (threads = 1).
#include <cstring>
#include <random>

#include "hard_cases.hpp"
#include "test_util.hpp"

namespace {

using namespace hard_cases_scene;

using glass::DrawOptions;
using glass::RenderTarget;
using glass::vec2;
using glass::vec3;
using glass::vec4;

struct Result {
  std::vector<float> color, depth;
  glass::DrawStats stats;
  glass::SimulationCounters counters;
  std::string trace;
};

constexpr int kWidth = 160, kHeight = 120;

Result draw(const Scene& s, DrawOptions options, int threads, int tile_size, glass::ivec2 traced = {37, 61}) {
  RenderTarget target(kWidth, kHeight);
  target.clear(vec4(0, 0, 0, 1), options.depth_compare == glass::CompareOp::greater ? 0.0f : 1.0f);
  glass::PixelTrace trace{.pixel = traced};
  options.threads = threads;
  options.tile_size = tile_size;
  options.trace = &trace;
  const glass::SimulationCounters before = glass::counters();
  Result r;
  r.stats = glass::draw(target, std::span<const Vertex>(s.vertices), std::span<const std::uint32_t>(s.indices),
                        HardCaseShader{}, options);
  r.counters = glass::counters() - before;
  r.trace = trace.to_text();
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const vec4 c = target.color(x, y);
      r.color.insert(r.color.end(), {c.r, c.g, c.b, c.a});
      r.depth.push_back(target.depth(x, y));
    }
  return r;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

bool same_image(const glass::Image& a, const glass::Image& b) {
  if (a.width != b.width || a.height != b.height) return false;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (std::memcmp(&a.at(x, y), &b.at(x, y), sizeof(vec4)) != 0) return false;
  return true;
}

void expect_identical(const Result& a, const Result& b) {
  EXPECT_TRUE(same_bits(a.color, b.color)) << "colour differs";
  EXPECT_TRUE(same_bits(a.depth, b.depth)) << "depth differs";
  EXPECT_EQ(a.stats, b.stats);
  EXPECT_EQ(a.counters, b.counters);
  EXPECT_EQ(a.trace, b.trace);
}

struct Case {
  const char* name;
  DrawOptions options;
};

const Case kCases[] = {
    {"less", {}},
    {"less_equal: the last of equal depths wins", {.depth_compare = glass::CompareOp::less_equal}},
    {"greater, back faces culled", {.cull = glass::Cull::back, .depth_compare = glass::CompareOp::greater}},
    {"no depth write", {.depth_write = false}},
    {"no depth test: submission order alone", {.depth_test = false}},
    {"viewport and scissor off the origin",
     {.viewport = glass::Rect{-17, 9, 150, 131}, .scissor = glass::Rect{5, 3, 141, 100}}},
    // No pixel to write (found by fuzz/: the tile grid of an empty rectangle had a negative size).
    {"a scissor outside the target", {.scissor = glass::Rect{500, 500, 600, 600}}},
};

// (threads, tile size) pairs: for the first case every thread count from 2 to 16 and tile
// sizes from 4 (a few pixels: most triangles in many bins) to one tile for the whole target;
// for the others a spread of both.
std::vector<std::pair<int, int>> configurations(bool all) {
  std::vector<std::pair<int, int>> c;
  if (all) {
    for (int threads = 2; threads <= 16; ++threads) c.emplace_back(threads, 64);
    for (const int tile : {4, 8, 13, 100, 4096}) c.emplace_back(2, tile), c.emplace_back(3, tile);
  } else {
    c = {{2, 4}, {3, 13}, {4, 64}, {16, 100}, {7, 4096}};
  }
  return c;
}

TEST(Tiles, EveryThreadCountAndTileSizeGivesTheSameImage) {
  const unsigned seed = 8;
  const Scene scene = hard_cases(seed);
  ASSERT_GT(scene.indices.size() / 3, 2 * glass::kChunkTriangles);
  for (const Case& c : kCases) {
    SCOPED_TRACE(std::string(c.name) + ", seed " + std::to_string(seed));
    const Result reference = draw(scene, c.options, 1, 64);
    EXPECT_GT(reference.stats.triangles_clipped, 0u);
    if (c.options.scissor && c.options.scissor->x0 >= kWidth) {
      EXPECT_EQ(reference.stats.fragments_generated, 0u);
    } else {
      EXPECT_GT(reference.stats.fragments_discarded, 0u);
      EXPECT_GT(reference.stats.fragments_shaded, reference.stats.fragments_discarded);
      EXPECT_NE(reference.trace.find("fragment 3"), std::string::npos) << "the traced pixel has several fragments";
    }
    for (const auto& [threads, tile] : configurations(&c == &kCases[0])) {
      SCOPED_TRACE("threads " + std::to_string(threads) + ", tile " + std::to_string(tile));
      expect_identical(reference, draw(scene, c.options, threads, tile));
    }
  }
}

TEST(Tiles, TheScanlineRasterizerGivesTheSameImage) {
  const Scene scene = hard_cases(9);
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    DrawOptions scanline = c.options;
    scanline.rasterizer = glass::Rasterizer::scanline;
    const Result reference = draw(scene, c.options, 1, 64);
    expect_identical(reference, draw(scene, scanline, 1, 64));
    expect_identical(reference, draw(scene, scanline, 3, 16));
  }
}

TEST(Tiles, ADrawOfManyBatchesGivesTheSameImage) {
  // More than kBatchTriangles input triangles: batches are binned and drawn one after the
  // other, and a pixel's fragments from different batches still arrive in order.
  Scene s;
  const int n = 200;  // a 200 x 200 grid of quads, drawn twice (the second coplanar, other colour)
  for (int pass = 0; pass < 2; ++pass)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto v = [&](int a, int b) {
          const float x = -1 + 2.0f * float(a) / n, y = -1 + 2.0f * float(b) / n;
          return Vertex{vec4(x, y, 0.25f + 0.5f * float(a + b) / (2 * n), 1), vec3(float(pass), 0.5f, 0.25f),
                        vec2(float(a) / n, float(b) / n)};
        };
        const std::uint32_t base = std::uint32_t(s.vertices.size());
        for (const Vertex& vert : {v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)}) s.vertices.push_back(vert);
        s.indices.insert(s.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      }
  ASSERT_GT(s.indices.size() / 3, 2 * glass::kBatchTriangles);
  for (const Case& c : {kCases[0], kCases[1]}) {
    SCOPED_TRACE(c.name);
    const Result reference = draw(s, c.options, 1, 64, {80, 60});
    EXPECT_EQ(reference.stats.triangles_in, 4u * n * n);
    expect_identical(reference, draw(s, c.options, 2, 32, {80, 60}));
    expect_identical(reference, draw(s, c.options, 5, 7, {80, 60}));
  }
}

TEST(Tiles, RenderGivesTheSameImageStatsAndCountersForAnyThreadCount) {
  // The showcase: textures, mipmaps, normal maps, every shading model; counters made on the
  // helper threads (texels, lighting) are added back into the caller's.
  const glass::Scene scene = glass::showcase_scene();
  glass::RenderOptions options;
  options.width = 240, options.height = 135;
  options.threads = 1;
  glass::render(scene, options);  // the first render builds the showcase's mip chains, which later ones reuse
  const glass::RenderResult one = glass::render(scene, options);
  EXPECT_GT(one.counters.texels_fetched, 0u);
  EXPECT_GT(one.counters.lighting_evaluations, 0u);
  for (const int threads : {2, 5, 16}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    options.threads = threads;
    const glass::RenderResult many = glass::render(scene, options);
    EXPECT_TRUE(same_image(one.image, many.image));
    EXPECT_EQ(one.stats, many.stats);
    EXPECT_EQ(one.counters, many.counters);
  }
}

TEST(Tiles, OptionsOutOfRangeAreErrorsNamingTheValue) {
  const Scene scene = hard_cases(1);
  EXPECT_THROW(
      {
        try {
          draw(scene, {}, -1, 64);
        } catch (const glass::Error& e) {
          EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
          throw;
        }
      },
      glass::Error);
  EXPECT_THROW(draw(scene, {}, glass::kMaxThreads + 1, 64), glass::Error);
  EXPECT_THROW(
      {
        try {
          draw(scene, {}, 2, 3);
        } catch (const glass::Error& e) {
          EXPECT_NE(std::string(e.what()).find("tile_size 3"), std::string::npos) << e.what();
          throw;
        }
      },
      glass::Error);
  EXPECT_GE(glass::resolve_threads(0), 1);
  EXPECT_EQ(glass::resolve_threads(5), 5);
}

// tile_size 4 on 2048x2048 pixels would be 262,144 tiles (a bin each per chunk): refused,
// with the smallest tile size that fits; 1024x1024 at 4 (65,536 tiles) draws. The
// single-threaded mode has no tiles, so it does not care.
TEST(Tiles, TooManyTilesAreAnErrorNamingATileSizeThatFits) {
  const glass::Mesh quad = glass::make_quad();
  struct White {
    struct Varyings {};
    glass::VertexOut<Varyings> vertex(const glass::MeshVertex& v) const { return {glass::vec4(v.position, 1), {}}; }
    std::optional<glass::vec4> fragment(const glass::Fragment<Varyings>&) const { return glass::vec4(1); }
  };
  RenderTarget big(2048, 2048);
  try {
    glass::draw(big, quad, White{}, {.threads = 2, .tile_size = 4});
    ADD_FAILURE() << "262,144 tiles accepted";
  } catch (const glass::Error& e) {
    EXPECT_NE(std::string(e.what()).find("tile_size 4 cuts the 2048x2048 pixels into 262144 tiles"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("at least 8"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(glass::draw(big, quad, White{}, {.threads = 2, .tile_size = 8}));
  EXPECT_NO_THROW(glass::draw(big, quad, White{}, {.threads = 1, .tile_size = 4}));
  RenderTarget square(1024, 1024);
  EXPECT_NO_THROW(glass::draw(square, quad, White{}, {.threads = 2, .tile_size = 4}));
  EXPECT_EQ(square.color(512, 512), glass::vec4(1));
}

TEST(Tiles, AnExceptionInAShaderOnAHelperThreadReachesTheCaller) {
  struct Throwing {
    struct Varyings {};
    glass::VertexOut<Varyings> vertex(const Vertex& v) const { return {v.clip, {}}; }
    std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const {
      if (f.pixel.x > kWidth / 2) throw glass::Error("shader: pixel " + std::to_string(f.pixel.x));
      return vec4(1);
    }
  };
  const Scene scene = hard_cases(2);
  RenderTarget target(kWidth, kHeight);
  EXPECT_THROW(glass::draw(target, std::span<const Vertex>(scene.vertices),
                           std::span<const std::uint32_t>(scene.indices), Throwing{}, DrawOptions{.threads = 4}),
               glass::Error);
  // The pool is still usable afterwards.
  const Result reference = draw(scene, {}, 1, 64);
  expect_identical(reference, draw(scene, {}, 4, 64));
}

}  // namespace
