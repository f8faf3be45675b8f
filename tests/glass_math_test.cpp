// Glass's log2, exp2 and pow (rasterizer/glass_math.hpp): accuracy in ulps against the C
// library's double-precision functions (which are within about half a double ulp, i.e.
// ~1e-9 of a float ulp: as good as exact here), on dense sweeps; every special value the
// header's table promises; the exact cases; and, for every swept input, that the 8-lane
// WFloat overloads give the same bits as the scalar ones (docs/pipeline.md: the scalar path is
// the specification, the wide path is proven equal).
//
// Error measure: |result - ref| / ulp(f), with ref the double reference and f the float
// nearest ref, computed in double. A correctly rounded result scores <= 0.5; the bound
// asserted is 1. An infinite result counts as 2^128 (the next float after FLT_MAX were the
// exponent range one larger), so an overflow to inf of a true value above FLT_MAX + ulp/2
// scores <= 0.5 and a spurious one scores large.
//
// Sweep sizes: an optimised build runs the full sweeps (~5 s at -O2, ~10 s in the asan
// preset's -O1 with sanitizers). Without optimisation (__OPTIMIZE__ undefined: -O0, the Debug
// build) the same work takes ~16 times as long (~30 times with clang), so every sweep takes
// an 8 times sparser stride (kSparse): ~10 s with GCC, ~22 s with clang. The special and
// exact cases are the same in both.
#include <gtest/gtest.h>

#include <bit>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "glass_math.hpp"

namespace {

using glass::WFloat;

#if defined(__OPTIMIZE__)
constexpr std::uint32_t kSparse = 1;
#else
constexpr std::uint32_t kSparse = 8;  // -O0: see the header comment
#endif

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kMinDenormal = 0x1p-149f;

std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x); }
float from_bits(std::uint32_t b) { return std::bit_cast<float>(b); }

// The same float, NaN equal to NaN whatever its payload, +0 and -0 different.
bool same(float a, float b) { return (std::isnan(a) && std::isnan(b)) || bits(a) == bits(b); }

// ulp of the float nearest ref (FLT_MAX's ulp where that float is inf).
double ulp_of_nearest(double ref) {
  const double f = std::fabs(double(float(ref)));
  if (std::isinf(f)) return 0x1p104;
  if (f < 0x1p-126) return 0x1p-149;
  int e = 0;
  std::frexp(f, &e);  // f = m 2^e, m in [1/2, 1): a float's ulp is 2^(e - 24)
  return std::ldexp(1.0, e - 24);
}

double ulp_error(float got, double ref) {
  if (std::isnan(ref)) return std::isnan(got) ? 0 : kInf;
  if (std::isnan(got)) return kInf;
  const double g = std::isinf(got) ? std::copysign(0x1p128, double(got)) : double(got);
  const double r = std::fmax(-0x1p128, std::fmin(0x1p128, ref));
  return std::fabs(g - r) / ulp_of_nearest(ref);
}

// One function's sweep: inputs are gathered 8 at a time, so that each batch is computed
// once by the scalar overload (lane by lane), once by the wide overload, and once by the
// double reference. Keeps the worst error and its input, and counts results that are not
// float(reference) (not correctly rounded, up to the reference's own ~1e-9 ulp), those of
// them where the true value is exactly halfway between two floats (a denormal pow result
// can be: the double inside is then a hair to one side, and either neighbour is 0.5 ulp
// off), and lanes where wide and scalar differ.
template <class Scalar, class Wide, class Ref>
class Sweep {
 public:
  Sweep(const char* name, Scalar scalar, Wide wide, Ref ref) : name_(name), scalar_(scalar), wide_(wide), ref_(ref) {}

  void add(float x, float y = 0) {
    xs_[n_] = x;
    ys_[n_] = y;
    if (++n_ == glass::kWideLanes) flush();
  }

