#include "stats.hpp"

#include "counters.hpp"

namespace glass {

DrawStats& DrawStats::operator+=(const DrawStats& o) {
  vertices_shaded += o.vertices_shaded;
  triangles_in += o.triangles_in;
  triangles_nonfinite += o.triangles_nonfinite;
  triangles_outside += o.triangles_outside;
  triangles_clipped += o.triangles_clipped;
  triangles_culled += o.triangles_culled;
  triangles_zero_area += o.triangles_zero_area;
  triangles_rasterized += o.triangles_rasterized;
  fragments_generated += o.fragments_generated;
  fragments_depth_passed += o.fragments_depth_passed;
  fragments_shaded += o.fragments_shaded;
  fragments_discarded += o.fragments_discarded;
  return *this;
}

std::ostream& operator<<(std::ostream& out, const DrawStats& s) {
  return out << "vertices shaded " << s.vertices_shaded << "\ntriangles in " << s.triangles_in
             << ", non-finite " << s.triangles_nonfinite << ", outside " << s.triangles_outside << ", clipped "
             << s.triangles_clipped << ", culled " << s.triangles_culled << ", zero-area " << s.triangles_zero_area
             << ", rasterized " << s.triangles_rasterized << "\nfragments generated " << s.fragments_generated
             << ", depth-passed " << s.fragments_depth_passed << ", shaded " << s.fragments_shaded
             << ", discarded " << s.fragments_discarded << "\n";
}

}  // namespace glass

namespace glass {

SimulationCounters& SimulationCounters::operator+=(const SimulationCounters& o) {
  texture_samples += o.texture_samples;
  texels_fetched += o.texels_fetched;
  lighting_evaluations += o.lighting_evaluations;
  tangent_frames_generated += o.tangent_frames_generated;
  varying_floats_interpolated += o.varying_floats_interpolated;
  mip_levels_built += o.mip_levels_built;
  depth_buffers_allocated += o.depth_buffers_allocated;
  return *this;
}

SimulationCounters operator-(SimulationCounters a, const SimulationCounters& b) {
  a.texture_samples -= b.texture_samples;
  a.texels_fetched -= b.texels_fetched;
  a.lighting_evaluations -= b.lighting_evaluations;
  a.tangent_frames_generated -= b.tangent_frames_generated;
  a.varying_floats_interpolated -= b.varying_floats_interpolated;
  a.mip_levels_built -= b.mip_levels_built;
  a.depth_buffers_allocated -= b.depth_buffers_allocated;
  return a;
}

std::ostream& operator<<(std::ostream& out, const SimulationCounters& c) {
  return out << "texture samples " << c.texture_samples << ", texels fetched " << c.texels_fetched
             << "\nlighting evaluations " << c.lighting_evaluations << "\ntangent frames generated "
             << c.tangent_frames_generated << "\nvarying floats interpolated " << c.varying_floats_interpolated
             << "\nmip levels built " << c.mip_levels_built << "\ndepth buffers allocated " << c.depth_buffers_allocated
             << "\n";
}

}  // namespace glass
