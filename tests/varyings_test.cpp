// Varyings (rasterizer/pipeline/varyings.hpp): a shader's Varyings struct seen as an
// array of floats. check_varyings<V>() rejects bad structs with a static_assert, which a
// test cannot observe at run time; here we check that the good ones are accepted, that
// they count the floats they hold, and that to_floats/from_floats lay them out in
// member order and round-trip bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "glass.hpp"

namespace {

using glass::vec2;
using glass::vec3;
using glass::vec4;

struct Empty {};
struct OneFloat {
  float a;
};
struct OneVec2 {
  vec2 uv;
};
struct OneVec3 {
  vec3 normal;
};
struct OneVec4 {
  vec4 color;
};
struct Mixed {  // 1 + 2 + 3 + 4 floats
  float a;
  vec2 b;
  vec3 c;
  vec4 d;
};
struct TwelveFloats {  // the most members check_varyings accepts
  float a, b, c, d, e, f, g, h, i, j, k, l;
};
struct TwelveVec4s {
  vec4 a, b, c, d, e, f, g, h, i, j, k, l;
};

// Compile time: check_varyings is consteval, so these are checked by the compiler.
static_assert(glass::check_varyings<Empty>());
static_assert(glass::check_varyings<OneFloat>());
static_assert(glass::check_varyings<OneVec2>());
static_assert(glass::check_varyings<OneVec3>());
static_assert(glass::check_varyings<OneVec4>());
static_assert(glass::check_varyings<Mixed>());
static_assert(glass::check_varyings<TwelveFloats>());
static_assert(glass::check_varyings<TwelveVec4s>());

TEST(Varyings, CheckVaryingsAcceptsFloatAndVectorMembers) {
  EXPECT_TRUE(glass::check_varyings<Empty>());
  EXPECT_TRUE(glass::check_varyings<OneFloat>());
  EXPECT_TRUE(glass::check_varyings<OneVec2>());
  EXPECT_TRUE(glass::check_varyings<OneVec3>());
  EXPECT_TRUE(glass::check_varyings<OneVec4>());
  EXPECT_TRUE(glass::check_varyings<Mixed>());
  EXPECT_TRUE(glass::check_varyings<TwelveFloats>());
  EXPECT_TRUE(glass::check_varyings<TwelveVec4s>());
}

TEST(Varyings, CountIsTheNumberOfFloats) {
  EXPECT_EQ(glass::varying_count<Empty>, 0);
  EXPECT_EQ(glass::varying_count<OneFloat>, 1);
  EXPECT_EQ(glass::varying_count<OneVec2>, 2);
  EXPECT_EQ(glass::varying_count<OneVec3>, 3);
  EXPECT_EQ(glass::varying_count<OneVec4>, 4);
  EXPECT_EQ(glass::varying_count<Mixed>, 10);
  EXPECT_EQ(glass::varying_count<TwelveFloats>, 12);
  EXPECT_EQ(glass::varying_count<TwelveVec4s>, 48);
}

TEST(Varyings, ToFloatsIsMemberOrder) {
  const Mixed m{1, {2, 3}, {4, 5, 6}, {7, 8, 9, 10}};
  const glass::Floats<10> f = glass::to_floats(m);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(f[std::size_t(k)], float(k + 1)) << "float " << k;
}

TEST(Varyings, FromFloatsIsMemberOrder) {
  const glass::Floats<10> f{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const Mixed m = glass::from_floats<Mixed>(f);
  EXPECT_EQ(m.a, 1);
  EXPECT_EQ(m.b, vec2(2, 3));
  EXPECT_EQ(m.c, vec3(4, 5, 6));
  EXPECT_EQ(m.d, vec4(7, 8, 9, 10));
}

TEST(Varyings, RoundTripIsBitExact) {
  // Values chosen to be awkward: negative zero, a subnormal, the largest float, an infinity.
  const Mixed m{-0.0f, {1e-40f, -3.4028235e38f}, {0.1f, -1.0f / 3.0f, 2.5f}, {1e30f, -1e-30f, 7.0f, INFINITY}};
  const Mixed back = glass::from_floats<Mixed>(glass::to_floats(m));
  EXPECT_EQ(std::memcmp(&m, &back, sizeof(Mixed)), 0);

  const glass::Floats<12> f{0.5f, -0.25f, 3, 4, 5, 6, 7, 8, 9, 10, 11, -12};
  EXPECT_EQ(glass::to_floats(glass::from_floats<TwelveFloats>(f)), f);
}

}  // namespace
