#include "stats.hpp"

#include "counters.hpp"

namespace glass {

DrawStats& DrawStats::operator+=(const DrawStats& o) {
  for (const auto& [name, member] : kDrawStatFields) this->*member += o.*member;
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
  for (const auto& [name, member] : kCounterFields) this->*member += o.*member;
  return *this;
}

SimulationCounters operator-(SimulationCounters a, const SimulationCounters& b) {
  for (const auto& [name, member] : kCounterFields) a.*member -= b.*member;
  return a;
}

std::ostream& operator<<(std::ostream& out, const SimulationCounters& c) {
  for (const auto& [name, member] : kCounterFields) out << name << " " << c.*member << "\n";
  return out;
}

}  // namespace glass
