// What was simulated: counters of the work each optional effect costs, so a test can prove
// that an effect a scene does not use costs nothing ("simulate only the effects a scene
// calls for"). DrawStats (stats.hpp) counts the fixed stages of one draw; these count the
// optional ones, wherever they run: the sampler, the lighting, tangent generation, the
// mipmap builder, the interpolator, render-target allocation.
//
// Each thread keeps its own running totals (a thread_local, so counting takes no lock and
// never changes a result); counters() is this thread's. glass::render() reports the
// difference across a render. Counting is one integer addition where the work is done.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <ostream>

namespace glass {

struct SimulationCounters {
  std::uint64_t texture_samples = 0;              // texture(), texture_lod(), texture_grad() calls
  std::uint64_t texels_fetched = 0;               // texels read by those samples (all levels, all taps)
  std::uint64_t lighting_evaluations = 0;         // one light's reflected() term at one point
  std::uint64_t tangent_frames_generated = 0;     // vertices given a tangent by generate_tangents()
  std::uint64_t varying_floats_interpolated = 0;  // floats interpolated for fragments and their derivatives
  std::uint64_t mip_levels_built = 0;             // levels above 0 computed by a texture's mip chain
  std::uint64_t depth_buffers_allocated = 0;      // render targets created with a depth buffer

  SimulationCounters& operator+=(const SimulationCounters& o);
  friend SimulationCounters operator-(SimulationCounters a, const SimulationCounters& b);
  friend bool operator==(const SimulationCounters&, const SimulationCounters&) = default;
};

std::ostream& operator<<(std::ostream& out, const SimulationCounters& c);

// Each counter's name and member, in the order above: the one list printing and arithmetic use.
inline constexpr std::array<std::pair<const char*, std::uint64_t SimulationCounters::*>, 7> kCounterFields{{
    {"texture samples", &SimulationCounters::texture_samples},
    {"texels fetched", &SimulationCounters::texels_fetched},
    {"lighting evaluations", &SimulationCounters::lighting_evaluations},
    {"tangent frames generated", &SimulationCounters::tangent_frames_generated},
    {"varying floats interpolated", &SimulationCounters::varying_floats_interpolated},
    {"mip levels built", &SimulationCounters::mip_levels_built},
    {"depth buffers allocated", &SimulationCounters::depth_buffers_allocated},
}};

namespace detail {
inline thread_local SimulationCounters thread_counters;
}

// This thread's running totals since it started.
inline SimulationCounters& counters() { return detail::thread_counters; }

}  // namespace glass
