// rasterizer/texture/sampler and texture: the v convention, nearest and bilinear, wrap modes;
// then, against hand-computed values: every wrap mode at texel centres, edges, corners,
// negative, large and non-finite coordinates; the level of detail (footprint, bias,
// clamps, non-finite derivatives); trilinear and GL's nearest-level rule; anisotropic
// probes; and the 2x2-quad derivatives texture_grad is fed, through glass::draw.
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::vec2;
using glass::vec4;
using glass::Wrap;

// A 4x2 picture, rows top to bottom as in a file: the top row reads 0..3, the bottom 10..13
// (in the red channel), so texel (i, j) with j from the bottom is 10 + i for j = 0.
glass::Texture make_texture() {
  glass::Image picture(4, 2);
  for (int i = 0; i < 4; ++i) {
    picture.at(i, 0) = vec4(float(i), 0, 0, 1);
    picture.at(i, 1) = vec4(float(10 + i), 0, 0, 1);
  }
  return glass::Texture(picture);
}

float nearest(vec2 uv, Wrap w = Wrap::repeat) { return glass::sample_nearest(make_texture(), uv, w, w).r; }
float bilinear(vec2 uv, Wrap w = Wrap::repeat) { return glass::sample_bilinear(make_texture(), uv, w, w).r; }

// Texel centre (i + 0.5) / 4, (j + 0.5) / 2.
vec2 centre(int i, int j) { return {(float(i) + 0.5f) / 4.0f, (float(j) + 0.5f) / 2.0f}; }

TEST(Texture, VZeroIsTheBottomOfThePicture) {
  const glass::Texture t = make_texture();
  EXPECT_EQ(t.texel(0, 0).r, 10.0f);  // bottom-left of the picture
  EXPECT_EQ(t.texel(3, 1).r, 3.0f);   // top-right
}

TEST(SampleNearest, TexelCentresAndEdgesGiveThatTexel) {
  for (Wrap w : {Wrap::repeat, Wrap::clamp_to_edge}) {
    EXPECT_EQ(nearest(centre(0, 0), w), 10.0f);
    EXPECT_EQ(nearest(centre(2, 1), w), 2.0f);
    EXPECT_EQ(nearest({0.25f, 0.0f}, w), 11.0f);  // the left edge of texel 1 belongs to it
    EXPECT_EQ(nearest({0.0f, 0.5f}, w), 0.0f);    // lower-left corner of the top-left texel
  }
}

TEST(SampleNearest, RepeatWrapsNegativeAndLargeCoordinates) {
  EXPECT_EQ(nearest({-0.875f, 0.25f}), 10.0f);     // ≡ u = 0.125
  EXPECT_EQ(nearest({-0.125f, 0.25f}), 13.0f);     // ≡ u = 0.875
  EXPECT_EQ(nearest({1.0f, 0.25f}), 10.0f);        // u = 1 is u = 0 again
  EXPECT_EQ(nearest({1e6f + 0.625f, 0.25f}), 12.0f);
  EXPECT_EQ(nearest({0.625f, -1e6f + 0.75f}), 2.0f);
}

TEST(SampleNearest, ClampToEdgeHoldsTheBorderTexels) {
  EXPECT_EQ(nearest({-5.0f, 0.25f}, Wrap::clamp_to_edge), 10.0f);
  EXPECT_EQ(nearest({1.0f, 0.25f}, Wrap::clamp_to_edge), 13.0f);
  EXPECT_EQ(nearest({1e30f, 1e30f}, Wrap::clamp_to_edge), 3.0f);
}

TEST(SampleBilinear, TexelCentresAreExact) {
  for (Wrap w : {Wrap::repeat, Wrap::clamp_to_edge})
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i) EXPECT_EQ(bilinear(centre(i, j), w), make_texture().texel(i, j).r) << i << "," << j;
}

TEST(SampleBilinear, BetweenCentresIsTheWeightedAverage) {
  EXPECT_EQ(bilinear({0.25f, 0.25f}), 10.5f);             // halfway between texels 0 and 1 of the bottom row
  EXPECT_EQ(bilinear({0.3125f, 0.25f}), 10.75f);          // a quarter texel on
  EXPECT_EQ(bilinear({0.125f, 0.5f}), (10.0f + 0.0f) / 2);  // halfway between the rows
}

TEST(SampleBilinear, RepeatBlendsAcrossTheSeam) {
  EXPECT_EQ(bilinear({0.0f, 0.25f}), (13.0f + 10.0f) / 2);    // left edge: last and first column
  EXPECT_EQ(bilinear({-1.0f, 0.25f}), (13.0f + 10.0f) / 2);
  EXPECT_NEAR(bilinear({1e6f + 0.25f, 0.25f}), 10.5f, 1e-2f);  // u's fraction keeps ~1/16 texel of precision here
}

TEST(SampleBilinear, ClampToEdgeDoesNotBlendAcrossTheSeam) {
  EXPECT_EQ(bilinear({0.0f, 0.25f}, Wrap::clamp_to_edge), 10.0f);
  EXPECT_EQ(bilinear({1.0f, 0.25f}, Wrap::clamp_to_edge), 13.0f);
  EXPECT_EQ(bilinear({-7.0f, 1e9f}, Wrap::clamp_to_edge), 0.0f);
}

TEST(Sample, NonFiniteCoordinatesGiveAFiniteTexel) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  for (Wrap w : {Wrap::repeat, Wrap::clamp_to_edge})
    for (vec2 uv : {vec2(nan, 0.25f), vec2(inf, -inf), vec2(nan, nan)}) {
      EXPECT_TRUE(std::isfinite(nearest(uv, w)));
      EXPECT_TRUE(std::isfinite(bilinear(uv, w)));
    }
}

