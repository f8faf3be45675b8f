// The stability suite, textures: coordinates and derivatives no sane shader passes, textures
// one texel wide, footprints with no shape. Each case a named TEST with what must hold.
//
// The value range. Every filter Glass has (nearest, bilinear, trilinear, the anisotropic probes'
// average, the box-filtered mipmaps) is a convex combination of texels (and, under
// clamp_to_border, the border colour): weights >= 0 that sum to 1. So every result lies within
// [min, max] of those values, per channel. Float rounding of the weights may step outside by a
// few ulps, so the check allows 1e-6 of the largest magnitude (measured: see the tests' output).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::Filter;
using glass::MipFilter;
using glass::SamplerState;
using glass::Texture;
using glass::vec2;
using glass::vec4;
using glass::Wrap;

constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNan = std::nanf("");
constexpr float kMax = std::numeric_limits<float>::max();
constexpr float kDenormal = std::numeric_limits<float>::denorm_min();

constexpr Wrap kWraps[4] = {Wrap::repeat, Wrap::mirrored_repeat, Wrap::clamp_to_edge, Wrap::clamp_to_border};
const vec4 kBorder(5, -3, 0.5f, 1);  // outside the texels' range in r and g: a border leak would show

// Coordinates no sane shader passes: negative, tiny negative (u − floor(u) rounds to 1), huge
// (1e7: no fraction left in float), the largest float, infinities, NaN, a denormal, −0.
const std::vector<float> kCoords = {-0.3f, -1e-8f, -1.75f, -123.456f, 1e7f, -1e7f, 1e7f + 1.0f, 3e38f, -kMax,
                                    kInf,  -kInf,  kNan,   kDenormal, -0.0f, 0.999999f, 1.0f, 2.0f};

std::vector<vec2> odd_uvs() {
  std::vector<vec2> uvs;
  const std::size_t n = kCoords.size();
  for (std::size_t i = 0; i < n; ++i) {
    uvs.push_back({kCoords[i], kCoords[(i * 5 + 3) % n]});
    uvs.push_back({kCoords[i], 0.3f});
    uvs.push_back({0.6f, kCoords[i]});
  }
  return uvs;
}

Texture random_texture(int w, int h, unsigned seed) {
  glass::Image image(w, h);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(-1.0f, 2.0f);
  // Drawn one call at a time, last first (GCC's order), so a seed names the same texels under GCC and clang.
  for (vec4& p : image.pixels)
    for (int c = 3; c >= 0; --c) p[c] = value(rng);
  return Texture(image);
}

// The textures every case samples: 1x1, 1xN and Nx1 (odd and a power of two), odd sizes, square.
std::vector<Texture> textures() {
  std::vector<Texture> t;
  unsigned seed = 60;
  for (auto [w, h] : {std::pair{1, 1}, {1, 7}, {7, 1}, {1, 8}, {5, 3}, {16, 16}, {13, 4}}) t.push_back(random_texture(w, h, seed++));
  return t;
}

struct Range {
  vec4 lo{kInf}, hi{-kInf};
  void add(vec4 c) { lo = glm::min(lo, c), hi = glm::max(hi, c); }
};

Range texel_range(const Texture& t) {
  Range r;
  for (int j = 0; j < t.height(); ++j)
    for (int i = 0; i < t.width(); ++i) r.add(t.texel(i, j));
  return r;
}

// How far c lies outside [lo, hi] (0 inside), the largest over the channels; infinity if not finite.
float excursion(vec4 c, const Range& r) {
  float worst = 0;
  for (int k = 0; k < 4; ++k) {
    if (!std::isfinite(c[k])) return kInf;
    worst = std::max({worst, r.lo[k] - c[k], c[k] - r.hi[k]});
  }
  return worst;
}

// Every sampler state: wraps per axis, magnification and minification filters, mip filters,
// anisotropy off and at its maximum.
std::vector<SamplerState> states() {
  std::vector<SamplerState> out;
  for (Wrap u : kWraps)
    for (Wrap v : kWraps)
      for (Filter mag : {Filter::nearest, Filter::linear})
        for (Filter min : {Filter::nearest, Filter::linear})
          for (MipFilter mip : {MipFilter::none, MipFilter::nearest, MipFilter::linear})
            for (int aniso : {1, 16}) {
              SamplerState s;
              s.wrap_u = u, s.wrap_v = v, s.mag_filter = mag, s.min_filter = min, s.mip_filter = mip;
              s.max_anisotropy = aniso;
              s.border_color = kBorder;
              out.push_back(s);
            }
  return out;
}

