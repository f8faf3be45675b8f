// The portable lane type: the part of the Parallelism TS's std::experimental::simd that Glass
// uses (fixed_size simd and simd_mask, where, static_simd_cast, the math functions wide.hpp
// names), each operation performed lane by lane in plain C++. Included by wide.hpp only, in a
// build whose standard library has no usable <experimental/simd> (libc++ 14's is
// declarations only; MSVC has none): the build option GLASS_LANES (CMakeLists.txt) chooses it
// at configure time, and can force it elsewhere, so that the golden tests prove it gives the
// same bits as std::experimental::simd.
//
// The same bits: each lane is the C++ operation on one float, double or integer (IEEE +, -, *,
// /, std::sqrt, std::floor, compare, select, conversion), which is what the scalar path does and
// what std::experimental::simd's vector instructions do for each lane (no fused multiply-add:
// -ffp-contract=off, and nothing here calls a C library function that is not exact). Integer
// +, - and * wrap, as the vector instructions do (they are done in the unsigned type). The
// compiler vectorises the loops where it can; speed is std::experimental::simd's business, and
// the default build keeps it wherever the standard library has it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace glass::portable_simd {

namespace simd_abi {
template <int N>
struct fixed_size {};
}  // namespace simd_abi

struct element_aligned_tag {};
struct vector_aligned_tag {};
inline constexpr element_aligned_tag element_aligned{};
inline constexpr vector_aligned_tag vector_aligned{};

template <class T, class Abi>
class simd;
template <class T, class Abi>
class simd_mask;
template <class T, int N>
using fixed_size_simd = simd<T, simd_abi::fixed_size<N>>;
template <class T, int N>
using fixed_size_simd_mask = simd_mask<T, simd_abi::fixed_size<N>>;

namespace detail {
// The TS's broadcast rule: a scalar converts to every lane when it is the element type, an int,
// an unsigned for an unsigned element, or an arithmetic type that converts without loss.
template <class U, class T>
inline constexpr bool broadcasts =
    std::is_same_v<U, T> || std::is_same_v<U, int> || (std::is_same_v<U, unsigned> && std::is_unsigned_v<T>) ||
    (std::is_floating_point_v<U> && std::is_floating_point_v<T> && sizeof(U) <= sizeof(T)) ||
    (std::is_integral_v<U> && std::is_integral_v<T> && std::is_signed_v<U> == std::is_signed_v<T> &&
     sizeof(U) <= sizeof(T)) ||
    (std::is_integral_v<U> && std::is_floating_point_v<T> && sizeof(U) < sizeof(T));
// An integer lane's +, - and * in its unsigned type: wraps, as a vector instruction does.
template <class T>
inline constexpr T wrap_add(T a, T b) {
  if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) return T(std::make_unsigned_t<T>(a) + std::make_unsigned_t<T>(b));
  else return T(a + b);
}
template <class T>
inline constexpr T wrap_sub(T a, T b) {
  if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) return T(std::make_unsigned_t<T>(a) - std::make_unsigned_t<T>(b));
  else return T(a - b);
}
template <class T>
inline constexpr T wrap_mul(T a, T b) {
  if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) return T(std::make_unsigned_t<T>(a) * std::make_unsigned_t<T>(b));
  else return T(a * b);
}
}  // namespace detail

// One bool a lane. Masks of the same width convert between element types, as fixed_size
// masks do in the TS.
template <class T, int N>
class simd_mask<T, simd_abi::fixed_size<N>> {
 public:
  using value_type = bool;
  using reference = bool&;
  using abi_type = simd_abi::fixed_size<N>;
  using simd_type = simd<T, abi_type>;
  static constexpr std::size_t size() { return std::size_t(N); }

  simd_mask() = default;
  explicit simd_mask(bool b) {
    for (int i = 0; i < N; ++i) m_[i] = b;
  }
  template <class U>
  simd_mask(const simd_mask<U, abi_type>& other) {
    for (int i = 0; i < N; ++i) m_[i] = other[std::size_t(i)];
  }
  bool operator[](std::size_t i) const { return m_[i]; }
  bool& operator[](std::size_t i) { return m_[i]; }