TEST(Sample, TextureUsesTheMagnificationFilter) {
  const glass::Texture t = make_texture();
  glass::Sampler2D s{&t, {}};
  EXPECT_EQ(glass::texture2D(s, {0.25f, 0.25f}).r, 10.5f);  // default: linear
  s.state.mag_filter = glass::Filter::nearest;
  EXPECT_EQ(glass::texture(s, {0.25f, 0.25f}).r, 11.0f);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Every wrap mode, exactly, on a hand-made 4x2 level (row 0 at v = 0): texel (i, j) holds
// 2^(i + 4j) in red and its negative in green, so every bilinear blend of texels and the
// border colour (256 in red) is a distinct sum of powers of two, exact in float.

namespace {

using glass::vec2;
using glass::vec4;
using glass::Wrap;

constexpr Wrap kWraps[4] = {Wrap::repeat, Wrap::mirrored_repeat, Wrap::clamp_to_edge, Wrap::clamp_to_border};
const char* name(Wrap w) {
  switch (w) {
    case Wrap::repeat: return "repeat";
    case Wrap::mirrored_repeat: return "mirrored_repeat";
    case Wrap::clamp_to_edge: return "clamp_to_edge";
    case Wrap::clamp_to_border: return "clamp_to_border";
  }
  return "?";
}

constexpr int kBorder = -1;  // in the tables below: the border colour, not a texel
const vec4 kBorderColor(256, -256, 0, 0);

vec4 T(int i, int j) {
  const float v = std::ldexp(1.0f, i + 4 * j);
  return vec4(v, -v, 0, 1);
}

glass::MipLevel level_4x2() {
  glass::MipLevel level;
  level.width = 4, level.height = 2;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 4; ++i) level.texels.push_back(T(i, j));
  return level;
}

glass::SamplerState state(Wrap u, Wrap v) {
  glass::SamplerState s;
  s.wrap_u = u, s.wrap_v = v;
  s.border_color = kBorderColor;
  return s;
}

vec4 mix(vec4 a, vec4 b, float f) { return a * (1 - f) + b * f; }  // the order the sampler blends in

std::string str(vec4 c) {
  std::string s(1, '(');  // built step by step: g++ 12 warns falsely (-Wrestrict) on "(" + s
  for (int k = 0; k < 4; ++k) {
    s += std::to_string(c[k]);
    s += k < 3 ? ", " : ")";
  }
  return s;
}

::testing::AssertionResult same(vec4 got, vec4 want) {
  if (got == want) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << str(got) << ", want " << str(want);
}

::testing::AssertionResult near(vec4 got, vec4 want, float tolerance) {
  const vec4 d = glm::abs(got - want);
  if (std::max({d.r, d.g, d.b, d.a}) <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << str(got) << ", want " << str(want) << " (tolerance " << tolerance
                                       << ")";
}

bool finite(vec4 c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a); }

TEST(SamplerWrapIndex, EachModeMapsIndicesAsGlDoes) {
  // i = −9 … 9 for size 4. Mirrored repeat has period 8: 0 1 2 3 3 2 1 0 (GL 4.6, table 8.20:
  // (size − 1) − mirror((i mod 2·size) − size)).
  const int repeat[19] = {3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1};
  const int mirrored[19] = {0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
  for (int i = -9; i <= 9; ++i) {
    SCOPED_TRACE("i = " + std::to_string(i));
    EXPECT_EQ(glass::wrap_index(i, 4, Wrap::repeat), repeat[i + 9]);
    EXPECT_EQ(glass::wrap_index(i, 4, Wrap::mirrored_repeat), mirrored[i + 9]);
    EXPECT_EQ(glass::wrap_index(i, 4, Wrap::clamp_to_edge), std::clamp(i, 0, 3));
    EXPECT_EQ(glass::wrap_index(i, 4, Wrap::clamp_to_border), (i < 0 || i > 3) ? -1 : i);
  }
  // The first texels outside mirror the edge texels, in both directions.
  for (int n : {1, 2, 3, 5}) {
    EXPECT_EQ(glass::wrap_index(-1, n, Wrap::mirrored_repeat), 0) << n;
    EXPECT_EQ(glass::wrap_index(-2, n, Wrap::mirrored_repeat), std::min(1, n - 1)) << n;
    EXPECT_EQ(glass::wrap_index(n, n, Wrap::mirrored_repeat), n - 1) << n;
    EXPECT_EQ(glass::wrap_index(2 * n, n, Wrap::mirrored_repeat), 0) << n;
  }
}

TEST(SamplerWrapIndex, NeverLeavesTheTextureEvenAtTheIntegerLimits) {
  for (int n : {1, 2, 3, 4, 5, 7, glass::kMaxImageSize})
    for (int i : {INT_MIN, INT_MIN + 1, -2 * n - 1, -n, -1, 0, n - 1, n, 2 * n + 1, INT_MAX - 1, INT_MAX})
      for (Wrap w : kWraps) {
        const int k = glass::wrap_index(i, n, w);
        if (w == Wrap::clamp_to_border && (i < 0 || i >= n))
          EXPECT_EQ(k, -1) << name(w) << " i=" << i << " n=" << n;
        else
          EXPECT_TRUE(k >= 0 && k < n) << name(w) << " i=" << i << " n=" << n << " gave " << k;
      }
}

// Which texel nearest filtering reads, for each mode in kWraps' order.
struct NearestCase {
  float coord;
  int texel[4];
};

TEST(SamplerNearest, EveryWrapModeReadsTheExpectedColumn) {
  constexpr int B = kBorder;
  const NearestCase cases[] = {
      {0.125f, {0, 0, 0, 0}},          // centre of column 0
      {0.25f, {1, 1, 1, 1}},           // the edge between columns 0 and 1 belongs to column 1
      {0.0f, {0, 0, 0, 0}},            // left edge
      {0.999f, {3, 3, 3, 3}},          // just inside the right edge
      {1.0f, {0, 3, 3, B}},            // right edge: repeat starts again, mirrored reads backwards
      {-0.125f, {3, 0, 0, B}},         // half a texel left: mirrored reads column 0 mirrored
      {-0.25f, {3, 0, 0, B}},          // texel space −1: wrap_index(−1, mirrored) = 0
      {-1.75f, {1, 1, 0, B}},          // ≡ 0.25 for both periodic modes
      {1.25f, {1, 2, 3, B}},           // u in [1, 2) reads the texture mirrored: 1.25 ≡ 0.75
      {1.875f, {3, 0, 3, B}},          // ≡ 0.125 mirrored
      {2.125f, {0, 0, 3, B}},          // the next period
      {1e6f + 0.25f, {1, 1, 3, B}},    // 1e6 + 0.25 is exact in float; 1e6 is a whole (even) number of periods
      {1e6f + 1.25f, {1, 2, 3, B}},    // an odd period: mirrored
      {-1e6f + 0.25f, {1, 1, 0, B}},   // −999999.75, exact
  };
  const glass::MipLevel level = level_4x2();
  for (const NearestCase& c : cases)
    for (int m = 0; m < 4; ++m) {
      const vec4 want = c.texel[m] == B ? kBorderColor : T(c.texel[m], 0);
      // Along u with v at row 0's centre; the other axis wraps with every mode too.
      for (Wrap other : kWraps)
        EXPECT_TRUE(same(glass::sample_nearest(level, {c.coord, 0.25f}, state(kWraps[m], other)), want))
            << "u = " << c.coord << ", " << name(kWraps[m]);
    }
}

TEST(SamplerNearest, EveryWrapModeReadsTheExpectedRow) {
  constexpr int B = kBorder;
  const NearestCase cases[] = {
      {0.25f, {0, 0, 0, 0}},  {0.75f, {1, 1, 1, 1}},  {0.5f, {1, 1, 1, 1}},   {0.0f, {0, 0, 0, 0}},
      {1.0f, {0, 1, 1, B}},   {-0.25f, {1, 0, 0, B}}, {-0.75f, {0, 1, 0, B}}, {1.25f, {0, 1, 1, B}},
      {1.75f, {1, 0, 1, B}},  {-1e6f + 0.75f, {1, 1, 0, B}},
  };
  const glass::MipLevel level = level_4x2();
  for (const NearestCase& c : cases)
    for (int m = 0; m < 4; ++m) {
      const vec4 want = c.texel[m] == B ? kBorderColor : T(0, c.texel[m]);
      EXPECT_TRUE(same(glass::sample_nearest(level, {0.125f, c.coord}, state(Wrap::repeat, kWraps[m])), want))
          << "v = " << c.coord << ", " << name(kWraps[m]);
    }
}

TEST(SamplerNearest, CornersWrapBothAxes) {
  const glass::MipLevel level = level_4x2();
  const auto at = [&](vec2 uv, Wrap w) { return glass::sample_nearest(level, uv, state(w, w)); };
  EXPECT_TRUE(same(at({-0.125f, -0.25f}, Wrap::repeat), T(3, 1)));
  EXPECT_TRUE(same(at({-0.125f, -0.25f}, Wrap::mirrored_repeat), T(0, 0)));
  EXPECT_TRUE(same(at({-0.125f, -0.25f}, Wrap::clamp_to_edge), T(0, 0)));
  EXPECT_TRUE(same(at({-0.125f, -0.25f}, Wrap::clamp_to_border), kBorderColor));
  EXPECT_TRUE(same(at({1.0f, 1.0f}, Wrap::repeat), T(0, 0)));
  EXPECT_TRUE(same(at({1.0f, 1.0f}, Wrap::mirrored_repeat), T(3, 1)));
  EXPECT_TRUE(same(at({1.0f, 1.0f}, Wrap::clamp_to_edge), T(3, 1)));
  EXPECT_TRUE(same(at({1.0f, 1.0f}, Wrap::clamp_to_border), kBorderColor));
  EXPECT_TRUE(same(at({0.0f, 0.0f}, Wrap::clamp_to_border), T(0, 0)));  // the corner itself is inside
}

TEST(SamplerNearest, EachAxisUsesItsOwnWrapMode) {
  const glass::MipLevel level = level_4x2();
  EXPECT_TRUE(same(glass::sample_nearest(level, {-0.125f, 0.25f}, state(Wrap::repeat, Wrap::clamp_to_border)), T(3, 0)));
  EXPECT_TRUE(same(glass::sample_nearest(level, {-0.125f, 1.25f}, state(Wrap::repeat, Wrap::clamp_to_border)), kBorderColor));
  EXPECT_TRUE(same(glass::sample_nearest(level, {1.25f, -0.25f}, state(Wrap::mirrored_repeat, Wrap::repeat)), T(2, 1)));
  EXPECT_TRUE(same(glass::sample_nearest(level, {1.25f, -0.25f}, state(Wrap::clamp_to_edge, Wrap::mirrored_repeat)), T(3, 0)));
}

// u = 1e6 + f reads what its exact fraction reads: the coordinate is reduced to one period
// before it is scaled, and (1e6 + f) − 1e6 is exact in float (Sterbenz).
TEST(SamplerNearest, LargeCoordinatesReadTheTexelOfTheirFraction) {
  const glass::MipLevel level = level_4x2();
  std::mt19937 rng(4242);
  std::uniform_real_distribution<float> fraction(0.0f, 1.0f);
  for (Wrap w : {Wrap::repeat, Wrap::mirrored_repeat})
    for (float base : {1e6f, -1e6f, 4e6f}) {
      EXPECT_TRUE(same(glass::sample_nearest(level, {base + 0.25f, 0.25f}, state(w, w)),
                       glass::sample_nearest(level, {0.25f, 0.25f}, state(w, w))));
      for (int k = 0; k < 500; ++k) {
        const float u = base + fraction(rng), v = base + fraction(rng);
        const vec2 reduced(u - base, v - base);
        ASSERT_TRUE(same(glass::sample_nearest(level, {u, v}, state(w, w)), glass::sample_nearest(level, reduced, state(w, w))))
            << name(w) << " u = " << u << " v = " << v;
      }
    }
}

struct BilinearCase {
  float coord;
  vec4 want[4];
};

TEST(SamplerBilinear, EveryWrapModeBlendsTheExpectedColumns) {
  // Along u at v = 0.25 (row 0's centre, so rows do not blend). x = 4u − 0.5.
  const vec4 t0 = T(0, 0), t1 = T(1, 0), t2 = T(2, 0), t3 = T(3, 0), B = kBorderColor;
  const BilinearCase cases[] = {
      {0.125f, {t0, t0, t0, t0}},                                            // a centre: exactly the texel
      {0.25f, {mix(t0, t1, 0.5f), mix(t0, t1, 0.5f), mix(t0, t1, 0.5f), mix(t0, t1, 0.5f)}},  // an edge: halfway
      {0.3125f, {mix(t0, t1, 0.75f), mix(t0, t1, 0.75f), mix(t0, t1, 0.75f), mix(t0, t1, 0.75f)}},
      {0.875f, {t3, t3, t3, t3}},
      {0.0f, {mix(t3, t0, 0.5f), t0, t0, mix(B, t0, 0.5f)}},                 // the left edge: x = −0.5
      {1.0f, {mix(t3, t0, 0.5f), t3, t3, mix(t3, B, 0.5f)}},                 // the right edge: x = 3.5
      {0.9375f, {mix(t3, t0, 0.25f), t3, t3, mix(t3, B, 0.25f)}},
      {-0.0625f, {mix(t3, t0, 0.25f), t0, t0, mix(B, t0, 0.25f)}},
      {-0.25f, {mix(t2, t3, 0.5f), mix(t1, t0, 0.5f), t0, B}},               // mirrored: ≡ 0.25
      {-1.75f, {mix(t0, t1, 0.5f), mix(t0, t1, 0.5f), t0, B}},
      {1.25f, {mix(t0, t1, 0.5f), mix(t3, t2, 0.5f), t3, B}},                // mirrored: ≡ 0.75
      {1e6f + 0.25f, {mix(t0, t1, 0.5f), mix(t0, t1, 0.5f), t3, B}},
  };
  const glass::MipLevel level = level_4x2();
  for (const BilinearCase& c : cases)
    for (int m = 0; m < 4; ++m)
      EXPECT_TRUE(same(glass::sample_bilinear(level, {c.coord, 0.25f}, state(kWraps[m], Wrap::clamp_to_border)), c.want[m]))
          << "u = " << c.coord << ", " << name(kWraps[m]);
}

TEST(SamplerBilinear, EveryWrapModeBlendsTheExpectedRows) {
  // Along v at u = 0.125 (column 0's centre). y = 2v − 0.5.
  const vec4 r0 = T(0, 0), r1 = T(0, 1), B = kBorderColor;
  const BilinearCase cases[] = {
      {0.25f, {r0, r0, r0, r0}},
      {0.75f, {r1, r1, r1, r1}},
      {0.5f, {mix(r0, r1, 0.5f), mix(r0, r1, 0.5f), mix(r0, r1, 0.5f), mix(r0, r1, 0.5f)}},
      {0.0f, {mix(r1, r0, 0.5f), r0, r0, mix(B, r0, 0.5f)}},
      {1.0f, {mix(r1, r0, 0.5f), r1, r1, mix(r1, B, 0.5f)}},
      {-0.25f, {r1, r0, r0, B}},   // y = −1 exactly: one row, no blend
      {-0.75f, {r0, r1, r0, B}},   // mirrored: ≡ 0.75
      {-1e6f + 0.75f, {r1, r1, r0, B}},
  };
  const glass::MipLevel level = level_4x2();
  for (const BilinearCase& c : cases)
    for (int m = 0; m < 4; ++m)
      EXPECT_TRUE(same(glass::sample_bilinear(level, {0.125f, c.coord}, state(Wrap::clamp_to_border, kWraps[m])), c.want[m]))
          << "v = " << c.coord << ", " << name(kWraps[m]);
}

TEST(SamplerBilinear, CornersBlendFourTexelsOrTheBorder) {
  const glass::MipLevel level = level_4x2();
  const vec4 B = kBorderColor;
  const auto at = [&](vec2 uv, Wrap w) { return glass::sample_bilinear(level, uv, state(w, w)); };
  // (0, 0): x = y = −0.5, the four texels around the corner.
  const vec4 wrapped = mix(mix(T(3, 1), T(0, 1), 0.5f), mix(T(3, 0), T(0, 0), 0.5f), 0.5f);
  EXPECT_TRUE(same(at({0, 0}, Wrap::repeat), wrapped));
  EXPECT_TRUE(same(at({0, 0}, Wrap::mirrored_repeat), T(0, 0)));
  EXPECT_TRUE(same(at({0, 0}, Wrap::clamp_to_edge), T(0, 0)));
  EXPECT_TRUE(same(at({0, 0}, Wrap::clamp_to_border), mix(B, mix(B, T(0, 0), 0.5f), 0.5f)));  // ¾ border, ¼ texel
  // (1, 1): x = 3.5, y = 1.5.
  EXPECT_TRUE(same(at({1, 1}, Wrap::repeat), wrapped));
  EXPECT_TRUE(same(at({1, 1}, Wrap::mirrored_repeat), T(3, 1)));
  EXPECT_TRUE(same(at({1, 1}, Wrap::clamp_to_edge), T(3, 1)));
  EXPECT_TRUE(same(at({1, 1}, Wrap::clamp_to_border), mix(mix(T(3, 1), B, 0.5f), B, 0.5f)));
  // Every texel centre is exactly its texel, for every mode.
  for (Wrap w : kWraps)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i)
        EXPECT_TRUE(same(at({(float(i) + 0.5f) / 4, (float(j) + 0.5f) / 2}, w), T(i, j))) << name(w) << " " << i << "," << j;
}

// Bilinear at u = 1e6 + f: exactly what the reduced coordinate (1e6 + f) − 1e6 reads, and
// within float precision of what f reads. The float nearest 1e6 + f is within half an ulp
// (ulp(1e6) = 2^−4) of it: 1/32 in u, 4/32 = 1/8 texel on this 4-texel-wide level, so the
// value can move by 1/8 of the largest difference between neighbouring texels (7 in red,
// between columns 3 and 0 across the seam).
TEST(SamplerBilinear, LargeCoordinatesAgreeWithTheirFractionToFloatPrecision) {
  const glass::MipLevel level = level_4x2();
  const float tolerance = 0.125f * (T(3, 0).r - T(0, 0).r);
  std::mt19937 rng(777);
  std::uniform_real_distribution<float> fraction(0.0f, 1.0f);
  float worst = 0;
  for (Wrap w : {Wrap::repeat, Wrap::mirrored_repeat})
    for (int k = 0; k < 1000; ++k) {
      const float f = fraction(rng), u = 1e6f + f;
      const vec4 big = glass::sample_bilinear(level, {u, 0.25f}, state(w, w));
      ASSERT_TRUE(same(big, glass::sample_bilinear(level, {u - 1e6f, 0.25f}, state(w, w)))) << name(w) << " u = " << u;
      const vec4 small = glass::sample_bilinear(level, {f, 0.25f}, state(w, w));
      ASSERT_TRUE(near(big, small, tolerance)) << name(w) << " f = " << f;
      worst = std::max(worst, std::abs(big.r - small.r));
    }
  EXPECT_GT(worst, 0.0f);  // float precision at 1e6 does show: the test measures something
}

// Non-finite coordinates, every mode on each axis: a texel or the border, never NaN, never
// an index outside the level. A NaN coordinate reads as 0 (sampler.cpp's reduce).
TEST(SamplerNonFinite, NaNAndInfinityReadATexelOrTheBorderInEveryMode) {
  const glass::MipLevel level = level_4x2();
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const auto is_texel_or_border = [&](vec4 c) {
    return c == kBorderColor || std::find(level.texels.begin(), level.texels.end(), c) != level.texels.end();
  };
  for (Wrap wu : kWraps)
    for (Wrap wv : kWraps)
      for (float a : {nan, inf, -inf, 0.3f})
        for (float b : {nan, inf, -inf, 0.7f}) {
          const glass::SamplerState s = state(wu, wv);
          const vec4 n = glass::sample_nearest(level, {a, b}, s), l = glass::sample_bilinear(level, {a, b}, s);
          EXPECT_TRUE(is_texel_or_border(n)) << name(wu) << "/" << name(wv) << " (" << a << ", " << b << "): " << str(n);
          EXPECT_TRUE(finite(l)) << name(wu) << "/" << name(wv) << " (" << a << ", " << b << "): " << str(l);
        }
  for (Wrap w : kWraps) {
    EXPECT_TRUE(same(glass::sample_nearest(level, {nan, 0.7f}, state(w, w)), glass::sample_nearest(level, {0, 0.7f}, state(w, w))));
    EXPECT_TRUE(same(glass::sample_bilinear(level, {0.3f, nan}, state(w, w)), glass::sample_bilinear(level, {0.3f, 0}, state(w, w))));
  }
}

// Random coordinates of every magnitude (1e−3 to 1e30, both signs) on odd and even sizes:
// nearest reads a texel or the border; bilinear is a convex blend of them (each channel
// within their range) and finite. An out-of-range index would read garbage or crash.
TEST(SamplerNonFinite, CoordinatesOfAnyMagnitudeStayInsideTheLevel) {
  std::mt19937 rng(31337);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), exponent(-3.0f, 30.0f);
  for (auto [w, h] : {std::pair{4, 2}, {1, 1}, {3, 3}, {5, 1}}) {
    glass::MipLevel level;
    level.width = w, level.height = h;
    for (int k = 0; k < w * h; ++k) {  // drawn one call at a time, last first (GCC's order), so a seed names
      vec4 t(1);                        // the same texels and coordinates under GCC and clang
      for (int c = 2; c >= 0; --c) t[c] = unit(rng);
      level.texels.push_back(t);
    }
    vec4 lo = kBorderColor, hi = kBorderColor;
    for (const vec4& t : level.texels) lo = glm::min(lo, t), hi = glm::max(hi, t);
    for (Wrap wu : kWraps)
      for (Wrap wv : kWraps)
        for (int k = 0; k < 2000; ++k) {
          const auto coord = [&] {
            const float sign = unit(rng) < 0.5f ? -1.0f : 1.0f;  // the sign first, as GCC drew it (operands are unsequenced too)
            return sign * std::pow(10.0f, exponent(rng));
          };
          const float v = coord(), u = coord();
          const vec2 uv(u, v);
          const glass::SamplerState s = state(wu, wv);
          const vec4 n = glass::sample_nearest(level, uv, s), l = glass::sample_bilinear(level, uv, s);
          ASSERT_TRUE(n == kBorderColor || std::find(level.texels.begin(), level.texels.end(), n) != level.texels.end())
              << w << "x" << h << " " << name(wu) << "/" << name(wv) << " at (" << uv.x << ", " << uv.y << ")";
          const float slack = 1e-5f * 256;  // blend weights in float, on values up to 256
          ASSERT_TRUE(finite(l) && glm::all(glm::greaterThanEqual(l, lo - slack)) && glm::all(glm::lessThanEqual(l, hi + slack)))
              << w << "x" << h << " " << name(wu) << "/" << name(wv) << " at (" << uv.x << ", " << uv.y << "): " << str(l);
        }
  }
}

