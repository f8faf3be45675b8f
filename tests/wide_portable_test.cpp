// The portable lane type (rasterizer/wide_portable.hpp, what the wide path runs on where the
// standard library has no usable std::experimental::simd) against std::experimental::simd itself:
// every operation Glass uses, on special values (signed zeros, denormals, the largest floats,
// infinities, NaN) in every lane position, must give the same bits. The golden images then
// prove the whole (scripts/golden_build.sh portable, the suite's step 7).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "wide_portable.hpp"

#if __has_include(<experimental/simd>) && defined(__GLIBCXX__)
#include <experimental/simd>
#define GLASS_TEST_HAS_STD_SIMD 1
#endif

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
const std::vector<float> kValues = {0.0f,  -0.0f, 1.0f,     -1.0f,    0.5f,      1.5f,   2.5f,   -2.5f, 1e-40f,
                                    -1e-40f, 3.4e38f, -3.4e38f, kInf,  -kInf,   std::numeric_limits<float>::quiet_NaN(),
                                    3.14159f, 1e10f, -7.75f, 123456.7f, 1e-7f, 0.1f, -0.3f, 16777217.0f, 8388608.5f};

// Every result's bits, in order, for the lane types F (float), I (int32), D (double), U (uint64)
// of one implementation; its functions are found by argument-dependent lookup.
template <class F, class I, class D, class U, class Aligned>
std::vector<std::uint64_t> results(Aligned element_aligned) {
  std::vector<std::uint64_t> out;
  const auto put = [&](const auto& v) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      using T = std::decay_t<decltype(v[i])>;
      if constexpr (std::is_same_v<T, float>) out.push_back(std::bit_cast<std::uint32_t>(float(v[i])));
      else if constexpr (std::is_same_v<T, double>) out.push_back(std::bit_cast<std::uint64_t>(double(v[i])));
      else out.push_back(std::uint64_t(v[i]));
    }
  };
  const auto put_mask = [&](const auto& m) {
    for (std::size_t i = 0; i < m.size(); ++i) out.push_back(m[i] ? 1 : 0);
    out.push_back(std::uint64_t(popcount(m)));
    out.push_back(all_of(m) * 4 + any_of(m) * 2 + none_of(m));
  };
  const std::size_t n = kValues.size();
  for (std::size_t s = 0; s < n; ++s) {
    float av[8], bv[8];
    for (int i = 0; i < 8; ++i) av[i] = kValues[(s + std::size_t(i)) % n], bv[i] = kValues[(s * 7 + std::size_t(i) * 3 + 1) % n];
    const F a(av, element_aligned), b(bv, element_aligned);
    put(a + b), put(a - b), put(a * b), put(a / b), put(-a), put(a * 0.5f), put(1.0f - a), put(2 * a);
    // floor(-0) + 0: libstdc++'s floor without SSE4.1's roundps (the x86-64 baseline) gives +0
    // for -0, std::floor and roundps -0; Glass converts floor's lanes to integers, where the two
    // are one. Every other value's floor is compared as it is.
    put(sqrt(a)), put(floor(a) + 0.0f), put(abs(a)), put(min(a, b)), put(max(a, b));
    put_mask(a < b), put_mask(a <= b), put_mask(a == b), put_mask(a != b), put_mask(a > b), put_mask(a >= b);
    put_mask(isfinite(a)), put_mask(isnan(a)), put_mask(isinf(a)), put_mask(!(a < b) && isfinite(b)), put_mask((a < b) || isnan(b));
    F r = b;
    where(a < b, r) = a;
    put(r);
    // Conversions: float to int truncates (in range only: outside, C++ says nothing), int to
    // float rounds, float to double is exact, double to float rounds to nearest.
    F in_range = 0.0f;
    where(abs(a) < 2e9f, in_range) = a;
    const I i = static_simd_cast<I>(in_range);
    put(i), put(static_simd_cast<F>(i)), put_mask(i > 2);
    put(i + i * 3), put(i - 7), put(i & 0xff), put(i | 1), put(i >> 3), put(i << 2);
    const D d = static_simd_cast<D>(a);
    const D e = d * d + static_simd_cast<D>(b) / 3.0;
    put(d), put(e), put(static_simd_cast<F>(e)), put(sqrt(e)), put(min(d, e)), put(max(d, e));
    // The bits of a double as an unsigned integer and back (glass_math.hpp's exponent arithmetic).
    U bits;
    for (int k = 0; k < 8; ++k) bits[std::size_t(k)] = std::bit_cast<std::uint64_t>(double(e[std::size_t(k)]));
    put((bits - U(0x3fe6a09e667f3bcdu) + U(0x3ff0000000000000u)) >> 52), put(bits | U(0x4330000000000000u)), put(bits << 12);
    put(U(0u) - bits);
    float stored[8];
    a.copy_to(stored, element_aligned);
    put(F([&](auto k) { return stored[7 - k]; }));
  }
  return out;
}

TEST(WidePortable, NoOperationCanTellItFromStdExperimentalSimd) {
  namespace p = glass::portable_simd;
  const std::vector<std::uint64_t> portable =
      results<p::fixed_size_simd<float, 8>, p::fixed_size_simd<std::int32_t, 8>, p::fixed_size_simd<double, 8>,
              p::fixed_size_simd<std::uint64_t, 8>>(p::element_aligned);
  ASSERT_GT(portable.size(), 5000u);
#ifdef GLASS_TEST_HAS_STD_SIMD
  namespace stdx = std::experimental;
  const std::vector<std::uint64_t> standard = results<stdx::fixed_size_simd<float, 8>, stdx::fixed_size_simd<std::int32_t, 8>,
                                                      stdx::fixed_size_simd<double, 8>, stdx::fixed_size_simd<std::uint64_t, 8>>(
      stdx::element_aligned);
  ASSERT_EQ(portable.size(), standard.size());
  for (std::size_t i = 0; i < portable.size(); ++i) ASSERT_EQ(portable[i], standard[i]) << "result " << i;
#else
  GTEST_SKIP() << "this standard library has no std::experimental::simd to compare with";
#endif
}

}  // namespace