  friend simd_mask operator!(const simd_mask& a) { return a.map([](bool x) { return !x; }); }
  friend simd_mask operator&&(const simd_mask& a, const simd_mask& b) { return zip(a, b, [](bool x, bool y) { return x && y; }); }
  friend simd_mask operator||(const simd_mask& a, const simd_mask& b) { return zip(a, b, [](bool x, bool y) { return x || y; }); }
  friend simd_mask operator&(const simd_mask& a, const simd_mask& b) { return zip(a, b, [](bool x, bool y) { return x && y; }); }
  friend simd_mask operator|(const simd_mask& a, const simd_mask& b) { return zip(a, b, [](bool x, bool y) { return x || y; }); }
  friend simd_mask operator^(const simd_mask& a, const simd_mask& b) { return zip(a, b, [](bool x, bool y) { return x != y; }); }
  friend simd_mask operator==(const simd_mask& a, const simd_mask& b) { return zip(a, b, [](bool x, bool y) { return x == y; }); }
  friend simd_mask operator!=(const simd_mask& a, const simd_mask& b) { return zip(a, b, [](bool x, bool y) { return x != y; }); }
  friend simd_mask& operator&=(simd_mask& a, const simd_mask& b) { return a = a & b; }
  friend simd_mask& operator|=(simd_mask& a, const simd_mask& b) { return a = a | b; }
  friend simd_mask& operator^=(simd_mask& a, const simd_mask& b) { return a = a ^ b; }

 private:
  template <class Fn>
  simd_mask map(Fn fn) const {
    simd_mask r;
    for (int i = 0; i < N; ++i) r.m_[i] = fn(m_[i]);
    return r;
  }
  template <class Fn>
  static simd_mask zip(const simd_mask& a, const simd_mask& b, Fn fn) {
    simd_mask r;
    for (int i = 0; i < N; ++i) r.m_[i] = fn(a.m_[i], b.m_[i]);
    return r;
  }
  bool m_[N];
};

// N lanes of T.
template <class T, int N>
class simd<T, simd_abi::fixed_size<N>> {
 public:
  using value_type = T;
  using reference = T&;
  using abi_type = simd_abi::fixed_size<N>;
  using mask_type = simd_mask<T, abi_type>;
  static constexpr std::size_t size() { return std::size_t(N); }

  simd() = default;
  template <class U, std::enable_if_t<detail::broadcasts<std::remove_cvref_t<U>, T>, int> = 0>
  simd(U&& x) {  // the same value in every lane
    for (int i = 0; i < N; ++i) v_[i] = T(x);
  }
  // From lanes of another element type, where every value converts without loss.
  template <class U, std::enable_if_t<!std::is_same_v<U, T> && detail::broadcasts<U, T> && !std::is_same_v<U, int>, int> = 0>
  simd(const simd<U, abi_type>& other) {
    for (int i = 0; i < N; ++i) v_[i] = T(other[std::size_t(i)]);
  }
  // Lane i is gen(i), i as a std::integral_constant.
  template <class G, std::enable_if_t<std::is_invocable_v<G, std::integral_constant<std::size_t, 0>>, int> = 0>
  explicit simd(G&& gen) {
    generate(gen, std::make_index_sequence<std::size_t(N)>());
  }
  template <class U, class Flags>
  simd(const U* p, Flags) {
    for (int i = 0; i < N; ++i) v_[i] = T(p[i]);
  }
  template <class U, class Flags>
  void copy_from(const U* p, Flags) {
    for (int i = 0; i < N; ++i) v_[i] = T(p[i]);
  }
  template <class U, class Flags>
  void copy_to(U* p, Flags) const {
    for (int i = 0; i < N; ++i) p[i] = U(v_[i]);
  }
  T operator[](std::size_t i) const { return v_[i]; }
  T& operator[](std::size_t i) { return v_[i]; }

  simd operator-() const { return map([](T x) { return T(-x); }); }
  simd operator+() const { return *this; }
  simd operator~() const
    requires std::is_integral_v<T>
  {
    return map([](T x) { return T(~x); });
  }
  simd& operator++() { return *this = *this + simd(T(1)); }
  simd& operator--() { return *this = *this - simd(T(1)); }