// ---------------------------------------------------------------------------------------
// Level of detail (GL 4.6, equations 8.6 and 8.7): ρ is the longer of the two screen
// axes' footprints in level-0 texels, λ = log2(ρ) + bias, clamped to [min_lod, max_lod].

glass::Texture random_texture(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  glass::Image picture(width, height);
  for (vec4& p : picture.pixels) {  // drawn one call at a time, last first (GCC's order), as above
    p = vec4(1);
    for (int c = 2; c >= 0; --c) p[c] = unit(rng);
  }
  return glass::Texture(picture);
}

glass::Sampler2D trilinear(const glass::Texture& t) {
  glass::Sampler2D s{&t, {}};
  s.state.mip_filter = glass::MipFilter::linear;
  return s;
}

constexpr float kTexel64 = 1.0f / 64;  // one texel of a 64-wide texture, in uv

TEST(Lod, FootprintIsTheLongerAxisInLevelZeroTexels) {
  const glass::Texture t = random_texture(64, 64, 1);
  EXPECT_EQ(glass::footprint_texels(t, {0.5f * kTexel64, 0}, {0, 0.5f * kTexel64}), 0.5f);
  EXPECT_EQ(glass::footprint_texels(t, {kTexel64, 0}, {0, kTexel64}), 1.0f);
  EXPECT_EQ(glass::footprint_texels(t, {4 * kTexel64, 0}, {0, kTexel64}), 4.0f);   // anisotropic: the longer
  EXPECT_EQ(glass::footprint_texels(t, {0, kTexel64}, {0, -4 * kTexel64}), 4.0f);  // either axis, either sign
  EXPECT_EQ(glass::footprint_texels(t, {3 * kTexel64, 4 * kTexel64}, {0, 0}), 5.0f);  // a vector's length
  const glass::Texture wide = random_texture(64, 16, 2);  // each axis in its own texels
  EXPECT_EQ(glass::footprint_texels(wide, {0, 1.0f / 16}, {kTexel64, 0}), 1.0f);
  EXPECT_EQ(glass::footprint_texels(wide, {0, 0}, {0, 0}), 0.0f);
}

