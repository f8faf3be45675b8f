// glass view: a window onto the pipeline (issue 17), drawn by Glass on every core and
// presented by SDL2. The library never links SDL: only the glass command does, and only when
// CMake finds SDL2 (Debian's libsdl2-dev); without it `glass view` says so and exits 1.
//
//   glass view [scene.json] [--size WxH] [--script FILE]
//
// Mouse: drag to orbit about the target, wheel to zoom. Keys: v / V the next / previous debug
// view, m / M the shading model of every object, f the texture filter, t threads (all / 1), n the
// samples at rest (1, 4, 16), r reset the camera, s screenshot, h or ? the keys, q or Esc quit. While the camera
// moves the window shows one sample per pixel; at rest, the scene's own count.
//
// A screenshot (out/view_<n>.png) is rendered afresh at the scene's samples and saved by
// save_image, as `glass render` does; the viewer prints the `glass render` command (with
// --eye and --target, the orbited camera in round-trip decimal) that writes the same bits.
//
// --script FILE drives the window without a person (tests/glass_view_test under Xvfb): one
// command a line, each turned into the SDL events a person's hand would make and handled by the
// same event loop, one a frame: `drag DX DY` (pixels, left button), `wheel N`, `key NAME`
// (an SDL key name: v, r, s, q, Escape...), `screenshot PATH` (a screenshot at PATH), `grab PATH`
// (the window's own pixels at rest, read back from it, as a data PNG), `quit`.
// '#' starts a comment. A script that does not quit ends the viewer after its last line.
#pragma once

#include <string>

namespace glass_cli {

struct ViewArgs {
  std::string scene;  // empty: the showcase
  int width = 0, height = 0;  // 0: the scene's
  std::string script;
};

// Runs the window until quit; 0 on a normal quit. Throws glass::Error when there is no display,
// no SDL2 in this build, or the scene or the script is bad.
int run_view(const ViewArgs& args);

}  // namespace glass_cli