  void flush() {
    if (n_ == 0) return;
    for (int i = n_; i < glass::kWideLanes; ++i) xs_[i] = xs_[0], ys_[i] = ys_[0];  // pad a last, short batch
    alignas(32) float wide[glass::kWideLanes];
    glass::store_lanes(wide_(glass::load_lanes(xs_), glass::load_lanes(ys_)), wide);
    for (int i = 0; i < n_; ++i) {
      const float got = scalar_(xs_[i], ys_[i]);
      const double ref = ref_(double(xs_[i]), double(ys_[i]));
      const double err = ulp_error(got, ref);
      ++count_;
      if (!same(got, float(ref))) {
        ++not_correctly_rounded_;
        if (err == 0.5) ++ties_;  // the true value is a midpoint: either neighbour is 0.5 ulp away
      }
      if (err > worst_) worst_ = err, worst_x_ = xs_[i], worst_y_ = ys_[i], worst_got_ = got, worst_ref_ = ref;
      if (!same(got, wide[i])) {
        if (wide_mismatches_++ == 0)
          ADD_FAILURE() << name_ << " wide != scalar at x = " << xs_[i] << " y = " << ys_[i] << ": " << wide[i]
                        << " vs " << got;
      }
    }
    n_ = 0;
  }

  // Assert the bounds, print the worst case (for docs/pipeline.md) and record it in the XML.
  void report(bool binary) {
    flush();
    char line[512];
    if (binary)
      std::snprintf(line, sizeof line,
                    "%s: max %.7f ulp at x = %.9g (%a), y = %.9g (%a): got %.9g, ref %.17g; %" PRIu64 " of %" PRIu64
                    " not float(ref), %" PRIu64 " of them exact ties",
                    name_, worst_, worst_x_, worst_x_, worst_y_, worst_y_, worst_got_, worst_ref_,
                    not_correctly_rounded_, count_, ties_);
    else
      std::snprintf(line, sizeof line,
                    "%s: max %.7f ulp at x = %.9g (%a): got %.9g, ref %.17g; %" PRIu64 " of %" PRIu64
                    " not float(ref), %" PRIu64 " of them exact ties",
                    name_, worst_, worst_x_, worst_x_, worst_got_, worst_ref_, not_correctly_rounded_, count_, ties_);
    std::printf("  %s\n", line);
    ::testing::Test::RecordProperty(std::string(name_) + "_max_ulp", std::to_string(worst_));
    ::testing::Test::RecordProperty(std::string(name_) + "_worst_case", line);
    EXPECT_LE(worst_, 1.0) << line;
    // The header's stronger claim, correctly rounded but for exact midpoints, allowing one
    // in a million for the reference's own rounding: one polynomial degree fewer in log2 or
    // exp2 (errors ~1e-14) misrounds 4 to 90 in a million here, and fails this.
    EXPECT_LE(not_correctly_rounded_ - ties_, count_ / 1000000) << line;
    EXPECT_EQ(wide_mismatches_, 0u) << name_ << ": lanes where WFloat differs from float";
    EXPECT_GT(count_, 0u);
  }

 private:
  const char* name_;
  Scalar scalar_;
  Wide wide_;
  Ref ref_;
  alignas(32) float xs_[glass::kWideLanes] = {};
  alignas(32) float ys_[glass::kWideLanes] = {};
  int n_ = 0;
  std::uint64_t count_ = 0, not_correctly_rounded_ = 0, ties_ = 0, wide_mismatches_ = 0;
  double worst_ = 0, worst_ref_ = 0;
  float worst_x_ = 0, worst_y_ = 0, worst_got_ = 0;
};

auto log2_sweep() {
  return Sweep("log2", [](float x, float) { return glass::log2(x); },
               [](const WFloat& x, const WFloat&) { return glass::log2(x); },
               [](double x, double) { return std::log2(x); });
}
auto exp2_sweep() {
  return Sweep("exp2", [](float x, float) { return glass::exp2(x); },
               [](const WFloat& x, const WFloat&) { return glass::exp2(x); },
               [](double x, double) { return std::exp2(x); });
}
auto pow_sweep(const char* name) {
  return Sweep(name, [](float x, float y) { return glass::pow(x, y); },
               [](const WFloat& x, const WFloat& y) { return glass::pow(x, y); },
               [](double x, double y) { return std::pow(x, y); });
}