TEST(Lod, LambdaIsLog2OfTheFootprint) {
  const glass::Texture t = random_texture(64, 64, 1);
  const glass::SamplerState s;
  EXPECT_EQ(glass::texture_lod(t, s, {0.5f * kTexel64, 0}, {0, 0.5f * kTexel64}), -1.0f);  // magnified 2x
  EXPECT_EQ(glass::texture_lod(t, s, {kTexel64, 0}, {0, kTexel64}), 0.0f);                 // 1 texel per pixel
  EXPECT_EQ(glass::texture_lod(t, s, {2 * kTexel64, 0}, {0, 2 * kTexel64}), 1.0f);
  EXPECT_EQ(glass::texture_lod(t, s, {4 * kTexel64, 0}, {0, 4 * kTexel64}), 2.0f);
  EXPECT_EQ(glass::texture_lod(t, s, {4 * kTexel64, 0}, {0, kTexel64}), 2.0f);  // anisotropic: ρ = 4
  EXPECT_FLOAT_EQ(glass::texture_lod(t, s, {3 * kTexel64, 4 * kTexel64}, {0, kTexel64}), std::log2(5.0f));
}

TEST(Lod, BiasIsAddedBeforeTheMinAndMaxClamp) {
  const glass::Texture t = random_texture(64, 64, 1);
  const vec2 one(kTexel64, 0), four(4 * kTexel64, 0), half(0.5f * kTexel64, 0);
  glass::SamplerState s;
  s.lod_bias = 1.0f;
  EXPECT_EQ(glass::texture_lod(t, s, one, {}), 1.0f);
  s.lod_bias = -0.5f;
  EXPECT_EQ(glass::texture_lod(t, s, four, {}), 1.5f);
  s = {}, s.max_lod = 1.0f;
  EXPECT_EQ(glass::texture_lod(t, s, four, {}), 1.0f);
  s.lod_bias = 2.0f;
  EXPECT_EQ(glass::texture_lod(t, s, one, {}), 1.0f);  // 0 + 2, clamped to 1
  s = {}, s.min_lod = 0.25f;
  EXPECT_EQ(glass::texture_lod(t, s, half, {}), 0.25f);  // magnification clamped up
  s.lod_bias = -3.0f;
  EXPECT_EQ(glass::texture_lod(t, s, four, {}), 0.25f);  // 2 − 3, clamped to 0.25
}