// Checks results against a texture's range: its texels, and the border under clamp_to_border.
Range sampled_range(const Texture& t, const SamplerState& s) {
  Range r = texel_range(t);
  if (s.wrap_u == Wrap::clamp_to_border || s.wrap_v == Wrap::clamp_to_border) r.add(s.border_color);
  return r;
}

struct RangeCheck {
  float tolerance = 0, worst = 0;
  long samples = 0;
  ::testing::AssertionResult operator()(vec4 c, const Range& r) {
    const float e = excursion(c, r);
    ++samples;
    worst = std::max(worst, e);
    if (e <= tolerance) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "(" << c.r << ", " << c.g << ", " << c.b << ", " << c.a << ") is " << e
                                         << " outside the range";
  }
};

float tolerance(const std::vector<Texture>& ts) {
  float m = std::max({std::abs(kBorder.r), std::abs(kBorder.g), 1.0f});
  for (const Texture& t : ts) {
    const Range r = texel_range(t);
    for (int k = 0; k < 4; ++k) m = std::max({m, std::abs(r.lo[k]), std::abs(r.hi[k])});
  }
  return 1e-6f * m;
}

std::string size(const Texture& t) { return std::to_string(t.width()) + "x" + std::to_string(t.height()); }

std::string where(vec2 uv, const SamplerState& s) {
  return "uv (" + std::to_string(uv.x) + ", " + std::to_string(uv.y) + ") wraps " + std::to_string(int(s.wrap_u)) +
         "/" + std::to_string(int(s.wrap_v)) + " filters " + std::to_string(int(s.mag_filter)) + "/" +
         std::to_string(int(s.min_filter)) + "/" + std::to_string(int(s.mip_filter)) + " aniso " +
         std::to_string(s.max_anisotropy);
}

// Negative, tiny negative, huge (1e7, 3e38, −FLT_MAX), NaN and ±Inf coordinates, under every wrap
// mode (per axis) and every filter: texture() and texture_lod() at levels from −∞ to +∞ and NaN
// give finite texels within the texels' range (and the border colour's, under clamp_to_border).
TEST(StabilityTexture, NegativeHugeNanAndInfUvsGiveTexelsInRangeForEveryWrapAndFilter) {
  const std::vector<Texture> ts = textures();
  RangeCheck check{tolerance(ts)};
  const std::vector<vec2> uvs = odd_uvs();
  for (const Texture& t : ts)
    for (const SamplerState& s : states()) {
      const glass::Sampler2D sampler{&t, s};
      const Range range = sampled_range(t, s);
      for (vec2 uv : uvs) {
        ASSERT_TRUE(check(glass::texture(sampler, uv), range)) << "texture " << where(uv, s) << " " << size(t);
        for (float lod : {-kInf, -1.0f, 0.5f, 0.75f, 1.5f, 2.5f, 1e30f, kInf, kNan})
          ASSERT_TRUE(check(glass::texture_lod(sampler, uv, lod), range))
              << "texture_lod " << lod << " " << where(uv, s) << " " << size(t);
      }
    }
  std::printf("  %ld samples, worst excursion outside [min, max] %.3g (allowed %.3g)\n", check.samples, check.worst,
              check.tolerance);
}