// Every lane of the wide overload on a broadcast argument, and the scalar one: the same bits.
float log2_both(float x) {
  const float s = glass::log2(x);
  const WFloat w = glass::log2(WFloat(x));
  for (int i = 0; i < glass::kWideLanes; ++i) EXPECT_TRUE(same(glass::lane(w, i), s)) << "log2 wide at " << x;
  return s;
}
float exp2_both(float x) {
  const float s = glass::exp2(x);
  const WFloat w = glass::exp2(WFloat(x));
  for (int i = 0; i < glass::kWideLanes; ++i) EXPECT_TRUE(same(glass::lane(w, i), s)) << "exp2 wide at " << x;
  return s;
}
float pow_both(float x, float y) {
  const float s = glass::pow(x, y);
  const WFloat w = glass::pow(WFloat(x), WFloat(y));
  for (int i = 0; i < glass::kWideLanes; ++i)
    EXPECT_TRUE(same(glass::lane(w, i), s)) << "pow wide at " << x << ", " << y;
  return s;
}

#define EXPECT_SAME(got, want) EXPECT_PRED2(same, got, want)

// --- Accuracy sweeps -------------------------------------------------------------------------

// Every 32nd positive finite float, 2^-149 (the least denormal) to FLT_MAX: ~2^26 inputs
// spread evenly over every binade; then all of [1/2, 2), where log2 is near 0 and the
// relative accuracy of a result near 0 is hardest.
TEST(GlassMath, Log2AccuracyAndWideEqualsScalar) {
  auto sweep = log2_sweep();
  for (std::uint32_t b = 1; b < bits(kInf); b += 32 * kSparse) sweep.add(from_bits(b));
  for (std::uint32_t b = bits(0.5f); b < bits(2.0f); b += kSparse) sweep.add(from_bits(b));
  sweep.report(false);
}

// Every 64th float of [-150, 128] by representation (dense near 0, where 2^x is near 1),
// 2^24 points evenly spaced in value (dense at the ends), and every float of [-150, -125]
// (results in the denormal range, where the one rounding is to fewer bits) and of [127, 128]
// (up to overflow).
TEST(GlassMath, Exp2AccuracyAndWideEqualsScalar) {
  auto sweep = exp2_sweep();
  for (std::uint32_t b = 0; b <= bits(128.0f); b += 64 * kSparse) sweep.add(from_bits(b));
  for (std::uint32_t b = 0x80000000u; b <= bits(-150.0f); b += 64 * kSparse) sweep.add(from_bits(b));
  const int n = (1 << 24) / int(kSparse);
  for (int i = 0; i <= n; ++i) sweep.add(float(-150.0 + 278.0 * i / n));
  for (std::uint32_t b = bits(-125.0f); b <= bits(-150.0f); b += kSparse) sweep.add(from_bits(b));
  for (std::uint32_t b = bits(127.0f); b <= bits(128.0f); b += kSparse) sweep.add(from_bits(b));
  sweep.report(false);
}

// The specular use: x = n·h in (0, 1], y = shininess in [0, 2048]. x on an even grid of
// 2048 values and on the last 1024 floats below 1 by stride (1 - x down to ~2^-10, where a
// high exponent still leaves a visible highlight), y on an even grid of 4097 values (every
// integer shininess and the halves between, plus fractions).
TEST(GlassMath, PowSpecularGridAndWideEqualsScalar) {
  auto sweep = pow_sweep("pow_specular");
  const int nx = 2048 / int(kSparse), ny = 4096;
  for (int i = 1; i <= nx + 1024 / int(kSparse); ++i) {
    const float x = i <= nx ? float(double(i) / nx) : from_bits(bits(1.0f) - std::uint32_t(i - nx) * 8 * kSparse);
    for (int j = 0; j <= ny; ++j) sweep.add(x, float(2048.0 * j / ny));
  }
  sweep.report(true);
}