// Zero derivatives: ρ = 0, λ = log2(0) = −∞, clamped to min_lod; the base level with the
// magnification filter (no mipmap is even built).
TEST(Lod, ZeroDerivativesSelectTheBaseLevel) {
  const glass::Texture t = random_texture(64, 64, 3);
  glass::SamplerState s;
  EXPECT_EQ(glass::texture_lod(t, s, {0, 0}, {0, 0}), s.min_lod);
  s.min_lod = 0.25f;
  EXPECT_EQ(glass::texture_lod(t, s, {0, 0}, {0, 0}), 0.25f);
  for (int aniso : {1, 16}) {
    glass::Sampler2D sampler{&t, {}};
    sampler.state.mag_filter = glass::Filter::nearest;
    sampler.state.mip_filter = glass::MipFilter::linear;
    sampler.state.max_anisotropy = aniso;
    const vec2 uv(0.3f, 0.6f);
    // (With anisotropy on, a point footprint still takes max_anisotropy probes, all at uv:
    // their float mean may differ from one probe in the last bit.)
    EXPECT_TRUE(near(glass::texture_grad(sampler, uv, {0, 0}, {0, 0}), glass::sample_nearest(t.level(0), uv, sampler.state), 1e-6f));
  }
  EXPECT_FALSE(t.mipmaps_built());
}

// Infinite or NaN derivatives: ρ = +∞, so λ is max_lod and texture_grad reads the coarsest
// level, the 1x1 average of the texture, with every mip filter but none, isotropic or not.
TEST(Lod, NonFiniteDerivativesSelectTheCoarsestLevelNeverNaN) {
  const glass::Texture t = random_texture(64, 64, 4);
  glm::dvec4 mean(0);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) mean += glm::dvec4(t.texel(i, j));
  mean /= 64.0 * 64.0;
  const vec4 coarsest = t.level(t.level_count() - 1).texel(0, 0);
  ASSERT_TRUE(near(coarsest, vec4(mean), 1e-6f));
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const std::pair<vec2, vec2> derivatives[] = {
      {{inf, 0}, {0, kTexel64}}, {{0, -inf}, {0, 0}}, {{nan, 0}, {0, kTexel64}}, {{kTexel64, 0}, {nan, nan}},
      {{inf, inf}, {inf, inf}}, {{nan, nan}, {nan, nan}}, {{inf, 0}, {nan, 0}}};
  for (const auto& [dx, dy] : derivatives) {
    SCOPED_TRACE("dx = (" + std::to_string(dx.x) + ", " + std::to_string(dx.y) + "), dy = (" + std::to_string(dy.x) +
                 ", " + std::to_string(dy.y) + ")");
    glass::SamplerState s;
    EXPECT_EQ(glass::texture_lod(t, s, dx, dy), s.max_lod);
    s.max_lod = 3.5f;
    EXPECT_EQ(glass::texture_lod(t, s, dx, dy), 3.5f);
    for (glass::MipFilter mip : {glass::MipFilter::nearest, glass::MipFilter::linear})
      for (int aniso : {1, 4, 16}) {
        glass::Sampler2D sampler{&t, {}};
        sampler.state.mip_filter = mip;
        sampler.state.max_anisotropy = aniso;
        EXPECT_TRUE(near(glass::texture_grad(sampler, {0.3f, 0.6f}, dx, dy), coarsest, 1e-6f)) << "aniso " << aniso;
        sampler.state.max_lod = 3.5f;  // a finer clamp: finite still
        EXPECT_TRUE(finite(glass::texture_grad(sampler, {0.3f, 0.6f}, dx, dy))) << "aniso " << aniso;
        sampler.state.mip_filter = glass::MipFilter::none;
        EXPECT_TRUE(finite(glass::texture_grad(sampler, {0.3f, 0.6f}, dx, dy))) << "aniso " << aniso;
      }
  }
  // Huge but finite derivatives do not overflow (the lengths are taken in double): a
  // finite λ, past the last level, so the coarsest level again.
  const float huge = glass::texture_lod(t, {}, {1e30f, 1e30f}, {1e30f, 0});
  EXPECT_NEAR(huge, std::log2(1e30 * 64 * std::sqrt(2.0)), 1e-4);
  EXPECT_TRUE(near(glass::texture_grad(trilinear(t), {0.3f, 0.6f}, {1e30f, 1e30f}, {1e30f, 0}), coarsest, 1e-6f));
}

// ---------------------------------------------------------------------------------------
// Choosing and blending levels (GL 4.6, section 8.14.3).

// An 8x8 checkerboard of red and blue: level 0 is one or the other at each texel centre,
// every coarser level the average (½, 0, ½) everywhere. Texel (0, 0) is red.
glass::Texture checkerboard() {
  glass::Image picture(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) picture.at(x, y) = (x + y) % 2 == 1 ? vec4(1, 0, 0, 1) : vec4(0, 0, 1, 1);
  return glass::Texture(picture);  // row 7 of the picture is texel row 0: (0 + 7) odd, red
}

TEST(MipFilterLinear, BlendsTheTwoLevelsAroundLambdaOnAHandMadeChain) {
  const glass::Texture t = checkerboard();
  ASSERT_TRUE(same(t.texel(0, 0), vec4(1, 0, 0, 1)));
  const glass::Sampler2D s = trilinear(t);
  const vec2 red_centre(0.5f / 8, 0.5f / 8);
  const vec2 one_texel(1.0f / 8, 0);
  EXPECT_TRUE(same(glass::texture_lod(s, red_centre, 0.5f), vec4(0.75f, 0, 0.25f, 1)));  // ½ red + ½ average
  EXPECT_TRUE(same(glass::texture_lod(s, red_centre, 0.75f), vec4(0.625f, 0, 0.375f, 1)));
  EXPECT_TRUE(same(glass::texture_lod(s, red_centre, 1.5f), vec4(0.5f, 0, 0.5f, 1)));  // levels 1 and 2 agree here
  // Through texture_grad: ρ = 1 texel (λ = 0) plus a bias of ½.
  glass::Sampler2D biased = s;
  biased.state.lod_bias = 0.5f;
  EXPECT_TRUE(same(glass::texture_grad(biased, red_centre, one_texel, {0, 0}), vec4(0.75f, 0, 0.25f, 1)));
}

TEST(MipFilterLinear, LambdaOneAndAHalfIsTheMeanOfLevelsOneAndTwo) {
  const glass::Texture t = random_texture(64, 64, 5);
  const glass::Sampler2D s = trilinear(t);
  glass::Sampler2D biased = s;
  biased.state.lod_bias = 0.5f;  // ρ = 2 texels exactly: λ = 1, then + ½
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int k = 0; k < 200; ++k) {
    const float v = unit(rng), u = unit(rng);  // last first (GCC's order), as above
    const vec2 uv(u, v);
    const vec4 l1 = glass::sample_bilinear(t.level(1), uv, s.state), l2 = glass::sample_bilinear(t.level(2), uv, s.state);
    ASSERT_GT(glm::length(l1 - l2), 1e-4f);  // the levels differ here, so the blend is seen
    EXPECT_TRUE(near(glass::texture_grad(biased, uv, {2 * kTexel64, 0}, {0, 2 * kTexel64}), (l1 + l2) * 0.5f, 1e-6f));
    EXPECT_TRUE(near(glass::texture_lod(s, uv, 1.25f), l1 * 0.75f + l2 * 0.25f, 1e-6f));
    EXPECT_TRUE(same(glass::texture_lod(s, uv, 2.0f), l2));  // a whole λ reads one level
  }
}

TEST(MipFilterLinear, LambdaPastTheLastLevelReadsTheLast) {
  const glass::Texture t = random_texture(64, 64, 7);
  const glass::Sampler2D s = trilinear(t);
  const vec4 last = t.level(6).texel(0, 0);
  EXPECT_TRUE(near(glass::texture_lod(s, {0.2f, 0.9f}, 6.0f), last, 1e-6f));
  EXPECT_TRUE(near(glass::texture_lod(s, {0.2f, 0.9f}, 9.5f), last, 1e-6f));
}