  friend simd operator+(const simd& a, const simd& b) { return zip(a, b, [](T x, T y) { return detail::wrap_add(x, y); }); }
  friend simd operator-(const simd& a, const simd& b) { return zip(a, b, [](T x, T y) { return detail::wrap_sub(x, y); }); }
  friend simd operator*(const simd& a, const simd& b) { return zip(a, b, [](T x, T y) { return detail::wrap_mul(x, y); }); }
  friend simd operator/(const simd& a, const simd& b) { return zip(a, b, [](T x, T y) { return T(x / y); }); }
  friend simd operator%(const simd& a, const simd& b)
    requires std::is_integral_v<T>
  {
    return zip(a, b, [](T x, T y) { return T(x % y); });
  }
  friend simd operator&(const simd& a, const simd& b)
    requires std::is_integral_v<T>
  {
    return zip(a, b, [](T x, T y) { return T(x & y); });
  }
  friend simd operator|(const simd& a, const simd& b)
    requires std::is_integral_v<T>
  {
    return zip(a, b, [](T x, T y) { return T(x | y); });
  }
  friend simd operator^(const simd& a, const simd& b)
    requires std::is_integral_v<T>
  {
    return zip(a, b, [](T x, T y) { return T(x ^ y); });
  }
  friend simd operator<<(const simd& a, const simd& b)
    requires std::is_integral_v<T>
  {
    return zip(a, b, [](T x, T y) { return T(x << y); });
  }
  friend simd operator>>(const simd& a, const simd& b)
    requires std::is_integral_v<T>
  {
    return zip(a, b, [](T x, T y) { return T(x >> y); });
  }
  friend simd operator<<(const simd& a, int s)
    requires std::is_integral_v<T>
  {
    return a.map([s](T x) { return T(x << s); });
  }
  friend simd operator>>(const simd& a, int s)
    requires std::is_integral_v<T>
  {
    return a.map([s](T x) { return T(x >> s); });
  }
  friend simd& operator+=(simd& a, const simd& b) { return a = a + b; }
  friend simd& operator-=(simd& a, const simd& b) { return a = a - b; }
  friend simd& operator*=(simd& a, const simd& b) { return a = a * b; }
  friend simd& operator/=(simd& a, const simd& b) { return a = a / b; }
  friend simd& operator&=(simd& a, const simd& b)
    requires std::is_integral_v<T>
  {
    return a = a & b;
  }
  friend simd& operator|=(simd& a, const simd& b)
    requires std::is_integral_v<T>
  {
    return a = a | b;
  }
  friend simd& operator^=(simd& a, const simd& b)
    requires std::is_integral_v<T>
  {
    return a = a ^ b;
  }
  friend simd& operator<<=(simd& a, int s)
    requires std::is_integral_v<T>
  {
    return a = a << s;
  }
  friend simd& operator>>=(simd& a, int s)
    requires std::is_integral_v<T>
  {
    return a = a >> s;
  }

  friend mask_type operator==(const simd& a, const simd& b) { return compare(a, b, [](T x, T y) { return x == y; }); }
  friend mask_type operator!=(const simd& a, const simd& b) { return compare(a, b, [](T x, T y) { return x != y; }); }
  friend mask_type operator<(const simd& a, const simd& b) { return compare(a, b, [](T x, T y) { return x < y; }); }
  friend mask_type operator<=(const simd& a, const simd& b) { return compare(a, b, [](T x, T y) { return x <= y; }); }
  friend mask_type operator>(const simd& a, const simd& b) { return compare(a, b, [](T x, T y) { return x > y; }); }
  friend mask_type operator>=(const simd& a, const simd& b) { return compare(a, b, [](T x, T y) { return x >= y; }); }

  // Lane i is fn(lane i): the functions below and static_simd_cast.
  template <class Fn>
  simd map(Fn fn) const {
    simd r;
    for (int i = 0; i < N; ++i) r.v_[i] = fn(v_[i]);
    return r;
  }

 private:
  template <class G, std::size_t... I>
  void generate(G& gen, std::index_sequence<I...>) {
    ((v_[I] = T(gen(std::integral_constant<std::size_t, I>()))), ...);
  }
  template <class Fn>
  static simd zip(const simd& a, const simd& b, Fn fn) {
    simd r;
    for (int i = 0; i < N; ++i) r.v_[i] = fn(a.v_[i], b.v_[i]);
    return r;
  }
  template <class Fn>
  static mask_type compare(const simd& a, const simd& b, Fn fn) {
    mask_type r;
    for (int i = 0; i < N; ++i) r[std::size_t(i)] = fn(a.v_[i], b.v_[i]);
    return r;
  }
  alignas(sizeof(T) * N <= 32 ? sizeof(T) * N : 32) T v_[N];
};

// where(m, v) = x: the lanes of v that m holds become x's.
template <class T, class Abi>
class where_expression {
 public:
  where_expression(const simd_mask<T, Abi>& m, simd<T, Abi>& v) : m_(m), v_(v) {}
  void operator=(const simd<T, Abi>& x) && {
    for (std::size_t i = 0; i < v_.size(); ++i)
      if (m_[i]) v_[i] = x[i];
  }
  void operator+=(const simd<T, Abi>& x) && { std::move(*this) = v_ + x; }
  void operator-=(const simd<T, Abi>& x) && { std::move(*this) = v_ - x; }
  void operator*=(const simd<T, Abi>& x) && { std::move(*this) = v_ * x; }
  void operator/=(const simd<T, Abi>& x) && { std::move(*this) = v_ / x; }

