#include "render_target.hpp"

#include "counters.hpp"

#include <string>

#include "../error.hpp"
#include "setup.hpp"
#include "tiles.hpp"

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

// On every core (DrawOptions::threads' default: GLASS_THREADS or all), in bands of rows: a
// 1080p clear writes 41 MB, a tenth of a flat frame's time on one thread. Each pixel gets the
// same value whoever writes it.
void RenderTarget::clear(vec4 color, float depth, int threads) {
  constexpr std::size_t kBand = std::size_t{1} << 16;  // pixels a thread clears at a time
  const std::size_t pixels = color_.pixels.size();
  parallel_for((pixels + kBand - 1) / kBand, resolve_threads(threads), [&](std::size_t band) {
    const std::size_t begin = band * kBand, end = std::min(pixels, begin + kBand);
    std::fill(color_.pixels.begin() + std::ptrdiff_t(begin), color_.pixels.begin() + std::ptrdiff_t(end), color);
    if (!depth_.empty()) std::fill(depth_.begin() + std::ptrdiff_t(begin), depth_.begin() + std::ptrdiff_t(end), depth);
  });
}

void RenderTarget::save(const std::filesystem::path& path) const { save_image(path, color_); }

}  // namespace glass