// GL's equation 8.26: level d = ceil(λ + ½) − 1 for λ > ½, else 0; at most the last level.
// Level boundaries sit at half-integers, which belong to the finer level.
TEST(MipFilterNearest, PicksLevelCeilLambdaPlusHalfMinusOne) {
  const glass::Texture t = random_texture(64, 64, 8);
  glass::Sampler2D s{&t, {}};
  s.state.mip_filter = glass::MipFilter::nearest;
  const vec2 uv(0.37f, 0.71f);
  for (int a = 0; a < t.level_count(); ++a)
    for (int b = a + 1; b < t.level_count(); ++b)
      ASSERT_GT(glm::length(glass::sample_bilinear(t.level(a), uv, s.state) - glass::sample_bilinear(t.level(b), uv, s.state)),
                1e-4f);
  const std::pair<float, int> cases[] = {{0.25f, 0}, {0.5f, 0}, {0.5001f, 1}, {1.0f, 1}, {1.5f, 1},
                                         {1.5001f, 2}, {2.49f, 2}, {2.5f, 2}, {2.51f, 3}, {5.6f, 6}, {100.0f, 6}};
  for (const auto& [lambda, d] : cases)
    EXPECT_TRUE(same(glass::texture_lod(s, uv, lambda), glass::sample_bilinear(t.level(d), uv, s.state)))
        << "λ = " << lambda << " should read level " << d;
  // Also through texture_grad: ρ = 2 texels (λ = 1) reads level 1; with bias ½ + ε, level 2.
  EXPECT_TRUE(same(glass::texture_grad(s, uv, {2 * kTexel64, 0}, {0, 2 * kTexel64}), glass::sample_bilinear(t.level(1), uv, s.state)));
  s.state.lod_bias = 0.51f;
  EXPECT_TRUE(same(glass::texture_grad(s, uv, {2 * kTexel64, 0}, {0, 2 * kTexel64}), glass::sample_bilinear(t.level(2), uv, s.state)));
}

TEST(MipFilterNearest, MinFilterNearestReadsTheNearestTexelOfTheChosenLevel) {
  const glass::Texture t = random_texture(64, 64, 9);
  glass::Sampler2D s{&t, {}};
  s.state.mip_filter = glass::MipFilter::nearest;
  s.state.min_filter = glass::Filter::nearest;
  const vec2 uv(0.37f, 0.71f);
  EXPECT_TRUE(same(glass::texture_lod(s, uv, 2.0f), t.level(2).texel(int(0.37f * 16), int(0.71f * 16))));
}

// ---------------------------------------------------------------------------------------
// Anisotropic filtering, as sampler.cpp's comment states it (after
// EXT_texture_filter_anisotropic): N = min(ceil(P_max / P_min), max_anisotropy) probes at
// uv + ((k + ½)/N − ½)·(the major axis' derivative), each texture_lod at λ = log2(P_max / N).

vec4 probes(const glass::Sampler2D& s, vec2 uv, vec2 major, int n, float p_max) {
  vec4 sum(0);
  for (int k = 0; k < n; ++k) sum += glass::texture_lod(s, uv + ((float(k) + 0.5f) / float(n) - 0.5f) * major, std::log2(p_max / float(n)));
  return sum / float(n);
}

glass::Sampler2D anisotropic(const glass::Texture& t, int max_anisotropy) {
  glass::Sampler2D s = trilinear(t);
  s.state.max_anisotropy = max_anisotropy;
  return s;
}

TEST(SamplerAnisotropic, SixteenToOneIsTheMeanOfSixteenProbesAlongTheMajorAxis) {
  const glass::Texture t = random_texture(64, 64, 10);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const vec2 long_u(32 * kTexel64, 0), short_v(0, 2 * kTexel64);  // 32 by 2 texels: 16:1, λ = log2(32/16) = 1
  for (int k = 0; k < 100; ++k) {
    const float v = unit(rng), u = unit(rng);  // last first (GCC's order), as above
    const vec2 uv(u, v);
    const vec4 aniso = glass::texture_grad(anisotropic(t, 16), uv, long_u, short_v);
    EXPECT_TRUE(near(aniso, probes(anisotropic(t, 16), uv, long_u, 16, 32), 1e-6f));
    // The major axis may be the y one, and either sign.
    EXPECT_TRUE(near(glass::texture_grad(anisotropic(t, 16), uv, vec2(short_v.y, 0), vec2(0, -long_u.x)),
                     probes(anisotropic(t, 16), uv, vec2(0, -long_u.x), 16, 32), 1e-6f));
    // It is not the isotropic answer (λ = 5, a blurrier level).
    EXPECT_GT(glm::length(aniso - glass::texture_lod(trilinear(t), uv, 5.0f)), 1e-3f);
  }
}

TEST(SamplerAnisotropic, MaxAnisotropyOneIsTheIsotropicLod) {
  const glass::Texture t = random_texture(64, 64, 12);
  const vec2 uv(0.41f, 0.23f), long_u(32 * kTexel64, 0), short_v(0, 2 * kTexel64);
  EXPECT_TRUE(same(glass::texture_grad(anisotropic(t, 1), uv, long_u, short_v), glass::texture_lod(trilinear(t), uv, 5.0f)));
  EXPECT_TRUE(same(glass::texture_grad(anisotropic(t, 0), uv, long_u, short_v), glass::texture_lod(trilinear(t), uv, 5.0f)));
}

TEST(SamplerAnisotropic, ProbeCountIsTheCeilingOfTheRatioCappedByMaxAnisotropy) {
  const glass::Texture t = random_texture(64, 64, 13);
  const vec2 uv(0.63f, 0.52f);
  // 10 by 3 texels: ceil(3.33) = 4 probes at λ = log2(10/4).
  const vec2 dx(10 * kTexel64, 0), dy(0, 3 * kTexel64);
  EXPECT_TRUE(near(glass::texture_grad(anisotropic(t, 16), uv, dx, dy), probes(trilinear(t), uv, dx, 4, 10), 1e-6f));
  // Capped at 2: λ = log2(10/2).
  EXPECT_TRUE(near(glass::texture_grad(anisotropic(t, 2), uv, dx, dy), probes(trilinear(t), uv, dx, 2, 10), 1e-6f));
  // 64:1 capped at 16 (and max_anisotropy above 16 is 16).
  const vec2 far(64 * kTexel64, 0), thin(0, kTexel64);
  EXPECT_TRUE(near(glass::texture_grad(anisotropic(t, 16), uv, far, thin), probes(trilinear(t), uv, far, 16, 64), 1e-6f));
  EXPECT_TRUE(near(glass::texture_grad(anisotropic(t, 64), uv, far, thin), probes(trilinear(t), uv, far, 16, 64), 1e-6f));
  // A round footprint is one probe: the isotropic answer.
  EXPECT_TRUE(same(glass::texture_grad(anisotropic(t, 16), uv, dx, {0, 10 * kTexel64}), glass::texture_lod(trilinear(t), uv, std::log2(10.0f))));
}

TEST(SamplerAnisotropic, DegenerateFootprintsGiveFiniteResults) {
  const glass::Texture t = random_texture(64, 64, 14);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const std::pair<vec2, vec2> footprints[] = {
      {{0, 0}, {0, 0}},   {{4 * kTexel64, 0}, {0, 0}}, {{0, 0}, {0, 4 * kTexel64}}, {{inf, 0}, {0, kTexel64}},
      {{0, 0}, {inf, 0}}, {{inf, inf}, {0, 0}},        {{nan, 0}, {0, 0}},          {{1e-30f, 0}, {0, 1e30f}}};
  for (const auto& [dx, dy] : footprints)
    for (int aniso : {2, 16})
      for (glass::MipFilter mip : {glass::MipFilter::none, glass::MipFilter::nearest, glass::MipFilter::linear}) {
        glass::Sampler2D s = anisotropic(t, aniso);
        s.state.mip_filter = mip;
        EXPECT_TRUE(finite(glass::texture_grad(s, {0.5f, 0.5f}, dx, dy)))
            << "dx = (" << dx.x << ", " << dx.y << "), dy = (" << dy.x << ", " << dy.y << "), aniso " << aniso;
      }
  // A line footprint (one axis zero): as many probes as allowed, at λ = log2(4/N) < 0:
  // magnified probes of level 0.
  EXPECT_TRUE(near(glass::texture_grad(anisotropic(t, 16), {0.5f, 0.5f}, {4 * kTexel64, 0}, {0, 0}),
                   probes(trilinear(t), {0.5f, 0.5f}, {4 * kTexel64, 0}, 16, 4), 1e-6f));
}

// ---------------------------------------------------------------------------------------
// The derivatives texture_grad is fed, through glass::draw: the 2x2-quad differences
// (dFdx_quad, dFdy_quad, as a GPU computes them) against the exact dFdx, dFdy.

struct ClipVertex {
  vec4 clip;
  vec2 uv;
};

