#include "trace.hpp"

namespace glass {

void detail::record_trace(FragmentTrace& t, const char* name, const float* values, int count) {
  t.shader.push_back({name, std::vector<float>(values, values + count)});
}

std::string PixelTrace::to_text() const { return {}; }
std::string PixelTrace::to_json() const { return {}; }

}  // namespace glass
