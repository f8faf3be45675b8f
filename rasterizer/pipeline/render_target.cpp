#include "render_target.hpp"

#include "counters.hpp"

#include <cstdint>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

namespace {

// Fills [begin, end) with copies of the 16 bytes at `value`; with `stream`, by non-temporal
// stores where the CPU has them and `begin` is 16-byte aligned: a store that misses the cache
// then does not first read the line it overwrites, and leaves the caches alone. A 1080p clear
// is 41 MB, far beyond the caches, and this VM fills it at about 6 GB/s with ordinary stores,
// 12-14 GB/s streaming (a tenth to a fifth of a frame of the standard scenes at one thread,
// by perf). A small target is better left in the cache for the draw that follows (the
// accuracy report's 640x360 frames read back after their draw took twice as long after a
// streaming clear). The values stored are the same either way.
void fill_16_bytes(float* begin, float* end, const float (&value)[4], [[maybe_unused]] bool stream) {  // unused without SSE2
#if defined(__SSE2__)
  if (stream && reinterpret_cast<std::uintptr_t>(begin) % 16 == 0) {
    const __m128 v = _mm_loadu_ps(value);
    for (; begin + 4 <= end; begin += 4) _mm_stream_ps(begin, v);
    _mm_sfence();  // the streaming stores are seen before the draw's ordinary ones
  }
#endif
  for (int k = 0; begin < end; ++begin, k = (k + 1) % 4) *begin = value[k];
}

}  // namespace

// On every core (DrawOptions::threads' default: GLASS_THREADS or all), in bands of 64k pixels.
// Each pixel gets the same value whoever writes it.
void RenderTarget::clear(vec4 color, float depth, int threads) {
  constexpr std::size_t kBand = std::size_t{1} << 16;  // pixels a thread clears at a time
  const std::size_t pixels = color_.pixels.size();
  constexpr std::size_t kStreamPixels = std::size_t{1} << 20;  // 16 MiB of colour and more: stream
  const bool stream = pixels >= kStreamPixels;
  const float c[4] = {color.r, color.g, color.b, color.a}, d[4] = {depth, depth, depth, depth};
  parallel_for((pixels + kBand - 1) / kBand, resolve_threads(threads), [&](std::size_t band) {
    const std::size_t begin = band * kBand, end = std::min(pixels, begin + kBand);
    fill_16_bytes(&color_.pixels[begin].r, &color_.pixels[begin].r + 4 * (end - begin), c, stream);
    if (!depth_.empty()) fill_16_bytes(depth_.data() + begin, depth_.data() + end, d, stream);
  });
}

void RenderTarget::save(const std::filesystem::path& path) const { save_image(path, color_); }

}  // namespace glass