// Writes (quad derivative of uv, exact derivative of uv) along x (axis 0) or y (axis 1).
struct DerivativeShader {
  struct Varyings {
    vec2 uv;
  };
  int axis = 0;
  glass::VertexOut<Varyings> vertex(const ClipVertex& v) const { return {v.clip, {v.uv}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const {
    if (axis == 0) return vec4(f.dFdx_quad().uv, f.dFdx().uv);
    return vec4(f.dFdy_quad().uv, f.dFdy().uv);
  }
};

const vec4 kUncovered(1e30f);

// A triangle given in NDC with a w per vertex (clip = (x·w, y·w, ½·w, w)).
std::vector<ClipVertex> triangle(const vec2 (&ndc)[3], const float (&w)[3], const vec2 (&uv)[3]) {
  std::vector<ClipVertex> v;
  for (int i = 0; i < 3; ++i) v.push_back({vec4(ndc[i] * w[i], 0.5f * w[i], w[i]), uv[i]});
  return v;
}

glass::RenderTarget render_derivatives(const std::vector<ClipVertex>& vertices, int size, int axis,
                                       glass::Interpolation interpolation = glass::Interpolation::perspective) {
  glass::RenderTarget target(size, size, {.depth = false});
  target.clear(kUncovered);
  glass::draw(target, vertices, std::vector<std::uint32_t>{0, 1, 2}, DerivativeShader{axis}, {.interpolation = interpolation});
  return target;
}

constexpr vec2 kNdc[3] = {{-0.9f, -0.9f}, {0.95f, -0.6f}, {-0.4f, 0.95f}};
constexpr vec2 kUv[3] = {{0.1f, 0.05f}, {0.9f, 0.2f}, {0.3f, 0.95f}};

// Affine in screen space (w = 1, or noperspective): uv is linear in the pixel, so the
// difference to the quad neighbour is the derivative, to float rounding of uv in [0, 1]
// (ulp 6e−8: a few of them, well inside 1e−6), at every pixel, edges included.
TEST(QuadDerivatives, AffineMappingQuadDifferencesEqualTheExactDerivatives) {
  const std::pair<std::vector<ClipVertex>, glass::Interpolation> setups[] = {
      {triangle(kNdc, {1, 1, 1}, kUv), glass::Interpolation::perspective},
      {triangle(kNdc, {1, 2.5f, 6}, kUv), glass::Interpolation::noperspective}};
  for (const auto& [vertices, interpolation] : setups)
    for (int axis : {0, 1}) {
      const glass::RenderTarget target = render_derivatives(vertices, 128, axis, interpolation);
      int covered = 0;
      float worst = 0;
      for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
          const vec4 c = target.color(x, y);
          if (c == kUncovered) continue;
          ++covered;
          worst = std::max({worst, std::abs(c.x - c.z), std::abs(c.y - c.w)});
        }
      EXPECT_GT(covered, 4000);
      EXPECT_LT(worst, 1e-6f) << "axis " << axis;
      std::printf("quad vs exact derivatives, affine (%s), axis %d: worst |difference| %.3g\n",
                  interpolation == glass::Interpolation::perspective ? "w = 1" : "noperspective", axis, worst);
    }
}

// Under perspective the quad difference is a one-pixel finite difference of a curved
// function: it differs from the exact derivative by about ½·u''·(1 pixel), i.e. relatively
// by the change of 1/w over a pixel. Drawn at 4x the resolution (the texture magnified 4x),
// the relative difference is about 4 times smaller.
TEST(QuadDerivatives, UnderPerspectiveTheyDifferByLessAsTheTextureIsMagnified) {
  const std::vector<ClipVertex> vertices = triangle(kNdc, {1, 2.5f, 6}, kUv);
  const auto worst_relative = [&](int size) {
    double worst = 0;
    for (int axis : {0, 1}) {
      const glass::RenderTarget target = render_derivatives(vertices, size, axis);
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
          const vec4 c = target.color(x, y);
          if (c == kUncovered) continue;
          worst = std::max(worst, double(glm::length(vec2(c.x, c.y) - vec2(c.z, c.w)) / glm::length(vec2(c.z, c.w))));
        }
    }
    return worst;
  };
  const double coarse = worst_relative(64), fine = worst_relative(256);
  std::printf("quad vs exact derivatives under perspective: worst relative difference %.4g at 64x64, %.4g at 256x256\n",
              coarse, fine);
  EXPECT_GT(coarse, 1e-3);  // they do differ
  EXPECT_LT(coarse, 0.25);  // but by a small amount
  EXPECT_LT(fine, coarse / 3);
}

// dFdx_quad is one difference per quad row, shared by both its pixels (dFdy_quad likewise
// per quad column), exactly.
TEST(QuadDerivatives, BothPixelsOfAQuadRowShareTheirDifference) {
  const std::vector<ClipVertex> vertices = triangle(kNdc, {1, 2.5f, 6}, kUv);
  for (int axis : {0, 1}) {
    const glass::RenderTarget target = render_derivatives(vertices, 96, axis);
    int pairs = 0;
    for (int y = 0; y < 96; ++y)
      for (int x = 0; x < 96; ++x) {
        const int px = axis == 0 ? (x ^ 1) : x, py = axis == 1 ? (y ^ 1) : y;  // the partner in the quad
        const vec4 a = target.color(x, y), b = target.color(px, py);
        if (a == kUncovered || b == kUncovered) continue;
        ++pairs;
        ASSERT_EQ(a.x, b.x) << "axis " << axis << " pixel " << x << "," << y;
        ASSERT_EQ(a.y, b.y) << "axis " << axis << " pixel " << x << "," << y;
      }
    EXPECT_GT(pairs, 2000);
  }
}

