// The standard scenes (standard_scenes.hpp) drawn by OpenGL 3.3 core, headless: an EGL display
// on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless), a context with no surface
// (EGL_KHR_surfaceless_context), drawing into a framebuffer object of RGBA32F colour and
// DEPTH_COMPONENT32F depth. On a machine without a GPU driver this is Mesa's llvmpipe (its
// JIT-compiled SIMD rasterizer); LIBGL_ALWAYS_SOFTWARE=1 is set (unless already set) so that a
// GPU's render node is not picked instead. LP_NUM_THREADS, read when the display is
// initialised, sets llvmpipe's threads: set it before constructing a GlRenderer (once per
// process; llvmpipe_compare forks a child per thread count).
//
// Everything a scene draws with is uploaded from the scene itself: the Mesh's vertices and
// indices as they are, every mip level of Glass's own chain (Texture::level) as RGBA32F, the
// same matrices, light and material; the fragment formulas are Glass's, translated to GLSL 330
// in gl_renderer.cpp. The conventions are made Glass's: clip depth [0, 1] (glClipControl,
// GL 4.5 / ARB_clip_control), counter-clockwise front faces, depth test less, and the image read
// back with row 0 at the top (GL's row 0 is the bottom one).
#pragma once

#include <memory>
#include <string>

#include "standard_scenes.hpp"

namespace glass::bench {

// The framebuffer's colour buffer.
enum class GlColorBuffer {
  rgba32f,  // linear floats, what a Glass RenderTarget holds: both write the same data
  srgb8,    // SRGB8_ALPHA8 with GL_FRAMEBUFFER_SRGB: what a window shows, llvmpipe's 8-bit fast path;
            // GL encodes each written colour to sRGB, as Glass's save does
};

// How the textured scenes' fragment shaders choose the level of detail λ.
enum class GlLod {
  // texture(): llvmpipe's own λ, what a GL program writes. llvmpipe takes uv's derivatives from
  // differences over the 2x2 pixel quad and λ = log2(ρ) from lp_build_fast_log2, a piecewise-
  // linear log2 (exact at powers of two, up to 0.086 low in between), so its trilinear blend
  // between two levels differs from Glass's by up to about 0.09.
  implicit,
  // textureLod() with Glass's λ computed in the shader: the exact derivatives at the pixel centre
  // (uv·(1/w) and 1/w = gl_FragCoord.w are affine in window coordinates, so their quad
  // differences are their derivatives, and d(uv)/dx = (d(uv/w)/dx − uv·d(1/w)/dx) · w), ρ the
  // longer footprint in texels (sampler.cpp's footprint_texels) and λ = log2(ρ). A diagnostic:
  // it shows what is left when both choose the same λ.
  exact,
};

struct GlOptions {
  GlColorBuffer color = GlColorBuffer::rgba32f;
  GlLod lod = GlLod::implicit;
};

class GlRenderer {
 public:
  // Creates the display, context and framebuffer. Throws glass::Error saying what is missing
  // (no EGL, no surfaceless platform, no GL 3.3 core context, no glClipControl) and which
  // Debian packages provide it.
  GlRenderer(int width, int height, GlOptions options = {});
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  const std::string& renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  const std::string& version() const;   // GL_VERSION
  bool is_llvmpipe() const;

  // Compiles the scene's program and uploads its mesh and textures (replacing the previous
  // scene's). Throws glass::Error for a scene it cannot draw identically (more than one point
  // light, directional lights, a specular model other than Blinn-Phong, a size other than the
  // renderer's) or a GLSL error (with the log).
  void load(const StandardScene& scene);
  void load(const StandardScene& scene, GlLod lod);  // with this GlLod instead of the options' one
  void draw_frame();  // glClear + the draw: queued, not waited for
  void finish();      // glFinish
  // ms per frame, the median over `frames` frames of draw_frame + finish, after `warmup` of them
  // (the median, not the mean: a frame another process interrupts does not move it).
  double time_ms_per_frame(int warmup, int frames);
  // Linear RGBA floats, row 0 the top row (as Glass's RenderTarget); from an srgb8 buffer, each
  // byte decoded by srgb_to_linear (so encode_srgb8 gives the stored byte back).
  Image read_image();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace glass::bench
