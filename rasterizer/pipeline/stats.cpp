#include "stats.hpp"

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