// A random sample (fixed seed) over x in (0, 1e6], y in [-100, 100]: half with x uniform
// (mostly large x: the results overflow or underflow often, and must round to inf and 0),
// half with log2(x) uniform in [-30, log2(1e6)] (every scale of x, with results in range).
TEST(GlassMath, PowRandomAndWideEqualsScalar) {
  auto sweep = pow_sweep("pow_random");
  std::mt19937 rng(20240613);
  std::uniform_real_distribution<float> ux(0.0f, 1e6f), uy(-100.0f, 100.0f);
  std::uniform_real_distribution<double> ue(-30.0, std::log2(1e6));
  const int n = (1 << 22) / int(kSparse);
  for (int i = 0; i < n; ++i) {
    float x = i % 2 ? ux(rng) : float(std::exp2(ue(rng)));
    if (x <= 0.0f || x > 1e6f) x = 1e6f;
    sweep.add(x, uy(rng));
  }
  sweep.report(true);
}

// --- Exact cases ------------------------------------------------------------------------------

TEST(GlassMath, Log2OfPowersOfTwoIsExact) {
  for (int k = -149; k <= 127; ++k) EXPECT_SAME(log2_both(std::ldexp(1.0f, k)), float(k)) << "2^" << k;
  EXPECT_SAME(log2_both(1.0f), 0.0f);  // +0, not -0
}

TEST(GlassMath, Exp2OfIntegersIsExact) {
  for (int k = -149; k <= 127; ++k) EXPECT_SAME(exp2_both(float(k)), std::ldexp(1.0f, k)) << "2^" << k;
  EXPECT_SAME(exp2_both(0.0f), 1.0f);
  EXPECT_SAME(exp2_both(-0.0f), 1.0f);
  EXPECT_SAME(exp2_both(128.0f), kInf);
  EXPECT_SAME(exp2_both(-150.0f), 0.0f);             // 2^-150 is half the least denormal: ties to even, 0
  EXPECT_SAME(exp2_both(-149.5f), kMinDenormal);     // 0.71 of it rounds up
  EXPECT_SAME(exp2_both(-151.0f), 0.0f);
}

TEST(GlassMath, PowExactCases) {
  // pow(x, 1) = x and pow(x, 2) within 1 ulp of x*x (both correctly rounded up to their own
  // half ulp), pow(x, 0.5) within 1 ulp of sqrt(x), on every 4096th positive finite float.
  for (std::uint32_t b = 1; b < bits(kInf); b += 4096 * kSparse) {
    const float x = from_bits(b);
    EXPECT_SAME(pow_both(x, 1.0f), x);
    const float p2 = pow_both(x, 2.0f), xx = x * x;
    EXPECT_LE(std::abs(std::int64_t(bits(p2)) - std::int64_t(bits(xx))), 1) << x << "^2: " << p2 << " vs " << xx;
    const float ph = pow_both(x, 0.5f), sq = std::sqrt(x);
    EXPECT_LE(std::abs(std::int64_t(bits(ph)) - std::int64_t(bits(sq))), 1) << x << "^0.5: " << ph << " vs " << sq;
  }
  // Powers of two: log2 is exact, so is y log2(x) here, and so is 2^(integer).
  EXPECT_SAME(pow_both(4.0f, 0.5f), 2.0f);
  EXPECT_SAME(pow_both(2.0f, 10.0f), 1024.0f);
  EXPECT_SAME(pow_both(0.5f, 149.0f), kMinDenormal);
  EXPECT_SAME(pow_both(0.5f, 150.0f), 0.0f);
  EXPECT_SAME(pow_both(2.0f, 128.0f), kInf);
  EXPECT_SAME(pow_both(0.25f, -63.5f), 0x1p127f);
  EXPECT_SAME(pow_both(3.0f, 2.0f), 9.0f);
  EXPECT_SAME(pow_both(10.0f, 3.0f), 1000.0f);
}

// --- Special values (the header's table) -----------------------------------------------------

TEST(GlassMath, Log2SpecialValues) {
  EXPECT_SAME(log2_both(0.0f), -kInf);
  EXPECT_SAME(log2_both(-0.0f), -kInf);
  EXPECT_SAME(log2_both(kInf), kInf);
  for (float x : {-kMinDenormal, -0x1p-130f, -1.0f, -2.0f, -1e30f, -kInf}) EXPECT_TRUE(std::isnan(log2_both(x))) << x;
  EXPECT_TRUE(std::isnan(log2_both(kNaN)));
  EXPECT_TRUE(std::isnan(log2_both(-kNaN)));
  EXPECT_SAME(log2_both(kMinDenormal), -149.0f);
  EXPECT_SAME(log2_both(std::numeric_limits<float>::max()), 128.0f);  // 128 + log2(1 - 2^-24) rounds to 128
  EXPECT_SAME(log2_both(std::numeric_limits<float>::min()), -126.0f);
  EXPECT_SAME(log2_both(from_bits(3)), float(std::log2(3 * 0x1p-149)));  // 3 * 2^-149, a denormal
}

