// Varyings: what the vertex stage hands to the fragment stage.
//
// A shader declares its varyings as a plain struct of float, vec2, vec3 and vec4
// members. The pipeline sees that struct as an array of floats (varying_count<V> of
// them) and interpolates it component by component, so a shader with fewer varyings
// pays for fewer. check_varyings<V>() explains, at compile time, what is wrong with a
// struct that does not qualify.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "../math.hpp"

namespace glass {

template <int N>
using Floats = std::array<float, N>;

namespace detail {

// Counting an aggregate's members: T{AnyField, AnyField, ...} compiles for up to as
// many initialisers as T has members (the technique of Boost.PFR).
struct AnyField {
  template <class T>
  operator T() const;  // never defined: only used in unevaluated contexts
};

template <class T, class... Fields>
concept brace_initialisable = requires { T{std::declval<Fields>()...}; };

inline constexpr std::size_t kMaxVaryingMembers = 12;

template <class T, class... Fields>
constexpr std::size_t count_members() {
  if constexpr (sizeof...(Fields) > kMaxVaryingMembers)
    return sizeof...(Fields);
  else if constexpr (brace_initialisable<T, Fields..., AnyField>)
    return count_members<T, Fields..., AnyField>();
  else
    return sizeof...(Fields);
}

// The members' types, through a structured binding (declared, never called).
template <class T>
auto member_types(T& v) {
  constexpr std::size_t n = count_members<T>();
  // clang-format off
  if constexpr (n == 0) { return std::tuple<>{}; }
  else if constexpr (n == 1) { auto& [a] = v; return std::tuple<decltype(a)>{a}; }
  else if constexpr (n == 2) { auto& [a, b] = v; return std::tuple<decltype(a), decltype(b)>{a, b}; }
  else if constexpr (n == 3) { auto& [a, b, c] = v; return std::tuple<decltype(a), decltype(b), decltype(c)>{a, b, c}; }
  else if constexpr (n == 4) { auto& [a, b, c, d] = v; return std::tuple<decltype(a), decltype(b), decltype(c), decltype(d)>{a, b, c, d}; }
  else if constexpr (n == 5) { auto& [a, b, c, d, e] = v; return std::tuple<decltype(a), decltype(b), decltype(c), decltype(d), decltype(e)>{a, b, c, d, e}; }
  else if constexpr (n == 6) { auto& [a, b, c, d, e, f] = v; return std::tuple<decltype(a), decltype(b), decltype(c), decltype(d), decltype(e), decltype(f)>{a, b, c, d, e, f}; }
  else if constexpr (n == 7) { auto& [a, b, c, d, e, f, g] = v; return std::tuple<decltype(a), decltype(b), decltype(c), decltype(d), decltype(e), decltype(f), decltype(g)>{a, b, c, d, e, f, g}; }
  else if constexpr (n == 8) { auto& [a, b, c, d, e, f, g, h] = v; return std::tuple<decltype(a), decltype(b), decltype(c), decltype(d), decltype(e), decltype(f), decltype(g), decltype(h)>{a, b, c, d, e, f, g, h}; }
  else if constexpr (n == 9) { auto& [a, b, c, d, e, f, g, h, i] = v; return std::tuple<decltype(a), decltype(b), decltype(c), decltype(d), decltype(e), decltype(f), decltype(g), decltype(h), decltype(i)>{a, b, c, d, e, f, g, h, i}; }
  else if constexpr (n == 10) { auto& [a, b, c, d, e, f, g, h, i, j] = v; return std::tuple<decltype(a), decltype(b), decltype(c), decltype(d), decltype(e), decltype(f), decltype(g), decltype(h), decltype(i), decltype(j)>{a, b, c, d, e, f, g, h, i, j}; }
  else if constexpr (n == 11) { auto& [a, b, c, d, e, f, g, h, i, j, k] = v; return std::tuple<decltype(a), decltype(b), decltype(c), decltype(d), decltype(e), decltype(f), decltype(g), decltype(h), decltype(i), decltype(j), decltype(k)>{a, b, c, d, e, f, g, h, i, j, k}; }
  else if constexpr (n == 12) { auto& [a, b, c, d, e, f, g, h, i, j, k, l] = v; return std::tuple<decltype(a), decltype(b), decltype(c), decltype(d), decltype(e), decltype(f), decltype(g), decltype(h), decltype(i), decltype(j), decltype(k), decltype(l)>{a, b, c, d, e, f, g, h, i, j, k, l}; }
  else { return std::tuple<>{}; }
  // clang-format on
}

template <class T>
constexpr bool is_varying_member =
    std::is_same_v<T, float> || std::is_same_v<T, vec2> || std::is_same_v<T, vec3> || std::is_same_v<T, vec4>;

template <class Tuple>
struct all_varying_members;
template <class... T>
struct all_varying_members<std::tuple<T...>>
    : std::bool_constant<(is_varying_member<std::remove_cvref_t<T>> && ...)> {};

}  // namespace detail

// Explains at compile time what a Varyings struct may hold. Called by draw<Shader>.
template <class V>
consteval bool check_varyings() {
  static_assert(std::is_aggregate_v<V>,
                "Varyings must be a plain struct (an aggregate: public members, no constructors), "
                "e.g. struct Varyings { glm::vec2 uv; glm::vec3 normal; };");
  if constexpr (std::is_aggregate_v<V>) {
    static_assert(detail::count_members<V>() <= detail::kMaxVaryingMembers,
                  "Varyings may have at most 12 members: group floats into glm::vec4s");
    if constexpr (detail::count_members<V>() <= detail::kMaxVaryingMembers) {
      using Members = decltype(detail::member_types(std::declval<V&>()));
      static_assert(detail::all_varying_members<Members>::value,
                    "every Varyings member must be float, glm::vec2, glm::vec3 or glm::vec4: the pipeline "
                    "interpolates varyings as floats (pass integers as floats; a texture, matrix or pointer "
                    "belongs in the shader's uniforms, not its varyings)");
      static_assert(std::is_empty_v<V> || sizeof(V) % sizeof(float) == 0, "Varyings must be packed floats");
    }
  }
  return true;
}

// How many floats a Varyings struct is made of (an empty struct: 0).
template <class V>
inline constexpr int varying_count = std::is_empty_v<V> ? 0 : int(sizeof(V) / sizeof(float));

template <class V>
Floats<varying_count<V>> to_floats(const V& v) {
  if constexpr (varying_count<V> == 0)
    return {};
  else
    return std::bit_cast<Floats<varying_count<V>>>(v);
}

template <class V>
V from_floats(const Floats<varying_count<V>>& f) {
  if constexpr (varying_count<V> == 0)
    return V{};
  else
    return std::bit_cast<V>(f);
}

}  // namespace glass
