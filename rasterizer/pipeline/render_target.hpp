// What a draw writes into: colour, in one of two formats, and optionally a float depth buffer.
//
// The colour format (TargetOptions::color_format), as GL names its internal formats:
//   rgba32f       linear float RGBA, 16 bytes a pixel (the default): each write stores the
//                 shader's floats as they are. color(x, y) and image() are these floats.
//   srgb8_alpha8  8-bit RGBA, 4 bytes a pixel, as GL's SRGB8_ALPHA8 (a window's usual buffer):
//                 each write is encoded once, r g b by the sRGB transfer function of the value
//                 clamped to [0, 1] rounded to nearest (encode_srgb8, by its table), alpha
//                 linear (encode_unorm8), so every path (scalar, wide), thread count and build
//                 gives the same bytes; these are the bytes saving the float target's image to
//                 a PNG would store. A read decodes with the exact 256-entry table
//                 (Srgb8Tables::decode). srgb8_image() is the bytes; save() to a PNG writes them
//                 as they are, to an EXR decoded.
// read_color and write_color work on either format; color(x, y) and image() are the float
// target's own floats, and srgb8_image() the 8-bit target's bytes: each throws glass::Error,
// naming the format, on the other.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "../image.hpp"
#include "rect.hpp"

namespace glass {

enum class ColorFormat {
  rgba32f,       // linear float RGBA, 16 bytes a pixel (the default)
  srgb8_alpha8,  // 8-bit sRGB-encoded RGB and linear alpha, 4 bytes a pixel (GL's SRGB8_ALPHA8)
};

// "rgba32f", "srgb8_alpha8": as scene files ("render": {"color_format": ...}) and glass render's
// --color-format spell them; parse_color_format gives nullopt for any other name.
const char* color_format_name(ColorFormat format);
std::optional<ColorFormat> parse_color_format(std::string_view name);

struct TargetOptions {
  bool depth = true;  // allocate a depth buffer (without one, draws skip the depth test, as in GL)
  ColorFormat color_format = ColorFormat::rgba32f;
};

class RenderTarget {
 public:
  // Throws glass::Error, with the size, for sizes outside 1..kMaxViewportSize (16384, setup.hpp:
  // the largest viewport draw() accepts) per side; checked before anything is allocated. The
  // largest target, 16384², is 2^28 pixels: 4 GiB of float colour (1 GiB of 8-bit) and 1 GiB of depth.
  RenderTarget(int width, int height, TargetOptions options = {});

  int width() const { return width_; }
  int height() const { return height_; }
  Rect rect() const { return {0, 0, width(), height()}; }
  bool has_depth() const { return !depth_.empty(); }
  ColorFormat color_format() const { return format_; }

  // Every pixel to `color` (an 8-bit target: encoded once, as a write), every depth to `depth`,
  // on `threads` threads (0: as DrawOptions::threads 0, GLASS_THREADS or every core; 1: the
  // calling thread only).
  void clear(vec4 color = vec4(0, 0, 0, 1), float depth = 1.0f, int threads = 0);

  // Either format. read_color: the colour as linear floats (an 8-bit pixel decoded);
  // write_color: what a draw's fragment writes (an 8-bit pixel encoded once, as above).
  vec4 read_color(int x, int y) const {
    if (format_ == ColorFormat::rgba32f) return color_.at(x, y);
    return color8_.color(x, y);
  }
  void write_color(int x, int y, float r, float g, float b, float a) {
    if (format_ == ColorFormat::rgba32f) [[likely]] {
      vec4& o = color_.at(x, y);
      o.r = r, o.g = g, o.b = b, o.a = a;
    } else {
      write_srgb8(x, y, r, g, b, a);
    }
  }
  void write_color(int x, int y, vec4 c) { write_color(x, y, c.r, c.g, c.b, c.a); }

  // The wide path's write into an 8-bit target (srgb8_alpha8 only): the lanes of `lanes` (bit i:
  // lane i) of a block of two 2x2 quads with top-left pixels quad[0] and quad[1], lane i at
  // quad[(i / 2) % 2] + (i % 2, i / 4) (rasterize_quads.hpp) with the colour c[0..3][i]. Each
  // lane's bytes are write_color's (tests/srgb8_target_test.cpp compares the paths); the 8 lanes
  // are encoded at once (with AVX2: each channel's table entries read by one gather, the same
  // integer comparison per lane) and a quad's full row of 2 is stored as 8 bytes.
  // Out of line: the float path's block, into which the fragment stage is flattened, stays as it was.
  void write_srgb8_block(const std::array<ivec2, 2>& quad, std::uint32_t lanes, const float (&c)[4][8]);

  // The float target's pixels (rgba32f only).
  vec4& color(int x, int y) {
    if (format_ != ColorFormat::rgba32f) [[unlikely]]
      wrong_format("color(x, y)");
    return color_.at(x, y);
  }
  const vec4& color(int x, int y) const {
    if (format_ != ColorFormat::rgba32f) [[unlikely]]
      wrong_format("color(x, y)");
    return color_.at(x, y);
  }
  // The same without the check: the fragment stage's float write, once it has checked the format.
  vec4& color_unchecked(int x, int y) { return color_.at(x, y); }
  const Image& image() const {
    if (format_ != ColorFormat::rgba32f) [[unlikely]]
      wrong_format("image()");
    return color_;
  }
  // The 8-bit target's bytes (srgb8_alpha8 only).
  const Srgb8Image& srgb8_image() const {
    if (format_ != ColorFormat::srgb8_alpha8) [[unlikely]]
      wrong_format("srgb8_image()");
    return color8_;
  }
  // Either format: the colours as linear floats, a copy (an 8-bit target's decoded).
  Image read_image() const;

  float& depth(int x, int y) { return depth_[index(x, y)]; }
  float depth(int x, int y) const { return depth_[index(x, y)]; }

  // See save_image: a float target to an 8-bit format is sRGB-encoded, to a float format stays
  // linear; an 8-bit target to an 8-bit format writes its bytes as they are, to a float format
  // decoded. The file appears complete or not at all.
  void save(const std::filesystem::path& path) const;

 private:
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width()) + std::size_t(x); }
  // One 8-bit pixel, encoded by the tables (one load and one comparison a channel, no pow) and
  // stored as one 4-byte word, put together in a register: four byte stores to an array and a
  // 4-byte load of it would wait for the stores (a failed store forward, a dozen cycles a pixel).
  void write_srgb8(int x, int y, float r, float g, float b, float a) {
    std::uint8_t* p = &color8_.bytes[4 * index(x, y)];
    if constexpr (std::endian::native == std::endian::little) {
      const std::uint32_t word = std::uint32_t(srgb8_->encode(r)) | std::uint32_t(srgb8_->encode(g)) << 8 |
                                 std::uint32_t(srgb8_->encode(b)) << 16 | std::uint32_t(encode_unorm8(a)) << 24;
      std::memcpy(p, &word, 4);
    } else {
      p[0] = srgb8_->encode(r), p[1] = srgb8_->encode(g), p[2] = srgb8_->encode(b), p[3] = encode_unorm8(a);
    }
  }
  [[noreturn]] void wrong_format(const char* what) const;

  int width_ = 0, height_ = 0;
  ColorFormat format_ = ColorFormat::rgba32f;
  Image color_;         // rgba32f's pixels (empty otherwise)
  Srgb8Image color8_;   // srgb8_alpha8's bytes (empty otherwise)
  const Srgb8Tables* srgb8_ = nullptr;  // srgb8_tables(), looked up once
  std::vector<float> depth_;
};

}  // namespace glass
