#include "trace.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

namespace glass {

void detail::record_trace(FragmentTrace& t, const char* name, const float* values, int count) {
  t.shader.push_back({name, std::vector<float>(values, values + count)});
}

namespace {

// Shortest text that reads back as the same float ("%.9g" always does; "%g" for most values).
std::string number(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", double(v));
  if (std::strtof(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.9g", double(v));
  return buf;
}

template <class Values>
std::string list(const Values& values) {
  std::string s = "(";
  for (std::size_t i = 0; i < std::size(values); ++i) s += (i ? ", " : "") + number(float(values[i]));
  return s + ")";
}

std::string vec(vec2 v) { return list(std::array<float, 2>{v.x, v.y}); }
std::string vec(vec3 v) { return list(std::array<float, 3>{v.x, v.y, v.z}); }
std::string vec(vec4 v) { return list(std::array<float, 4>{v.x, v.y, v.z, v.w}); }

nlohmann::json json_values(const std::vector<TraceValue>& values) {
  nlohmann::json a = nlohmann::json::array();
  for (const TraceValue& v : values) a.push_back({{"name", v.name}, {"value", v.value}});
  return a;
}

nlohmann::json json_vec(const float* v, int n) { return std::vector<float>(v, v + n); }

}  // namespace

std::string PixelTrace::to_text() const {
  std::ostringstream out;
  out << "pixel (" << pixel.x << ", " << pixel.y << "): " << fragments.size() << " fragment"
      << (fragments.size() == 1 ? "" : "s") << " in " << draws << " draw" << (draws == 1 ? "" : "s") << "\n";
  for (std::size_t k = 0; k < fragments.size(); ++k) {
    const FragmentTrace& f = fragments[k];
    out << "\nfragment " << k << ": draw " << f.draw;
    if (!f.draw_label.empty()) out << " (" << f.draw_label << ")";
    out << ", triangle " << f.triangle;
    if (f.clipped) out << " (clipped: fan triangle " << f.fan_triangle << " of the cut polygon)";
    out << "\n";
    for (int i = 0; i < 3; ++i)
      out << "  v" << i << "  clip " << vec(f.clip[std::size_t(i)]) << "  window " << vec(f.window[std::size_t(i)])
          << "  fixed (" << f.fixed[std::size_t(i)][0] << ", " << f.fixed[std::size_t(i)][1] << ")/256\n";
    out << "  edges E0 " << f.edges[0] << ", E1 " << f.edges[1] << ", E2 " << f.edges[2] << " (all inside)\n";
    out << "  quad  ";
    for (int k = 0; k < 4; ++k) {
      const int qx = (pixel.x & ~1) + k % 2, qy = (pixel.y & ~1) + k / 2;
      out << (k ? ", " : "") << "(" << qx << ", " << qy << ") "
          << (qx == pixel.x && qy == pixel.y ? "this" : (f.quad >> k) & 1u ? "covered" : "helper");
    }
    out << "\n";
    out << "  barycentrics screen " << vec(f.screen_barycentrics) << ", perspective " << vec(f.perspective_barycentrics)
        << "\n";
    out << "  depth " << number(f.depth);
    if (f.stored_depth)
      out << " vs stored " << number(*f.stored_depth) << ": " << (f.depth_passed ? "passed" : "failed");
    else
      out << " (no depth test)";
    out << "\n";
    if (!f.depth_passed) continue;
    for (const TraceValue& v : f.varyings) out << "  varying " << v.name << " = " << list(v.value) << "\n";
    for (const TraceValue& v : f.shader) out << "  trace   " << v.name << " = " << list(v.value) << "\n";
    if (f.color)
      out << "  color " << vec(*f.color) << (f.written ? ", written" : ", not written") << "\n";
    else
      out << "  discarded\n";
  }
  return out.str();
}

std::string PixelTrace::to_json() const {
  nlohmann::json j;
  j["pixel"] = {pixel.x, pixel.y};
  j["draws"] = draws;
  j["fragments"] = nlohmann::json::array();
  for (const FragmentTrace& f : fragments) {
    nlohmann::json o;
    o["draw"] = f.draw;
    o["draw_label"] = f.draw_label;
    o["triangle"] = f.triangle;
    o["fan_triangle"] = f.fan_triangle;
    o["clipped"] = f.clipped;
    nlohmann::json vertices = nlohmann::json::array();
    for (std::size_t i = 0; i < 3; ++i)
      vertices.push_back({{"clip", json_vec(&f.clip[i][0], 4)},
                          {"window", json_vec(&f.window[i][0], 2)},
                          {"fixed", {f.fixed[i][0], f.fixed[i][1]}}});
    o["vertices"] = vertices;
    o["edges"] = {f.edges[0], f.edges[1], f.edges[2]};
    nlohmann::json quad = nlohmann::json::array();
    for (int k = 0; k < 4; ++k)
      quad.push_back({{"pixel", {(pixel.x & ~1) + k % 2, (pixel.y & ~1) + k / 2}}, {"covered", bool((f.quad >> k) & 1u)}});
    o["quad"] = quad;
    o["screen_barycentrics"] = json_vec(&f.screen_barycentrics[0], 3);
    o["perspective_barycentrics"] = json_vec(&f.perspective_barycentrics[0], 3);
    o["depth"] = f.depth;
    o["stored_depth"] = f.stored_depth ? nlohmann::json(*f.stored_depth) : nlohmann::json(nullptr);
    o["depth_passed"] = f.depth_passed;
    o["varyings"] = json_values(f.varyings);
    o["shader"] = json_values(f.shader);
    o["color"] = f.color ? json_vec(&(*f.color)[0], 4) : nlohmann::json(nullptr);
    o["written"] = f.written;
    j["fragments"].push_back(o);
  }
  return j.dump(2) + "\n";
}

}  // namespace glass