TEST(GlassMath, Exp2SpecialValues) {
  EXPECT_SAME(exp2_both(-kInf), 0.0f);
  EXPECT_SAME(exp2_both(kInf), kInf);
  EXPECT_TRUE(std::isnan(exp2_both(kNaN)));
  EXPECT_TRUE(std::isnan(exp2_both(-kNaN)));
  for (float x : {129.0f, 1000.0f, 1e30f, std::numeric_limits<float>::max()}) EXPECT_SAME(exp2_both(x), kInf) << x;
  for (float x : {-160.0f, -1000.0f, -1e30f, -std::numeric_limits<float>::max()}) EXPECT_SAME(exp2_both(x), 0.0f) << x;
  EXPECT_SAME(exp2_both(std::nextafter(128.0f, 0.0f)), float(std::exp2(double(std::nextafter(128.0f, 0.0f)))));
  EXPECT_SAME(exp2_both(kMinDenormal), 1.0f);
  EXPECT_SAME(exp2_both(-kMinDenormal), 1.0f);
}

TEST(GlassMath, PowSpecialValues) {
  const float dmin = kMinDenormal, fmax = std::numeric_limits<float>::max();
  // pow(x, +-0) = 1 for every x, NaN included.
  for (float x : {0.0f, -0.0f, dmin, 0.5f, 1.0f, 2.0f, fmax, kInf, -1.0f, -2.0f, -kInf, kNaN}) {
    EXPECT_SAME(pow_both(x, 0.0f), 1.0f) << x;
    EXPECT_SAME(pow_both(x, -0.0f), 1.0f) << x;
  }
  // pow(1, y) = 1 for every y, NaN included.
  for (float y : {0.0f, 1.0f, -1.0f, 0.5f, 2048.0f, 1e30f, -1e30f, dmin, kInf, -kInf, kNaN})
    EXPECT_SAME(pow_both(1.0f, y), 1.0f) << y;
  // pow(+-0, y > 0) = +0, pow(+-0, y < 0) = +inf (-0 taken as +0, whatever y's parity).
  for (float y : {dmin, 0.5f, 1.0f, 3.0f, 2048.0f, 1e30f, kInf}) {
    EXPECT_SAME(pow_both(0.0f, y), 0.0f) << y;
    EXPECT_SAME(pow_both(-0.0f, y), 0.0f) << y;
    EXPECT_SAME(pow_both(0.0f, -y), kInf) << -y;
    EXPECT_SAME(pow_both(-0.0f, -y), kInf) << -y;
  }
  // pow(+inf, y > 0) = +inf, pow(+inf, y < 0) = +0.
  for (float y : {dmin, 0.5f, 1.0f, 3.0f, 1e30f, kInf}) {
    EXPECT_SAME(pow_both(kInf, y), kInf) << y;
    EXPECT_SAME(pow_both(kInf, -y), 0.0f) << -y;
  }
  // pow(x > 0, +inf) = +inf for x > 1, +0 for x < 1; pow(x > 0, -inf) the other way round.
  for (float x : {std::nextafter(1.0f, 2.0f), 2.0f, 1e30f, fmax}) {
    EXPECT_SAME(pow_both(x, kInf), kInf) << x;
    EXPECT_SAME(pow_both(x, -kInf), 0.0f) << x;
  }
  for (float x : {std::nextafter(1.0f, 0.0f), 0.5f, 1e-30f, dmin}) {
    EXPECT_SAME(pow_both(x, kInf), 0.0f) << x;
    EXPECT_SAME(pow_both(x, -kInf), kInf) << x;
  }
  // NaN propagates otherwise.
  for (float y : {1.0f, -2.0f, 0.5f, kInf, -kInf}) EXPECT_TRUE(std::isnan(pow_both(kNaN, y))) << y;
  for (float x : {0.0f, -0.0f, 0.5f, 2.0f, kInf, -1.0f}) EXPECT_TRUE(std::isnan(pow_both(x, kNaN))) << x;
  // x < 0 (not -0): NaN for every y != 0 (GLSL: undefined), even integer y.
  for (float x : {-dmin, -0.5f, -1.0f, -2.0f, -kInf})
    for (float y : {1.0f, 2.0f, -1.0f, 0.5f, kInf, -kInf}) EXPECT_TRUE(std::isnan(pow_both(x, y))) << x << ", " << y;
  // Overflow and underflow, never NaN.
  EXPECT_SAME(pow_both(10.0f, 39.0f), kInf);
  EXPECT_SAME(pow_both(1e6f, -100.0f), 0.0f);
  EXPECT_SAME(pow_both(fmax, 2.0f), kInf);
  EXPECT_SAME(pow_both(dmin, 2.0f), 0.0f);
  EXPECT_SAME(pow_both(dmin, -0.5f), float(std::pow(0x1p-149, -0.5)));
}

