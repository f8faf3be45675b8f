// glass view's overlay, drawn with Dear ImGui (Debian's libimgui-dev and its SDL2 renderer
// backend) in a panel right of the image, never over it: the image in the window stays Glass's
// own bytes. Four tabs: the frame (time, fps, settings, the shader variant of each object, the
// scene file's error), the statistics (DrawStats and SimulationCounters of the last frame), the
// pixel (the clicked pixel's history and the magnifier) and the keys.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "view_state.hpp"

namespace glass_cli {

enum class OverlayTab { frame, statistics, pixel, keys };
enum class OverlayAction { none, save_trace };

// The mouse and the keys, as the Keys tab and the terminal list them (h or ?).
struct KeyHelp {
  const char* keys;
  const char* what;
};
inline constexpr std::array<KeyHelp, 18> kKeyHelp{{
    {"drag", "orbit the camera about its target"},
    {"shift-drag, middle-drag", "pan (the target follows the hand)"},
    {"wheel", "zoom towards the target"},
    {"right-drag, arrow keys", "move the first point light about the target"},
    {"click", "select a pixel: its history and the magnifier (Pixel tab)"},
    {"v / V", "next / previous debug view"},
    {"m / M", "next / previous shading model of every object"},
    {"f", "next texture filter: nearest, bilinear, trilinear, anisotropic 16x"},
    {"x", "rasterizer: halfspace / scanline (the same image)"},
    {"t", "threads: all cores / 1 (the same image)"},
    {"n", "samples per pixel at rest: 1, 4, 16"},
    {"c", "colour target: linear float (rgba32f) / 8-bit sRGB (srgb8_alpha8)"},
    {"r", "reset the camera and the light"},
    {"s", "screenshot (out/view_<n>.png) and the glass render command for it"},
    {"j", "save the selected pixel's history as JSON (out/view_trace_<n>.json)"},
    {"h, ?", "these keys"},
    {"q, Esc", "quit"},
    {"the scene file", "is watched: save it and the window reloads it"},
}};

// kKeyHelp as text, a line each, for the terminal.
std::string view_help();

// Draws the panel for this frame (between ImGui::NewFrame and ImGui::Render); `select` brings a
// tab to the front. Returns what a button asked for.
OverlayAction draw_overlay(const ViewState& s, std::optional<OverlayTab> select);

}  // namespace glass_cli
