#include "render_target.hpp"

#include "counters.hpp"

#include <cstdint>
#include <cstring>
#include <string>

#if defined(__AVX2__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "../error.hpp"
#include "setup.hpp"
#include "tiles.hpp"

namespace glass {

// Every target draw() can fill is an Image Glass can hold (image.hpp's limits).
static_assert(kMaxViewportSize <= kMaxImageSize &&
              static_cast<long long>(kMaxViewportSize) * kMaxViewportSize <= kMaxImageTexels);

const char* color_format_name(ColorFormat format) {
  switch (format) {
    case ColorFormat::rgba32f: return "rgba32f";
    case ColorFormat::srgb8_alpha8: return "srgb8_alpha8";
  }
  return "?";
}

std::optional<ColorFormat> parse_color_format(std::string_view name) {
  for (const ColorFormat f : {ColorFormat::rgba32f, ColorFormat::srgb8_alpha8})
    if (name == color_format_name(f)) return f;
  return std::nullopt;
}

RenderTarget::RenderTarget(int width, int height, TargetOptions options)
    : width_(width), height_(height), format_(options.color_format) {
  if (width < 1 || height < 1 || width > kMaxViewportSize || height > kMaxViewportSize)
    throw Error("render target size " + std::to_string(width) + "x" + std::to_string(height) +
                " is out of range (1 to " + std::to_string(kMaxViewportSize) + " per side)");
  if (format_ != ColorFormat::rgba32f && format_ != ColorFormat::srgb8_alpha8)
    throw Error("render target: colour format " + std::to_string(int(format_)) +
                " is not one of ColorFormat's (rgba32f, srgb8_alpha8)");
  if (format_ == ColorFormat::rgba32f) {
    color_ = Image(width, height);
  } else {
    color8_ = Srgb8Image(width, height);
    const std::uint8_t black[4] = {0, 0, 0, 255};  // as the float target starts: opaque black
    for (std::size_t i = 0; i < color8_.bytes.size(); i += 4) std::memcpy(&color8_.bytes[i], black, 4);
    srgb8_ = &srgb8_tables();
  }
  if (options.depth) {
    depth_.assign(std::size_t(width) * std::size_t(height), 1.0f);
    ++counters().depth_buffers_allocated;
  }
}

void RenderTarget::wrong_format(const char* what) const {
  throw Error(std::string("RenderTarget::") + what + " is " +
              (format_ == ColorFormat::rgba32f ? "an srgb8_alpha8 target's; this target is rgba32f (linear floats)"
                                               : "an rgba32f target's; this target is srgb8_alpha8 (8-bit)") +
              ": read_color, write_color and read_image work on either");
}

Image RenderTarget::read_image() const {
  return format_ == ColorFormat::rgba32f ? color_ : decode_srgb8_image(color8_);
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

// Fills [begin, end) (a multiple of 4 bytes) with copies of the 4 bytes at `value`, streaming
// as fill_16_bytes does (an 8-bit 1080p target is 8 MB).
void fill_4_bytes(std::uint8_t* begin, std::uint8_t* end, const std::uint8_t (&value)[4], [[maybe_unused]] bool stream) {  // unused without SSE2
#if defined(__SSE2__)
  if (stream && reinterpret_cast<std::uintptr_t>(begin) % 16 == 0) {
    std::uint32_t word;
    std::memcpy(&word, value, 4);
    const __m128i v = _mm_set1_epi32(int(word));
    for (; begin + 16 <= end; begin += 16) _mm_stream_si128(reinterpret_cast<__m128i*>(begin), v);
    _mm_sfence();
  }
#endif
  for (; begin < end; begin += 4) std::memcpy(begin, value, 4);
}

}  // namespace

// On every core (DrawOptions::threads' default: GLASS_THREADS or all), in bands of 64k pixels.
// Each pixel gets the same value whoever writes it.
void RenderTarget::clear(vec4 color, float depth, int threads) {
  constexpr std::size_t kBand = std::size_t{1} << 16;  // pixels a thread clears at a time
  const std::size_t pixels = std::size_t(width_) * std::size_t(height_);
  constexpr std::size_t kStreamPixels = std::size_t{1} << 20;  // 16 MiB of colour and more: stream
  const bool stream = pixels >= kStreamPixels;
  const float c[4] = {color.r, color.g, color.b, color.a}, d[4] = {depth, depth, depth, depth};
  std::uint8_t c8[4] = {};
  if (format_ == ColorFormat::srgb8_alpha8)
    c8[0] = srgb8_->encode(color.r), c8[1] = srgb8_->encode(color.g), c8[2] = srgb8_->encode(color.b),
    c8[3] = encode_unorm8(color.a);
  parallel_for((pixels + kBand - 1) / kBand, resolve_threads(threads), [&](std::size_t band) {
    const std::size_t begin = band * kBand, end = std::min(pixels, begin + kBand);
    if (format_ == ColorFormat::rgba32f)
      fill_16_bytes(&color_.pixels[begin].r, &color_.pixels[begin].r + 4 * (end - begin), c, stream);
    else
      fill_4_bytes(color8_.bytes.data() + 4 * begin, color8_.bytes.data() + 4 * end, c8, stream);
    if (!depth_.empty()) fill_16_bytes(depth_.data() + begin, depth_.data() + end, d, stream);
  });
}

void RenderTarget::write_srgb8_block(const std::array<ivec2, 2>& quad, std::uint32_t lanes, const float (&c)[4][8]) {
  alignas(32) std::uint32_t words[8];
#if defined(__AVX2__)
  const Srgb8Tables& t = *srgb8_;
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  // Clamped to [0, 1] as Srgb8Tables::encode clamps: max_ps returns its second operand for a NaN
  // and for ±0, so NaN and -0 become +0 (byte 0); 1 or more becomes 1.0 (byte 255: the last
  // bucket starts at 255 and has no step).
  const auto clamped = [&](const float* v) { return _mm256_min_ps(_mm256_max_ps(_mm256_load_ps(v), zero), one); };
  const __m256i low_bits = _mm256_set1_epi32(int(Srgb8Tables::kLowBits)), edge_bits = _mm256_set1_epi32(0xFFFFFF);
  const auto srgb = [&](const float* v) {  // (s >> 24) + (low >= edge), s = step[bits >> kBucketShift]
    const __m256i bits = _mm256_castps_si256(clamped(v));
    const __m256i s = _mm256_i32gather_epi32(reinterpret_cast<const int*>(t.step.data()),
                                             _mm256_srli_epi32(bits, Srgb8Tables::kBucketShift), 4);
    const __m256i below = _mm256_cmpgt_epi32(_mm256_and_si256(s, edge_bits), _mm256_and_si256(bits, low_bits));
    return _mm256_add_epi32(_mm256_add_epi32(_mm256_srli_epi32(s, 24), _mm256_set1_epi32(1)), below);  // below: -1
  };
  const auto unorm = [&](const float* v) {  // encode_unorm8: i + (x - i >= 0.5), x = a · 255
    const __m256 x = _mm256_mul_ps(clamped(v), _mm256_set1_ps(255.0f));
    const __m256i i = _mm256_cvttps_epi32(x);
    const __m256 fraction = _mm256_sub_ps(x, _mm256_cvtepi32_ps(i));
    return _mm256_sub_epi32(i, _mm256_castps_si256(_mm256_cmp_ps(fraction, _mm256_set1_ps(0.5f), _CMP_GE_OQ)));
  };
  const __m256i rgba = _mm256_or_si256(_mm256_or_si256(srgb(c[0]), _mm256_slli_epi32(srgb(c[1]), 8)),
                                       _mm256_or_si256(_mm256_slli_epi32(srgb(c[2]), 16), _mm256_slli_epi32(unorm(c[3]), 24)));
  _mm256_store_si256(reinterpret_cast<__m256i*>(words), rgba);
#else
  for (int i = 0; i < 8; ++i) {
    const std::uint8_t p[4] = {srgb8_->encode(c[0][i]), srgb8_->encode(c[1][i]), srgb8_->encode(c[2][i]),
                               encode_unorm8(c[3][i])};
    std::memcpy(&words[i], p, 4);
  }
#endif
  for (int q = 0; q < 2; ++q)
    for (int row = 0; row < 2; ++row) {
      const int first = 4 * row + 2 * q;  // the lane of the quad's row's left pixel
      const std::uint32_t in_row = (lanes >> first) & 0x3u;
      const int x = quad[std::size_t(q)].x, y = quad[std::size_t(q)].y + row;
      if (in_row == 0x3u) {
        std::memcpy(&color8_.bytes[4 * index(x, y)], &words[first], 8);
        continue;
      }
      for (int i = 0; i < 2; ++i)
        if ((in_row >> i) & 1u) std::memcpy(&color8_.bytes[4 * index(x + i, y)], &words[first + i], 4);
    }
}

void RenderTarget::save(const std::filesystem::path& path) const {
  if (format_ == ColorFormat::rgba32f)
    save_image(path, color_);
  else
    save_image(path, color8_);
}

}  // namespace glass
