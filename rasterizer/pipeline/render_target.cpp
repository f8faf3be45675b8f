#include "render_target.hpp"

#include "counters.hpp"

#include <string>

#include "../error.hpp"
#include "setup.hpp"

namespace glass {

// Every target draw() can fill is an Image Glass can hold (image.hpp's limits).
static_assert(kMaxViewportSize <= kMaxImageSize &&
              static_cast<long long>(kMaxViewportSize) * kMaxViewportSize <= kMaxImageTexels);

RenderTarget::RenderTarget(int width, int height, TargetOptions options) {
  if (width < 1 || height < 1 || width > kMaxViewportSize || height > kMaxViewportSize)
    throw Error("render target size " + std::to_string(width) + "x" + std::to_string(height) +
                " is out of range (1 to " + std::to_string(kMaxViewportSize) + " per side)");
  color_ = Image(width, height);
  if (options.depth) {
    depth_.assign(color_.pixels.size(), 1.0f);
    ++counters().depth_buffers_allocated;
  }
}

void RenderTarget::clear(vec4 color, float depth) {
  std::fill(color_.pixels.begin(), color_.pixels.end(), color);
  std::fill(depth_.begin(), depth_.end(), depth);
}

void RenderTarget::save(const std::filesystem::path& path) const { save_image(path, color_); }

}  // namespace glass
