// glass view: a window onto the pipeline (issue 17), drawn by Glass on every core and
// presented by SDL2, with an overlay drawn by Dear ImGui (view_overlay.hpp) in a panel beside the
// image. The library never links SDL or ImGui: only the glass command does, and only when CMake
// finds both (Debian's libsdl2-dev and libimgui-dev); without them `glass view` says so and exits 1.
//
//   glass view [scene.json] [--size WxH] [--color-format rgba32f|srgb8_alpha8] [--script FILE]
//
// The mouse and the keys are listed in view_overlay.hpp (kKeyHelp), in the window's Keys tab and
// on the terminal (h or ?): drag orbits, shift- or middle-drag pans, the wheel zooms, right-drag
// and the arrow keys move the first point light, a click selects a pixel; v, m, f, x, t, n, c switch
// the view, the shading model, the filter, the rasterizer, the threads, the samples at rest and
// the target's colour format (float or 8-bit sRGB: RenderSettings::color_format).
// While the camera moves the window shows one sample per pixel; at rest, the samples at rest.
//
// A screenshot (s: out/view_<n>.png) is rendered afresh and saved by save_image, as `glass
// render` does; the viewer prints the `glass render` command (--eye, --target, --light in
// round-trip decimals, and the keys' options) that writes the same bits. A click renders the
// pixel's history (RenderOptions::trace_pixel, one sample per pixel, as glass render traces)
// and the triangle_ids view for the magnifier; j saves the history as JSON beside the command
// that prints the same document.
//
// The scene file is watched (its time and size, every 250 ms): a save reloads it. A save with an
// error (the JSON, a value, a missing texture) keeps the last good scene on screen, shows the
// error (file:line:column) in the overlay and on stderr, and the viewer keeps running. Files the
// scene names (meshes, textures) are not watched: save the scene to reload them.
//
// --script FILE drives the window without a person (tests/glass_cli_test.cpp under Xvfb): one
// command a line, each turned into the SDL events a person's hand would make and handled by the
// same event loop, one a frame: `drag DX DY [left|middle|right]` (pixels), `click X Y` (image
// pixels), `wheel N`, `key NAME` (an SDL key name: v, x, Left, Escape...), `screenshot PATH`,
// `grab PATH` (the image part of the window at rest, read back from it, as a data PNG),
// `grab_window PATH` (the whole window, overlay and all), `trace PATH` (the selected pixel's
// history as JSON), `stats PATH` (the overlay's numbers of the image at rest: samples, DrawStats,
// SimulationCounters, each object's shader variant, a line each), `copy FROM TO` (a file copied,
// as an editor's save), `quit`. '#' starts a
// comment. A script that does not quit ends the viewer after its last line.
#pragma once

#include <string>

namespace glass_cli {

struct ViewArgs {
  std::string scene;  // empty: the showcase
  int width = 0, height = 0;  // 0: the scene's
  std::string script;
  std::string color_format;  // --color-format: rgba32f or srgb8_alpha8; empty: the scene's
  int camera = -1;           // --camera: a glTF file's camera (ModelSceneOptions::camera); -1: the default
};

// Runs the window until quit; 0 on a normal quit. Throws glass::Error when there is no display,
// no SDL2 in this build, or the scene or the script is bad.
int run_view(const ViewArgs& args);

}  // namespace glass_cli
