// Per-draw state, as an aggregate with defaults: DrawOptions{.cull = Cull::back}.
#pragma once

#include <optional>

#include "rect.hpp"

namespace glass {

struct PixelTrace;  // trace.hpp

// Which triangles setup throws away. Front faces are counter-clockwise in normalised
// device coordinates (GL's default), so as seen on screen. GL's default is no culling.
enum class Cull { none, back, front };

// The depth comparison, fragment depth against the stored depth (GL's glDepthFunc).
enum class CompareOp { never, less, less_equal, equal, greater, greater_equal, not_equal, always };

// How varyings vary across a triangle (GLSL's interpolation qualifiers, for the whole draw).
enum class Interpolation {
  perspective,    // GLSL's default "smooth": linear in eye space, as a surface attribute is
  noperspective,  // linear in screen space (affine texture mapping: wrong under perspective)
  flat,           // constant: the provoking vertex's values (the triangle's first vertex)
};

// Which algorithm turns a set-up triangle into covered pixels. Both take the same snapped
// fixed-point vertices and the same top-left rule, and cover exactly the same pixels with
// the same edge values (tests/rasterize_scanline_test.cpp), so the image never depends on it.
enum class Rasterizer {
  halfspace,  // Pineda's edge functions over the bounding box, 8x8 blocks at a time (rasterize_halfspace.hpp)
  scanline,   // the classic algorithm: walk the left and right edges, fill spans (rasterize_scanline.hpp)
};

// Which fragment path shades (pipeline/wide_fragment.hpp). Both give the same bits; the scalar
// path is the one to step through, the wide one shades 4x2 blocks of pixels in 8 SIMD lanes.
enum class ShadingPath {
  automatic,  // wide for a shader that has a wide fragment(), except in the single-threaded mode
              // and in unoptimised (Debug) builds
  scalar,     // always one fragment at a time (process_fragment, fragment_stage.hpp)
  wide,       // wide for a shader that has one, at any thread count
};

struct DrawOptions {
  Cull cull = Cull::none;
  bool depth_test = true;  // ignored (as in GL) when the target has no depth buffer
  CompareOp depth_compare = CompareOp::less;
  bool depth_write = true;
  Interpolation interpolation = Interpolation::perspective;
  std::optional<Rect> viewport = std::nullopt;  // where NDC [-1,1]² lands, in pixels; default: the whole target
  std::optional<Rect> scissor = std::nullopt;   // pixels outside are never written; default: no scissor
  // Threads that draw (tiles.hpp): 0 = the GLASS_THREADS environment variable if set, else
  // every core; 1 = the single-threaded mode, the whole draw on the calling thread, triangle
  // by triangle, for stepping through in a debugger. The image is the same for every count.
  int threads = 0;
  int tile_size = 128;  // pixels a side of the screen tiles triangles are binned into (threads != 1), 4 to
                        // 16384, at most 65,536 tiles a draw (tiles.hpp, kMaxTiles)
  Rasterizer rasterizer = Rasterizer::halfspace;
  // Fractional bits vertices snap to (setup.hpp), 0 to 8: 8 (1/256 pixel, as D3D11 and Vulkan
  // implementations do) is the default and the most accurate; fewer is an accuracy knob that
  // shows why sub-pixel precision matters (examples/08_accuracy_cost).
  int subpixel_bits = 8;
  // The scalar path always serves a shader without a wide fragment(), a traced draw, the
  // scanline rasterizer and GLASS_BREAK_AT, whatever this says.
  ShadingPath shading = ShadingPath::automatic;
  PixelTrace* trace = nullptr;  // record every fragment at trace->pixel into it (trace.hpp)
  const char* label = "";       // what the trace calls this draw
};

}  // namespace glass
