// Images in and out through OpenImageIO, and the colour-space conversions at the door.
//
// Inside Glass every colour is a linear float. sRGB appears only here: decoded when a
// colour image is loaded, encoded when an image is saved to an 8-bit format.
//
// Vocabulary, beside mesh.hpp at the top of rasterizer/: every room reads or writes an Image
// (the render target, textures, the normal-map baker, the scene), so none includes a room above it.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "math.hpp"

namespace glass {

// A colour image holds colours, stored sRGB-encoded in 8- and 16-bit files, and is
// decoded to linear on load. A data image (normal map, height map, mask) holds numbers
// and is never decoded, whatever its file says.
enum class ColorRole { color, data };

// Linear RGBA floats, rows top to bottom as in the file (row 0 is the top row).
struct Image {
  int width = 0, height = 0;
  std::vector<vec4> pixels;

  Image() = default;
  Image(int width, int height, vec4 fill = vec4(0, 0, 0, 1));
  vec4& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  const vec4& at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// Size limits, checked before anything is allocated (for a file: against its header, before
// a pixel is read), so a corrupt or hostile header (a PNG claiming 100000x100000) gives a
// glass::Error naming the file and the size instead of an attempt to allocate 160 GB.
// At most kMaxImageSize per side and kMaxImageTexels in all: 2^28 = 16384², the largest
// RenderTarget (kMaxViewportSize, setup.hpp), 4 GiB as linear RGBA floats.
inline constexpr int kMaxImageSize = 32768;             // per side
inline constexpr long long kMaxImageTexels = 1LL << 28;  // width × height

// The sRGB transfer functions (IEC 61966-2-1), exactly, per channel.
float srgb_to_linear(float c);
float linear_to_srgb(float c);
std::uint8_t encode_srgb8(float linear);  // clamp to [0, 1], encode, round to nearest; NaN → 0
// encode_srgb8's bits by tables instead of a pow (Srgb8Tables below). save_image, glass view's
// window and an 8-bit RenderTarget's writes encode with it.
std::uint8_t encode_srgb8_table(float linear);

// Clamp to [0, 1], round v·255 to nearest (halves up); NaN → 0 (alpha). In integer steps, no
// lround: the float product x = v·255 and its whole part i are exact, and so is x − i, so
// i + (x − i >= 0.5) is lround(x) for every float (image_test checks each step's edges).
// Without a branch (a pixel's channels hit 0 and 1 unpredictably): v > 0 ? v : 0 maps NaN and -0
// to +0, then at most 1.
inline std::uint8_t encode_unorm8(float v) {
  const float x = std::min(v > 0 ? v : 0.0f, 1.0f) * 255.0f;
  const int i = int(x);
  return std::uint8_t(i + (x - float(i) >= 0.5f));
}

// encode_srgb8 and its inverse as tables, built once (on first use, thread-safe):
// threshold[k], the smallest float that encodes to k + 1 (found by bisection from encode_srgb8
// itself; threshold[255] = infinity). A positive float's bits order as the float, and a bucket,
// the floats whose bits >> kBucketShift are the same, spans at most 2^-9 of [0, 1) (near 1),
// narrower than any step (the narrowest, near 0, is 1 / (255 × 12.92) = 3e-4; the widest bucket
// against its step is 0.44 of it, near 1): at most one threshold falls inside a bucket. So
// step[b] holds the byte k of the bucket's smallest float (k << 24) and where in the bucket k + 1
// starts (the low kBucketShift bits of threshold[k], or 2^kBucketShift when it starts past the
// bucket): the byte is k, plus 1 from there on. One load and one integer comparison, no pow.
// Equal to encode_srgb8 for every float because encode_srgb8 never decreases: image_test's
// DISABLED_ exhaustive test checks every float of [0, 1] (12 s, by hand); the suite checks each
// step's edges. decode[k] = srgb_to_linear(k / 255), what the byte k means (as load_image
// decodes a PNG), and encode(decode[k]) = k for every k (tested).
struct Srgb8Tables {
  static constexpr int kBucketShift = 15;
  static constexpr std::uint32_t kLowBits = (1u << kBucketShift) - 1;
  static constexpr std::uint32_t kOneBits = 0x3F800000u;  // 1.0f
  static constexpr std::size_t kBuckets = (kOneBits >> kBucketShift) + 1;
  std::array<float, 256> threshold{};
  std::array<std::uint32_t, kBuckets> step{};  // 130 KB
  std::array<float, 256> decode{};

  // = encode_srgb8(linear), for every float. Clamped without a branch, as encode_unorm8 (NaN
  // and -0 to +0, in bucket 0: byte 0; 1 and above to 1.0, the last bucket: byte 255).
  std::uint8_t encode(float linear) const {
    const float x = std::min(linear > 0 ? linear : 0.0f, 1.0f);
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x), s = step[bits >> kBucketShift];
    return std::uint8_t((s >> 24) + ((bits & kLowBits) >= (s & 0xFFFFFFu)));
  }
};
const Srgb8Tables& srgb8_tables();

// 8-bit sRGB RGBA as GL's SRGB8_ALPHA8 and an 8-bit PNG store it (an 8-bit RenderTarget's
// pixels): r, g, b sRGB-encoded (encode_srgb8_table), alpha linear (encode_unorm8), 4 bytes a
// pixel, rows top to bottom.
struct Srgb8Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> bytes;  // r g b a, r g b a, ...: width × height × 4

  Srgb8Image() = default;
  Srgb8Image(int width, int height);  // transparent black (every byte 0); the limits below
  const std::uint8_t* at(int x, int y) const { return &bytes[4 * (std::size_t(y) * std::size_t(width) + std::size_t(x))]; }
  vec4 color(int x, int y) const;  // decoded: Srgb8Tables::decode for r g b, a / 255
};

// Every pixel decoded (Srgb8Image::color); and every pixel encoded as save_image encodes one.
Image decode_srgb8_image(const Srgb8Image& image);
Srgb8Image encode_srgb8_image(const Image& image);

// Loads an image with 1 to 4 channels (grey, grey+alpha, RGB, RGBA; any further channels are
// ignored) of 8, 16 or 32 bits.
// Colour images stored as sRGB (as OpenImageIO reports them; 8- and 16-bit files that
// say nothing are taken as sRGB) are decoded to linear. Alpha is never decoded.
// Throws glass::Error naming the file when it cannot be read, when its header gives a
// size beyond the limits above (before reading a pixel), or when it is not a single 2D
// image (a volume, depth > 1).
Image load_image(const std::filesystem::path& path, ColorRole role = ColorRole::color);

// Saves by extension: .png, .jpg, .jpeg, .tga, .bmp as 8-bit sRGB-encoded RGBA (alpha
// stored linear); .exr, .tif, .tiff as 32-bit linear float RGBA. Writes a
// temporary file beside the target and renames it into place, so a failed save leaves
// no half-written file (nor the temporary). Throws glass::Error naming the file, also for
// an Image whose size is out of the limits above or does not match its pixels. A data image
// (a normal map) is stored as its numbers in 8-bit files too, not sRGB-encoded: load it
// back with ColorRole::data.
void save_image(const std::filesystem::path& path, const Image& image, ColorRole role = ColorRole::color);
// An 8-bit image (an 8-bit RenderTarget's): to an 8-bit format its bytes as they are, encoded no
// second time; to a float format decoded (decode_srgb8_image). As above otherwise.
void save_image(const std::filesystem::path& path, const Srgb8Image& image);

}  // namespace glass
