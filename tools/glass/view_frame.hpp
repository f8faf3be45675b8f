// One frame of glass view's window (view_session.cpp) without SDL, so a benchmark can time it
// (benchmarks/view_benchmark.cpp): the image's pixels as the window's RGBA8 bytes, each colour
// channel sRGB-encoded as a PNG's are (encode_srgb8_table), alpha opaque.
#pragma once

#include <cstdint>
#include <vector>

#include <image.hpp>

namespace glass_cli {

inline void window_bytes(const glass::Image& image, std::vector<std::uint8_t>& bytes) {
  bytes.resize(image.pixels.size() * 4);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const glass::vec4& p = image.pixels[i];
    bytes[4 * i + 0] = glass::encode_srgb8_table(p.r), bytes[4 * i + 1] = glass::encode_srgb8_table(p.g);
    bytes[4 * i + 2] = glass::encode_srgb8_table(p.b), bytes[4 * i + 3] = 255;
  }
}

// An 8-bit target's output (RenderResult::srgb8): its bytes as they are, alpha opaque. The same
// bytes as window_bytes of its decoded image (encoding a decoded byte gives the byte back).
inline void window_bytes(const glass::Srgb8Image& image, std::vector<std::uint8_t>& bytes) {
  bytes = image.bytes;
  for (std::size_t i = 3; i < bytes.size(); i += 4) bytes[i] = 255;
}

}  // namespace glass_cli
