// Pipeline statistics, counted per draw (as GL's pipeline statistics queries).
// The counts after clipping are of the triangles the clipper emits: a triangle cut by the
// near plane can become two.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <ostream>

namespace glass {

struct DrawStats {
  std::uint64_t vertices_shaded = 0;         // vertex() calls
  std::uint64_t triangles_in = 0;            // assembled from the index list
  std::uint64_t triangles_nonfinite = 0;     // dropped: a clip position was NaN or infinite
  std::uint64_t triangles_outside = 0;       // dropped: wholly outside the clip volume
  std::uint64_t triangles_clipped = 0;       // cut by a clip plane (near, far, guard band)
  std::uint64_t triangles_culled = 0;        // dropped by Cull::back / Cull::front
  std::uint64_t triangles_zero_area = 0;     // dropped: no area once snapped to the pixel grid
  std::uint64_t triangles_rasterized = 0;    // kept by setup (one whose bounds hold no pixel centre is not walked)
  std::uint64_t fragments_generated = 0;     // pixel centres covered
  std::uint64_t fragments_depth_passed = 0;  // passed the depth test (all, without one)
  std::uint64_t fragments_shaded = 0;        // fragment() calls
  std::uint64_t fragments_discarded = 0;     // fragment() returned std::nullopt

  DrawStats& operator+=(const DrawStats& o);
  friend bool operator==(const DrawStats&, const DrawStats&) = default;
};

std::ostream& operator<<(std::ostream& out, const DrawStats& s);

// Each count's name and member, in the order above: the one list printing and arithmetic use.
inline constexpr std::array<std::pair<const char*, std::uint64_t DrawStats::*>, 12> kDrawStatFields{{
    {"vertices shaded", &DrawStats::vertices_shaded},
    {"triangles in", &DrawStats::triangles_in},
    {"triangles non-finite", &DrawStats::triangles_nonfinite},
    {"triangles outside", &DrawStats::triangles_outside},
    {"triangles clipped", &DrawStats::triangles_clipped},
    {"triangles culled", &DrawStats::triangles_culled},
    {"triangles zero-area", &DrawStats::triangles_zero_area},
    {"triangles rasterized", &DrawStats::triangles_rasterized},
    {"fragments generated", &DrawStats::fragments_generated},
    {"fragments depth-passed", &DrawStats::fragments_depth_passed},
    {"fragments shaded", &DrawStats::fragments_shaded},
    {"fragments discarded", &DrawStats::fragments_discarded},
}};

}  // namespace glass