// 1x1 and 1xN (and Nx1) textures: the mip chain has floor(log2(max(w, h))) + 1 levels, each
// halving the long axis (floor, at least 1) while the 1-texel axis stays 1; each level's texels
// stay in the base range and their mean is the base mean (area-weighted box filter, to 1e-6);
// the last level is 1x1; a 1x1 texture is its own chain, reads its texel at every level.
TEST(StabilityTexture, OneByOneAndOneByNTexturesHaveTheRightMipLevels) {
  const auto mean = [](const glass::MipLevel& l) {
    glm::dvec4 sum(0);
    for (const vec4& c : l.texels) sum += glm::dvec4(c);
    return sum / double(l.texels.size());
  };
  for (auto [w, h] : {std::pair{1, 1}, {1, 2}, {1, 7}, {7, 1}, {1, 8}, {8, 1}, {1, 1000}, {3, 1}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const Texture t = random_texture(w, h, unsigned(w * 1000 + h));
    const int levels = int(std::floor(std::log2(double(std::max(w, h))))) + 1;
    ASSERT_EQ(t.level_count(), levels);
    const Range base = texel_range(t);
    const glm::dvec4 base_mean = mean(t.level(0));
    int lw = w, lh = h;
    for (int n = 0; n < levels; ++n) {
      const glass::MipLevel& l = t.level(n);
      EXPECT_EQ(l.width, lw) << "level " << n;
      EXPECT_EQ(l.height, lh) << "level " << n;
      ASSERT_EQ(l.texels.size(), std::size_t(lw) * std::size_t(lh));
      for (const vec4& c : l.texels) EXPECT_LE(excursion(c, base), 1e-6f) << "level " << n;
      const glm::dvec4 d = glm::abs(mean(l) - base_mean);
      EXPECT_LT(std::max({d.x, d.y, d.z, d.w}), 1e-6) << "level " << n << " keeps the mean";
      lw = glass::next_mip_size(lw), lh = glass::next_mip_size(lh);
    }
    EXPECT_EQ(t.level(levels - 1).width, 1);
    EXPECT_EQ(t.level(levels - 1).height, 1);
    EXPECT_EQ(&t.level(levels + 5), &t.level(levels - 1)) << "levels past the chain clamp to the last";
    EXPECT_TRUE(t.mipmaps_built());
  }
  // A 1x1 texture: one level, and every read (any uv, level, filter; not the border) is its texel.
  const Texture one = random_texture(1, 1, 1);
  EXPECT_EQ(one.level_count(), 1);
  EXPECT_EQ(&one.level(3), &one.level(0));
  const vec4 texel = one.texel(0, 0);
  for (const SamplerState& s : states()) {
    if (s.wrap_u == Wrap::clamp_to_border || s.wrap_v == Wrap::clamp_to_border) continue;
    const glass::Sampler2D sampler{&one, s};
    for (vec2 uv : odd_uvs())
      for (float lod : {-kInf, 0.0f, 0.5f, 3.0f, kInf, kNan}) {
        const vec4 d = glm::abs(glass::texture_lod(sampler, uv, lod) - texel);
        ASSERT_LE(std::max({d.r, d.g, d.b, d.a}), 1e-6f * 2) << where(uv, s) << " lod " << lod;
      }
  }
}

// The level of detail from zero, infinite and NaN derivatives: texture_lod(texture, state, ...)
// is never NaN; zero derivatives select min_lod (the base level), infinite or NaN ones max_lod
// (the coarsest), bias and clamps included. texture_grad with them reads finite texels in range;
// with zero derivatives exactly what texture() reads (magnification), with infinite ones (no
// anisotropy) exactly what texture_lod(+∞) reads.
TEST(StabilityTexture, LodFromZeroInfiniteAndNanDerivatives) {
  const std::vector<Texture> ts = textures();
  for (const Texture& t : ts)
    for (float bias : {0.0f, -2.5f, 3.0f})
      for (auto [lo, hi] : {std::pair{-1000.0f, 1000.0f}, {0.5f, 2.0f}, {-kInf, kInf}}) {
        SamplerState s;
        s.lod_bias = bias, s.min_lod = lo, s.max_lod = hi;
        EXPECT_EQ(glass::texture_lod(t, s, vec2(0), vec2(0)), lo);
        EXPECT_EQ(glass::texture_lod(t, s, vec2(0, -0.0f), vec2(-0.0f, 0)), lo);
        for (vec2 d : {vec2(kInf, 0), vec2(0, -kInf), vec2(kNan, 0), vec2(kNan, kInf)}) {
          EXPECT_EQ(glass::texture_lod(t, s, d, vec2(0)), hi);
          EXPECT_EQ(glass::texture_lod(t, s, vec2(0.01f), d), hi);
        }
        const float mid = glass::texture_lod(t, s, vec2(kMax, kMax), vec2(kDenormal, 0));  // overflows in float, not in double
        EXPECT_FALSE(std::isnan(mid));
        EXPECT_TRUE(mid >= lo && mid <= hi) << mid;
      }
  RangeCheck check{tolerance(ts)};
  for (const Texture& t : ts)
    for (const SamplerState& s : states()) {
      const glass::Sampler2D sampler{&t, s};
      const Range range = sampled_range(t, s);
      for (vec2 uv : {vec2(0.3f, 0.7f), vec2(-2.2f, 5.1f), vec2(1e7f, kNan), vec2(kInf, 0.5f)}) {
        const vec4 zero = glass::texture_grad(sampler, uv, vec2(0), vec2(0));
        EXPECT_TRUE(check(zero, range)) << "zero derivatives " << where(uv, s) << " " << size(t);
        EXPECT_EQ(zero, glass::texture(sampler, uv)) << where(uv, s);
        for (vec2 d : {vec2(kInf, 0), vec2(-kInf, kInf), vec2(kNan, 0), vec2(kNan, kNan)})
          for (bool which : {false, true}) {
            const vec4 c = which ? glass::texture_grad(sampler, uv, d, vec2(0.01f, 0))
                                 : glass::texture_grad(sampler, uv, vec2(0), d);
            EXPECT_TRUE(check(c, range)) << "non-finite derivatives " << where(uv, s) << " " << size(t);
            if (s.max_anisotropy == 1) {
              EXPECT_EQ(c, glass::texture_lod(sampler, uv, kInf)) << where(uv, s);
            }
          }
      }
    }
}

// Anisotropic filtering with footprints that have no shape: one axis of zero length (a line:
// the most probes), both axes equal (a circle: one probe, exactly the isotropic result), one axis
// infinite (or NaN), both tiny (denormal) or huge, an axis ratio that overflows (1e30 : 1e-30),
// and max_anisotropy outside 1..16 (clamped): finite texels within the texels' range.
TEST(StabilityTexture, AnisotropyWithDegenerateFootprints) {
  const std::vector<Texture> ts = textures();
  RangeCheck check{tolerance(ts)};
  const std::vector<std::pair<vec2, vec2>> footprints = {
      {vec2(0.2f, 0.1f), vec2(0)},         {vec2(0), vec2(0, 0.5f)},           {vec2(1e-3f, 0), vec2(0)},
      {vec2(0.05f, 0.05f), vec2(0.05f, -0.05f)}, {vec2(0.3f, 0), vec2(0, 0.3f)},  {vec2(kInf, 0), vec2(0, 0.01f)},
      {vec2(0.01f, 0), vec2(0, -kInf)},    {vec2(kNan, 0.2f), vec2(0.1f, 0)},   {vec2(kDenormal, 0), vec2(0, kDenormal)},
      {vec2(1e30f, 0), vec2(0, 1e-30f)},   {vec2(1e30f, 1e30f), vec2(-1e30f, 1e30f)}, {vec2(kMax, 0), vec2(0, kMax)}};
  for (const Texture& t : ts)
    for (SamplerState s : states())
      for (int aniso : {s.max_anisotropy, 0, -3, 1000}) {
        s.max_anisotropy = aniso;
        const glass::Sampler2D sampler{&t, s};
        SamplerState off = s;
        off.max_anisotropy = 1;
        const glass::Sampler2D isotropic{&t, off};
        const Range range = sampled_range(t, s);
        for (vec2 uv : {vec2(0.3f, 0.7f), vec2(-0.9f, 12.25f), vec2(1e7f, -1e7f), vec2(kNan, -kInf)})
          for (const auto& [dx, dy] : footprints) {
            const vec4 c = glass::texture_grad(sampler, uv, dx, dy);
            ASSERT_TRUE(check(c, range)) << "footprint (" << dx.x << ", " << dx.y << "), (" << dy.x << ", " << dy.y
                                         << ") " << where(uv, s) << " " << size(t);
            // Equal finite axes need one probe: the isotropic result exactly.
            const float px = glass::footprint_texels(t, dx, vec2(0)), py = glass::footprint_texels(t, dy, vec2(0));
            if (px == py && std::isfinite(px)) {
              EXPECT_EQ(c, glass::texture_grad(isotropic, uv, dx, dy)) << where(uv, s);
            }
          }
      }
  std::printf("  %ld samples, worst excursion outside [min, max] %.3g (allowed %.3g)\n", check.samples, check.worst,
              check.tolerance);
}

}  // namespace