// Every NaN result is the one default quiet NaN, so that even a NaN has the same bits in
// every build (the header says why payloads are not propagated).
TEST(GlassMath, NaNResultsAreTheDefaultQuietNaN) {
  const float payload = from_bits(0x7fc12345u), negative = from_bits(0xffc00001u);
  for (float n : {kNaN, -kNaN, payload, negative}) {
    EXPECT_EQ(bits(log2_both(n)), 0x7fc00000u);
    EXPECT_EQ(bits(exp2_both(n)), 0x7fc00000u);
    EXPECT_EQ(bits(pow_both(n, 2.0f)), 0x7fc00000u);
    EXPECT_EQ(bits(pow_both(2.0f, n)), 0x7fc00000u);
    EXPECT_EQ(bits(pow_both(n, payload)), 0x7fc00000u);
  }
  EXPECT_EQ(bits(log2_both(-1.0f)), 0x7fc00000u);
  EXPECT_EQ(bits(pow_both(-2.0f, 3.0f)), 0x7fc00000u);
}

// Each lane is its own function of its own inputs: a batch mixing special and ordinary
// lanes gives, lane for lane, what the scalar overload gives.
TEST(GlassMath, WideLanesAreIndependent) {
  alignas(32) const float xs[8] = {0.0f, -1.0f, kNaN, kInf, 0.5f, 1.0f, kMinDenormal, 3.0f};
  alignas(32) const float ys[8] = {2.0f, 0.0f, 1.0f, -1.0f, 64.0f, kNaN, 0.25f, -kInf};
  alignas(32) float l[8], e[8], p[8];
  glass::store_lanes(glass::log2(glass::load_lanes(xs)), l);
  glass::store_lanes(glass::exp2(glass::load_lanes(xs)), e);
  glass::store_lanes(glass::pow(glass::load_lanes(xs), glass::load_lanes(ys)), p);
  for (int i = 0; i < 8; ++i) {
    EXPECT_SAME(l[i], glass::log2(xs[i])) << i;
    EXPECT_SAME(e[i], glass::exp2(xs[i])) << i;
    EXPECT_SAME(p[i], glass::pow(xs[i], ys[i])) << i;
  }
}

// floor in lanes is std::floor, bit for bit, ±0 included: without SSE4.1 (GLASS_SIMD=baseline)
// libstdc++'s stdx::floor gives +0 for −0, which wide.hpp's floor mends.
TEST(GlassMath, WideFloorIsStdFloorBitForBit) {
  alignas(32) const float xs[8] = {-0.0f, 0.0f, -0.5f, -kMinDenormal, kNaN, -kInf, 8388607.5f, -2.5f};
  alignas(32) float f[8];
  glass::store_lanes(glass::floor(glass::load_lanes(xs)), f);
  for (int i = 0; i < 8; ++i) EXPECT_SAME(f[i], std::floor(xs[i])) << i;
}

}  // namespace
