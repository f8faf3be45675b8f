// The wide path: a 4x2 block of pixels (two 2x2 quads, rasterize_quads.hpp) interpolated
// and shaded in 8 SIMD lanes at once, with exactly the bits of the scalar path
// (process_fragment in fragment_stage.hpp), which stays the specification. process_block, in
// the same file, runs a block through the stage.
//
// The contract, with a complete small example, is in shader.hpp (a fragment() written once over the lane type).
//
// The wide fragment() must compute, in every lane f.active holds, what the scalar one
// computes for that pixel: the same operations in the same order (wide.hpp's vocabulary
// mirrors GLM's), the same per-fragment functions (glass_math.hpp's pow, log2, exp2, never
// the C library's), and for a lane the common formula does not fit (a zero vector to
// normalise, an overflow) the scalar function on that lane (reflectance.hpp's
// safe_normalize shows how). It returns the colours and, in WideColor::discarded, the lanes
// it discards. Counters it bumps (counters.hpp) it bumps once per active lane, as the scalar
// path would. The library's functions take care of all of that when a fragment() is written
// once over the lane type (shader.hpp shows the form): safe_normalize, shade, texture_grad and
// the rest are one template for both lane types. has_wide_fragment<Shader> checks the types at
// compile time; draw() takes the wide path only for a shader that has one; and
// glass::wide_scalar_difference (wide_check.hpp) says where a shader's two paths disagree.
#pragma once

#include <array>
#include <bit>
#include <concepts>
#include <cstdint>
#include <optional>
#include <tuple>
#include <type_traits>
#include <utility>

#include "../wide.hpp"
#include "counters.hpp"
#include "depth.hpp"
#include "interpolate.hpp"
#include "rasterize_quads.hpp"
#include "render_target.hpp"
#include "shader.hpp"
#include "stats.hpp"

namespace glass {

// What a wide fragment() returns: a colour per lane, and the lanes it discards.
struct WideColor {
  WVec4 color;
  WMask discarded = WMask(false);
};
inline WideColor discard_where(const WMask& discarded, const WVec4& colour) { return {colour, discarded}; }

// What a wide fragment() receives: 8 lanes of one triangle, two 2x2 quads, lane i = pixel
// pixel(i) = (quad[q].x + i % 2, quad[q].y + i / 4) of quad q = (i / 2) % 2 (rasterize_quads.hpp:
// side by side, or two quads of the triangle from anywhere). Lanes outside `active` (not
// covered, or failed the depth test) hold values interpolated all the same and are never written.
template <class V, class WV>
struct WideFragment {
  using Lane = WFloat;  // the lane type of a fragment() written once (shader.hpp)
  std::array<ivec2, 2> quad;  // each quad's top-left pixel
  ivec2 pixel(int lane) const { return quad[std::size_t((lane >> 1) & 1)] + ivec2(lane & 1, lane >> 2); }
  WMask active;       // the lanes whose colour is written, unless discarded
  WVec2 position;     // pixel centres, pixel + 0.5 (gl_FragCoord.xy, y down)
  WFloat depth;       // window depth in [0, 1]
  bool front_facing;  // gl_FrontFacing, the same for every lane
  WV varyings;
  std::uint32_t primitive_id = 0;
  // The varyings of the triangle's first (provoking) vertex, as Fragment::flat().
  V flat() const { return from_floats<V>(triangle_->provoking); }

  // Fragment's derivatives, lane for lane: dFdx()/dFdy() exact (varying_derivatives), and
  // dFdx_quad()/dFdy_quad() the differences across each 2x2 quad (GLSL's dFdxFine, dFdyFine):
  // here they cost no interpolation, the neighbours being lanes of the block, helpers or not.
  // Counted as the scalar path counts them (N floats per active lane, 2N for a quad's).
  // `lanes` (default: the active ones) are the lanes the scalar path would ask for them: a
  // shader that discards first and then takes a derivative passes the lanes it kept.
  WV dFdx() const { return derivative(0, active); }
  WV dFdy() const { return derivative(1, active); }
  WV dFdx_quad() const { return quad_derivative(0, active); }
  WV dFdy_quad() const { return quad_derivative(1, active); }
  WV dFdx(const WMask& lanes) const { return derivative(0, lanes); }
  WV dFdy(const WMask& lanes) const { return derivative(1, lanes); }
  WV dFdx_quad(const WMask& lanes) const { return quad_derivative(0, lanes); }
  WV dFdy_quad(const WMask& lanes) const { return quad_derivative(1, lanes); }