// Samples with the quad derivatives, trilinear and anisotropic.
struct GradShader {
  struct Varyings {
    vec2 uv;
  };
  const glass::Sampler2D* sampler = nullptr;
  glass::VertexOut<Varyings> vertex(const ClipVertex& v) const { return {v.clip, {v.uv}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const {
    return glass::texture_grad(*sampler, f.varyings.uv, f.dFdx_quad().uv, f.dFdy_quad().uv);
  }
};

// A quad neighbour exactly on the horizon, Σ λ_i/w_i = 0, where the perspective divide
// would be 0/0. Built so that every number is a short dyadic fraction (exact in float):
// window vertices (0.5, 39), (64.5, 39), apex (32.5, 7) with w = 1, 64, 128 (q = 1, 2^−6,
// 2^−7); twice the area is 2^27 in 1/256² pixel units. Pixel (32, 7), half a pixel below
// the apex, is covered; its quad partner (32, 6) has λ = (−2^−7, −2^−7, 1 + 2^−6), so
// Σ λ_i q_i = −2^−7 − 2^−13 + 2^−7 + 2^−13 = 0 exactly.
TEST(QuadDerivatives, FiniteWhereAQuadNeighbourIsExactlyOnTheHorizon) {
  const int size = 64;
  const auto ndc = [&](float x, float y) { return vec2(2 * x / size - 1, 1 - 2 * y / size); };
  const vec2 corners[3] = {ndc(0.5f, 39), ndc(64.5f, 39), ndc(32.5f, 7)};
  const vec2 uv[3] = {{0, 0}, {1, 0}, {0.5f, 1}};
  const std::vector<ClipVertex> vertices = triangle(corners, {1, 64, 128}, uv);
  for (int axis : {0, 1}) {
    const glass::RenderTarget target = render_derivatives(vertices, size, axis);
    ASSERT_NE(target.color(32, 7), kUncovered);
    ASSERT_EQ(target.color(32, 6), kUncovered);
    EXPECT_TRUE(glass::testing::all_finite(target)) << "axis " << axis;
  }
  const glass::Texture texture = random_texture(64, 64, 16);
  const glass::Sampler2D sampler = anisotropic(texture, 16);
  glass::RenderTarget target(size, size, {.depth = false});
  target.clear(vec4(0));
  glass::draw(target, vertices, std::vector<std::uint32_t>{0, 1, 2}, GradShader{&sampler});
  EXPECT_TRUE(glass::testing::all_finite(target));
}

// A triangle whose apex is nearly at infinity (w = 1e4, or 1e6): just beyond the apex the
// plane's 1/w, Σ λ_i/w_i, is negative, so quad neighbours there have no perspective-correct
// value (the varyings_at fallback). Everything is finite, and so is texture_grad fed with it.
TEST(QuadDerivatives, FiniteAtTriangleEdgesWhereQuadNeighboursAreOutside) {
  const int size = 64;
  // The apex at window (32.5, 7.25): pixel (32, 7) is covered, its quad partner row 6 lies above the apex.
  const vec2 ndc[3] = {{-0.8f, -0.8f}, {0.8f, -0.8f}, {32.5f / 32 - 1, 1 - 2 * 7.25f / size}};
  const vec2 uv[3] = {{0, 0}, {4, 0}, {2, 50}};
  const glass::Texture texture = random_texture(64, 64, 15);
  glass::Sampler2D sampler = anisotropic(texture, 16);
  for (float far_w : {1e4f, 1e6f}) {
    SCOPED_TRACE("apex w = " + std::to_string(far_w));
    const float w[3] = {1, 1, far_w};
    const std::vector<ClipVertex> vertices = triangle(ndc, w, uv);
    // Σ λ_i / w_i at a pixel centre, from the unsnapped window positions, in double.
    const auto inverse_w = [&](int x, int y) {
      glm::dvec2 p[3];
      for (int i = 0; i < 3; ++i) p[i] = {(double(ndc[i].x) + 1) / 2 * size, (1 - double(ndc[i].y)) / 2 * size};
      const glm::dvec2 c(x + 0.5, y + 0.5);
      const auto cross = [](glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; };
      const double area = cross(p[1] - p[0], p[2] - p[0]);
      const double l1 = cross(c - p[0], p[2] - p[0]) / area, l2 = cross(p[1] - p[0], c - p[0]) / area;
      return (1 - l1 - l2) / w[0] + l1 / w[1] + l2 / w[2];
    };
    int beyond = 0;
    for (int axis : {0, 1}) {
      const glass::RenderTarget target = render_derivatives(vertices, size, axis);
      EXPECT_TRUE(glass::testing::all_finite(target));
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
          if (target.color(x, y) != kUncovered && inverse_w(axis == 0 ? (x ^ 1) : x, axis == 1 ? (y ^ 1) : y) < -1e-3) ++beyond;
    }
    EXPECT_GE(beyond, 1) << "no quad neighbour lies beyond the horizon: the test does not reach the fallback";
    glass::RenderTarget target(size, size, {.depth = false});
    target.clear(vec4(0));
    glass::draw(target, vertices, std::vector<std::uint32_t>{0, 1, 2}, GradShader{&sampler});
    EXPECT_TRUE(glass::testing::all_finite(target));
  }
}

}  // namespace

namespace {

// A point footprint (zero derivatives) is one probe of the base level, exactly: no
// anisotropic probes, no rounding from averaging sixteen copies.
TEST(SamplerAnisotropic, APointFootprintIsOneExactProbe) {
  const glass::Texture t = random_texture(64, 64, 15);
  for (vec2 uv : {vec2(0.3f, 0.7f), vec2(0.01f, 0.99f)})
    EXPECT_EQ(glass::texture_grad(anisotropic(t, 16), uv, {0, 0}, {0, 0}), glass::texture_lod(anisotropic(t, 16), uv, 0.0f));
}

// GL clamps a coordinate of +infinity to the far edge under clamp-to-edge; NaN reads as 0.
TEST(SamplerNonFinite, InfinityClampsToItsEdge) {
  const glass::MipLevel level = level_4x2();
  const float inf = std::numeric_limits<float>::infinity();
  const glass::SamplerState s = state(Wrap::clamp_to_edge, Wrap::clamp_to_edge);
  EXPECT_EQ(glass::sample_nearest(level, {inf, inf}, s), T(3, 1));
  EXPECT_EQ(glass::sample_nearest(level, {-inf, -inf}, s), T(0, 0));
  EXPECT_EQ(glass::sample_bilinear(level, {inf, -inf}, s), T(3, 0));
  EXPECT_EQ(glass::sample_nearest(level, {std::nanf(""), 0.9f}, s), T(0, 1));
  const glass::SamplerState border = state(Wrap::clamp_to_border, Wrap::clamp_to_border);
  EXPECT_EQ(glass::sample_nearest(level, {inf, 0.25f}, border), kBorderColor);
}

}  // namespace

// ---- 8 lanes at once: every lane reads the float path's bits -------------------------------

// Random texels (fractions that no blend rounds the same by accident), odd and power-of-two
// sizes, and coordinates that land inside, on the seams and far outside: each lane of
// texture(), texture_lod() and texture_grad() over a WVec2, with a random mask, must be the
// float call's result bit for bit and count the same samples and texels. A gather that read a
// neighbouring texel, swapped two lanes or two channels, or blended in another order fails.
glass::Texture random_texture(std::mt19937& rng, int width, int height) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  glass::Image picture(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) picture.at(x, y) = vec4(unit(rng), unit(rng), unit(rng), unit(rng));
  return glass::Texture(picture);
}

bool same_bits(const vec4& a, const vec4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
std::string text(const vec4& v) {
  char s[120];
  std::snprintf(s, sizeof s, "(%.9g, %.9g, %.9g, %.9g)", v.x, v.y, v.z, v.w);
  return s;
}

TEST(SamplerLanes, EveryLaneReadsTheFloatPathsBits) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<float> near_unit(-0.1f, 1.1f), far(-40.0f, 40.0f), lod(-2.0f, 9.0f),
      small(-0.05f, 0.05f);
  const glass::Filter filters[] = {glass::Filter::nearest, glass::Filter::linear};
  const glass::MipFilter mips[] = {glass::MipFilter::none, glass::MipFilter::nearest, glass::MipFilter::linear};
  const Wrap wraps[] = {Wrap::repeat, Wrap::mirrored_repeat, Wrap::clamp_to_edge, Wrap::clamp_to_border};
  int gathered_blocks = 0;
  for (const auto& [w, h] : {std::pair{64, 64}, std::pair{37, 23}, std::pair{1, 9}, std::pair{256, 128}}) {
    const glass::Texture texture = random_texture(rng, w, h);
    for (int round = 0; round < 600; ++round) {
      glass::SamplerState s;
      s.mag_filter = filters[rng() % 2], s.min_filter = filters[rng() % 2], s.mip_filter = mips[rng() % 3];
      s.wrap_u = wraps[rng() % 4], s.wrap_v = wraps[rng() % 4];
      s.border_color = vec4(0.25f, 0.5f, 0.75f, 1.0f);
      s.max_anisotropy = rng() % 4 == 0 ? 4 : 1;
      const glass::Sampler2D sampler{&texture, s};
      // Most rounds keep the lanes near one another (a block of pixels), so that the gather
      // applies; some spread them (the per-lane fallback).
      const bool spread = rng() % 5 == 0;
      const vec2 base(near_unit(rng), near_unit(rng));
      const float base_lod = lod(rng);
      glass::WVec2 uv, dx, dy;
      glass::WFloat lods;
      glass::WMask active(false);
      for (int l = 0; l < glass::kWideLanes; ++l) {
        const auto i = std::size_t(l);
        uv.x[i] = spread ? far(rng) : base.x + small(rng) * 0.2f;
        uv.y[i] = spread ? far(rng) : base.y + small(rng) * 0.2f;
        dx.x[i] = small(rng), dx.y[i] = small(rng) * 0.1f, dy.x[i] = small(rng) * 0.1f, dy.y[i] = small(rng);
        lods[i] = spread ? lod(rng) : base_lod + small(rng);
        active[i] = rng() % 8 != 0;
      }
      for (int call = 0; call < 3; ++call) {
        glass::counters() = {};
        const glass::WVec4 wide = call == 0   ? glass::texture(sampler, uv, active)
                                  : call == 1 ? glass::texture_lod(sampler, uv, lods, active)
                                              : glass::texture_grad(sampler, uv, dx, dy, active);
        const glass::SimulationCounters wide_counts = glass::counters();
        glass::counters() = {};
        for (int l = 0; l < glass::kWideLanes; ++l) {
          if (!glass::lane(active, l)) continue;  // an inactive lane's value is never used
          const vec2 p = uv.lane(l);
          const vec4 expected = call == 0   ? glass::texture(sampler, p)
                                : call == 1 ? glass::texture_lod(sampler, p, glass::lane(lods, l))
                                            : glass::texture_grad(sampler, p, dx.lane(l), dy.lane(l));
          ASSERT_TRUE(same_bits(wide.lane(l), expected))
              << "lane " << l << " of call " << call << " on " << w << "x" << h << ", round " << round << ": "
              << text(wide.lane(l)) << " against the float path's " << text(expected);
        }
        ASSERT_EQ(wide_counts.texture_samples, glass::counters().texture_samples);
        ASSERT_EQ(wide_counts.texels_fetched, glass::counters().texels_fetched) << "call " << call;
        if (!spread && s.mag_filter == glass::Filter::linear && s.min_filter == glass::Filter::linear) ++gathered_blocks;
      }
    }
  }
  EXPECT_GT(gathered_blocks, 1000);  // rounds where the gather applies, not only the fallback
}
