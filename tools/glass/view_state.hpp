// glass view's state (view_session.cpp), which the overlay (view_overlay.cpp) shows: the scene as
// loaded and as drawn, the camera and the light as the mouse moved them, the keys' settings, the
// last frame's numbers and the selected pixel's history.
#pragma once

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <pipeline/counters.hpp>
#include <pipeline/options.hpp>
#include <pipeline/stats.hpp>
#include <pipeline/trace.hpp>
#include <scene/scene.hpp>

namespace glass_cli {

inline constexpr int kPanelWidth = 420;       // the overlay's panel, right of the image (never over it)
inline constexpr int kMinWindowHeight = 600;  // room for the panel beside a small image
inline constexpr int kMagnifierRadius = 5;    // the magnifier shows (2r+1)² pixels about the selected one

// A point orbiting a target: yaw about up and pitch towards it, and the distance, measured from a
// base position (the scene's own), whose direction is yaw 0. The camera's eye orbits its target;
// the first point light orbits the camera's target too.
struct Orbit {
  glass::vec3 target{0}, up{0, 1, 0};
  double distance = 1, yaw = 0, pitch = 0;

  static Orbit of(const glass::vec3& from, const glass::vec3& target, const glass::vec3& up) {
    Orbit o;
    o.target = target;
    o.up = glm::normalize(up);
    const glm::dvec3 d = glm::dvec3(from) - glm::dvec3(target);
    o.distance = glm::length(d);
    if (o.distance > 0) o.pitch = std::asin(std::clamp(glm::dot(d, glm::dvec3(o.up)) / o.distance, -1.0, 1.0));
    return o;
  }

  // The position for the base `from` (about `base_target`): yaw turns about up, pitch tilts towards it.
  glass::vec3 position(const glass::vec3& from, const glass::vec3& base_target) const {
    const glm::dvec3 up = glm::dvec3(this->up);
    glm::dvec3 back = glm::dvec3(from) - glm::dvec3(base_target);  // the base direction, flattened
    if (glm::length(back - glm::dot(back, up) * up) < 1e-12) back = std::abs(up.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    back = glm::normalize(back - glm::dot(back, up) * up);
    const glm::dvec3 right = glm::cross(up, back);
    const glm::dvec3 around = std::cos(yaw) * back + std::sin(yaw) * right;
    const glm::dvec3 d = distance * (std::cos(pitch) * around + std::sin(pitch) * up);
    return glass::vec3(glm::dvec3(target) + d);
  }

  bool operator==(const Orbit&) const = default;
};

// A clicked pixel: its history (PixelTrace, as `glass render --trace-pixel` prints it) and the
// pixels about it for the magnifier, from a one-sample render of what the window shows.
struct Selection {
  glass::ivec2 pixel{0, 0};
  glass::PixelTrace trace{};
  std::string text{};     // trace.to_text()
  std::string command{};  // the glass render command that prints the same history
  // (2r+1)² each, row by row from the top left: each pixel's colour (linear), and the colour of
  // the triangle that owns its centre in the triangle_ids view (alpha 0: no triangle, or outside).
  std::vector<glass::vec4> colors{}, owners{};
};

// The image in the window: how it was drawn and what the pipeline did for it.
struct Frame {
  int samples = 0;  // 0: none yet
  double render_seconds = 0;  // glass::render's (RenderResult::seconds)
  double seconds = 0;         // the frame's: the render, the window's bytes and their upload
  glass::DrawStats stats{};
  glass::SimulationCounters counters{};
  std::vector<std::string> variants{};
};

struct ViewState {
  std::string name{};        // the scene file, or "the showcase"
  int width = 0, height = 0;  // of the image (the window is wider: the panel)
  glass::Scene loaded{};     // the scene file as last loaded and drawn without an error
  glass::Scene scene{};      // `loaded` with the keys', the mouse's overrides: what is drawn
  Orbit home{}, orbit{};     // the camera's eye about its target
  bool has_light = false;    // the scene has a point light (the right drag moves the first)
  Orbit light_home{}, light{};
  glass::View view = glass::View::color;
  int shading = -1, filter = -1;  // into kShadingModels, kFilters; -1: as the scene says
  glass::Rasterizer rasterizer = glass::Rasterizer::halfspace;
  std::optional<glass::ColorFormat> color_format{};  // the target's (c, --color-format); none: the scene's
  int threads = 0;       // RenderOptions::threads: 0 all cores, 1 single-threaded
  int rest_samples = 1;  // at rest; 1 while the camera moves
  Frame frame{};
  std::deque<double> moving_seconds{};  // Frame::seconds of the last frames drawn at one sample
  std::optional<Selection> selection{};
  bool selection_stale = false;  // something changed since the selection's trace was taken
  std::string error{};           // the last save of the scene file that failed, until one works
  std::vector<std::string> warnings{};  // what loading the scene let pass (as glass render prints them), each once
};

}  // namespace glass_cli