 private:
  const simd_mask<T, Abi>& m_;
  simd<T, Abi>& v_;
};
template <class T, class Abi>
where_expression<T, Abi> where(const typename simd<T, Abi>::mask_type& m, simd<T, Abi>& v) {
  return {m, v};
}

// Each lane converted as static_cast does (float(d) rounds to nearest, int(f) truncates).
template <class To, class U, class Abi, std::enable_if_t<!std::is_arithmetic_v<To>, int> = 0>
To static_simd_cast(const simd<U, Abi>& x) {
  To r;
  for (std::size_t i = 0; i < x.size(); ++i) r[i] = static_cast<typename To::value_type>(x[i]);
  return r;
}
template <class To, class U, class Abi, std::enable_if_t<std::is_arithmetic_v<To>, int> = 0>
simd<To, Abi> static_simd_cast(const simd<U, Abi>& x) {
  return static_simd_cast<simd<To, Abi>>(x);
}

// The reductions of a mask.
template <class T, class Abi>
int popcount(const simd_mask<T, Abi>& m) {
  int n = 0;
  for (std::size_t i = 0; i < m.size(); ++i) n += m[i] ? 1 : 0;
  return n;
}
template <class T, class Abi>
bool all_of(const simd_mask<T, Abi>& m) {
  return popcount(m) == int(m.size());
}
template <class T, class Abi>
bool any_of(const simd_mask<T, Abi>& m) {
  return popcount(m) != 0;
}
template <class T, class Abi>
bool none_of(const simd_mask<T, Abi>& m) {
  return popcount(m) == 0;
}
template <class T, class Abi>
bool some_of(const simd_mask<T, Abi>& m) {
  const int n = popcount(m);
  return n != 0 && n != int(m.size());
}
template <class T, class Abi>
int find_first_set(const simd_mask<T, Abi>& m) {
  for (std::size_t i = 0; i < m.size(); ++i)
    if (m[i]) return int(i);
  return -1;
}

// The math functions, each the <cmath> function on one lane (all exact: no rounding of
// their own but IEEE's correctly rounded square root).
template <class T, class Abi>
simd<T, Abi> abs(const simd<T, Abi>& x) {
  if constexpr (std::is_floating_point_v<T>) return x.map([](T v) { return std::fabs(v); });
  else return x.map([](T v) { return T(v < 0 ? detail::wrap_sub(T(0), v) : v); });
}
template <class T, class Abi>
simd<T, Abi> sqrt(const simd<T, Abi>& x) {
  return x.map([](T v) { return std::sqrt(v); });
}
template <class T, class Abi>
simd<T, Abi> floor(const simd<T, Abi>& x) {
  return x.map([](T v) { return std::floor(v); });
}
template <class T, class Abi>
simd<T, Abi> ceil(const simd<T, Abi>& x) {
  return x.map([](T v) { return std::ceil(v); });
}
template <class T, class Abi>
simd<T, Abi> trunc(const simd<T, Abi>& x) {
  return x.map([](T v) { return std::trunc(v); });
}
// min and max as std::experimental::min/max compute them (minps, maxps): a < b ? a : b and
// a > b ? a : b, lane by lane.
template <class T, class Abi>
simd<T, Abi> min(const simd<T, Abi>& a, const simd<T, Abi>& b) {
  simd<T, Abi> r;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] < b[i] ? a[i] : b[i];
  return r;
}
template <class T, class Abi>
simd<T, Abi> max(const simd<T, Abi>& a, const simd<T, Abi>& b) {
  simd<T, Abi> r;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] > b[i] ? a[i] : b[i];
  return r;
}
template <class T, class Abi, class Fn>
typename simd<T, Abi>::mask_type classify(const simd<T, Abi>& x, Fn fn) {
  typename simd<T, Abi>::mask_type m;
  for (std::size_t i = 0; i < x.size(); ++i) m[i] = fn(x[i]);
  return m;
}
template <class T, class Abi>
typename simd<T, Abi>::mask_type isfinite(const simd<T, Abi>& x) {
  return classify(x, [](T v) { return std::isfinite(v); });
}
template <class T, class Abi>
typename simd<T, Abi>::mask_type isnan(const simd<T, Abi>& x) {
  return classify(x, [](T v) { return std::isnan(v); });
}
template <class T, class Abi>
typename simd<T, Abi>::mask_type isinf(const simd<T, Abi>& x) {
  return classify(x, [](T v) { return std::isinf(v); });
}
template <class T, class Abi>
typename simd<T, Abi>::mask_type signbit(const simd<T, Abi>& x) {
  return classify(x, [](T v) { return std::signbit(v); });
}

}  // namespace glass::portable_simd