  static constexpr int N = varying_count<V>;
  using WideFloats = std::array<WFloat, std::size_t(N) + 1>;  // (+1: never zero-length)
  const Triangle<N>* triangle_ = nullptr;
  Interpolation mode_ = Interpolation::perspective;
  WVec3 lambda_, mu_;  // screen and perspective-corrected barycentrics, as Fragment's
  WideFloats floats_;
  // Every lane's varyings are what varyings_at() computes for its pixel (Σ λ q > 0 and a finite
  // 1/Σ λ q in each lane, or not perspective): the quad differences are then lane differences.
  bool regular_ = true;

 private:
  WV derivative(int axis, const WMask& lanes) const;
  WV quad_derivative(int axis, const WMask& lanes) const;
  WV make(const WideFloats& f) const;
};

namespace detail {

template <class V, class WV, std::size_t... I>
constexpr bool wide_members_match(std::index_sequence<I...>) {
  using Scalar = decltype(member_types(std::declval<V&>()));
  using Wide = decltype(member_types(std::declval<WV&>()));
  return (std::is_same_v<typename wide_counterpart<std::remove_cvref_t<std::tuple_element_t<I, Scalar>>>::type,
                         std::remove_cvref_t<std::tuple_element_t<I, Wide>>> &&
          ...);
}

template <class V, class WV>
consteval bool wide_varyings_match() {
  if constexpr (!std::is_aggregate_v<WV> || count_members<V>() != count_members<WV>())
    return false;
  else
    return wide_members_match<V, WV>(std::make_index_sequence<count_members<V>()>{});
}

template <class M>
constexpr int floats_in = sizeof(M) / sizeof(WFloat);

// The wide varyings from their floats, member by member (a WVec3 takes three).
template <class WV, int N, std::size_t... I>
WV wide_from_floats(const std::array<WFloat, std::size_t(N) + 1>& f, std::index_sequence<I...>) {
  using Members = decltype(member_types(std::declval<WV&>()));
  constexpr std::array<int, sizeof...(I)> sizes{floats_in<std::remove_cvref_t<std::tuple_element_t<I, Members>>>...};
  [[maybe_unused]] constexpr auto offset = [sizes](std::size_t k) {
    int o = 0;
    for (std::size_t j = 0; j < k; ++j) o += sizes[j];
    return o;
  };
  [[maybe_unused]] const auto make = [&f]<class M>(std::type_identity<M>, int o) {
    if constexpr (std::is_same_v<M, WFloat>) return f[std::size_t(o)];
    else if constexpr (std::is_same_v<M, WVec2>) return M{f[std::size_t(o)], f[std::size_t(o) + 1]};
    else if constexpr (std::is_same_v<M, WVec3>) return M{f[std::size_t(o)], f[std::size_t(o) + 1], f[std::size_t(o) + 2]};
    else return M{f[std::size_t(o)], f[std::size_t(o) + 1], f[std::size_t(o) + 2], f[std::size_t(o) + 3]};
  };
  return WV{make(std::type_identity<std::remove_cvref_t<std::tuple_element_t<I, Members>>>{}, offset(I))...};
}

}  // namespace detail

template <class V, class WV>
WV WideFragment<V, WV>::make(const WideFloats& f) const {
  return detail::wide_from_floats<WV, N>(f, std::make_index_sequence<detail::count_members<WV>()>{});
}

// varying_derivatives(), the same template (interpolate.hpp) at 8 lanes.
template <class V, class WV>
WV WideFragment<V, WV>::derivative(int axis, const WMask& lanes) const {
  counters().varying_floats_interpolated += std::uint64_t(count_lanes(lanes)) * N;
  WideFloats out{};
  varying_derivatives_into(*triangle_, lambda_, mu_, mode_, axis, out, lanes);
  return make(out);
}

// quad_derivatives() per lane: lanes 0 1 | 2 3 over 4 5 | 6 7, so along x lane i's pair is
// (i & ~1, i | 1) and along y (i & 3, (i & 3) + 4). Where a lane is not regular or a
// difference is not finite, the scalar function (its double path) for the active lanes.
template <class V, class WV>
WV WideFragment<V, WV>::quad_derivative(int axis, const WMask& lanes) const {
  const Triangle<N>& t = *triangle_;
  counters().varying_floats_interpolated += std::uint64_t(count_lanes(lanes)) * 2 * N;
  WideFloats out{};
  WMask finite(true);
  for (int k = 0; k < N; ++k) {
    const WFloat& v = floats_[std::size_t(k)];
    const WFloat from([&](auto i) { return v[axis == 0 ? (int(i) & ~1) : (int(i) & 3)]; });
    const WFloat to([&](auto i) { return v[axis == 0 ? (int(i) | 1) : (int(i) & 3) + 4]; });
    out[std::size_t(k)] = to - from;
    finite = finite && isfinite(out[std::size_t(k)]);
  }
  const WMask odd = lanes && (regular_ ? !finite : WMask(true));
  if (any_of(odd)) [[unlikely]]
    for (int lane = 0; lane < kWideLanes; ++lane)
      if (odd[std::size_t(lane)]) {
        const ivec2 p = pixel(lane);
        const Floats<N> d = quad_derivatives(t, p.x, p.y, mode_, axis);
        for (int k = 0; k < N; ++k) out[std::size_t(k)][std::size_t(lane)] = d[std::size_t(k)];
      }
  return make(out);
}

// A shader's varyings over 8 lanes: VaryingsOf<WFloat> for a shader written once over the lane
// type (shader.hpp), else the WideVaryings it spells out; void for a scalar-only shader.
namespace detail {
template <class Shader>
consteval auto wide_varyings_type() {
  if constexpr (requires { typename Shader::WideVaryings; })
    return std::type_identity<typename Shader::WideVaryings>{};
  else if constexpr (requires { typename Shader::template VaryingsOf<WFloat>; })
    return std::type_identity<typename Shader::template VaryingsOf<WFloat>>{};
  else
    return std::type_identity<void>{};
}
}  // namespace detail
template <class Shader>
using wide_varyings_of = typename decltype(detail::wide_varyings_type<Shader>())::type;

// A shader with a wide path: wide varyings matching Varyings member for member, and a
// fragment(const WideFragment<Varyings, wide varyings>&) returning WideColor.
template <class Shader>
concept has_wide_fragment = requires(const Shader& s) {
  requires !std::is_void_v<wide_varyings_of<Shader>>;
  requires detail::wide_varyings_match<typename Shader::Varyings, wide_varyings_of<Shader>>();
  {
    s.fragment(std::declval<const WideFragment<typename Shader::Varyings, wide_varyings_of<Shader>>&>())
  } -> std::same_as<WideColor>;
};

// A shader whose wide fragment() is there but wrong is told so: wide varyings that do not match
// Varyings (VaryingsOf<float> must be Varyings), or a wide fragment() that does not return
// WideColor. One without a callable wide fragment() (none, or hidden by a derived shader's own
// scalar fragment()) takes the scalar path.
template <class Shader>
consteval bool check_wide_fragment() {
  if constexpr (requires { typename Shader::template VaryingsOf<float>; })
    static_assert(std::is_same_v<typename Shader::template VaryingsOf<float>, typename Shader::Varyings>,
                  "a shader written once over the lane type declares `using Varyings = VaryingsOf<float>;`");
  if constexpr (!std::is_void_v<wide_varyings_of<Shader>>) {
    using WV = wide_varyings_of<Shader>;
    static_assert(detail::wide_varyings_match<typename Shader::Varyings, WV>(),
                  "the wide varyings must have Varyings' members in the same order, float as glass::WFloat and "
                  "glm::vecN as glass::WVecN (write them once: template <class F> struct VaryingsOf, with "
                  "glass::Vec3<F> members)");
    using Argument = WideFragment<typename Shader::Varyings, WV>;
    if constexpr (requires(const Shader& s, const Argument& f) { s.fragment(f); })
      static_assert(std::is_same_v<decltype(std::declval<const Shader&>().fragment(std::declval<const Argument&>())),
                                   WideColor>,
                    "the wide fragment() must return glass::WideColor (written once: glass::FragmentColor<Frag>)");
  }
  return true;
}

// A trace is of one fragment (a traced draw takes the scalar path): in lanes, trace() records nothing.
inline void trace(const char*, const WFloat&) {}
inline void trace(const char*, const WVec2&) {}
inline void trace(const char*, const WVec3&) {}
inline void trace(const char*, const WVec4&) {}

inline WMask lanes_of(std::uint32_t bits) {
  const WInt lane([](auto i) { return int(i); });
  return WMask(((WInt(std::int32_t(bits)) >> lane) & 1) != 0);
}
inline std::uint32_t bits_of(const WMask& m) {
  std::uint32_t bits = 0;
  for (int i = 0; i < kWideLanes; ++i) bits |= std::uint32_t(m[std::size_t(i)]) << i;
  return bits;
}

}  // namespace glass
