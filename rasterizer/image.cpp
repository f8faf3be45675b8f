#include "image.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <bit>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <system_error>

#include "error.hpp"
#include "platform.hpp"

namespace glass {

namespace {

// "" for a size within the limits (image.hpp); otherwise why not, as "out of range (…)".
std::string size_problem(long long w, long long h) {
  if (w >= 1 && h >= 1 && w <= kMaxImageSize && h <= kMaxImageSize && w * h <= kMaxImageTexels) return "";
  return "out of range (1 to " + std::to_string(kMaxImageSize) + " per side, at most " +
         std::to_string(kMaxImageTexels) + " texels)";
}

std::string size_text(long long w, long long h) {
  std::string s = std::to_string(w);
  s += 'x';
  s += std::to_string(h);
  return s;
}

}  // namespace

Image::Image(int w, int h, vec4 fill) : width(w), height(h) {
  if (const std::string why = size_problem(w, h); !why.empty())
    throw Error("image size " + size_text(w, h) + " is " + why);
  pixels.assign(std::size_t(w) * std::size_t(h), fill);
}

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : float(std::pow((double(c) + 0.055) / 1.055, 2.4));
}

float linear_to_srgb(float c) {
  return c <= 0.0031308f ? c * 12.92f : float(1.055 * std::pow(double(c), 1.0 / 2.4) - 0.055);
}

std::uint8_t encode_srgb8(float linear) {
  if (!(linear > 0)) return 0;
  return encode_unorm8(linear_to_srgb(std::min(linear, 1.0f)));
}

const Srgb8Tables& srgb8_tables() {
  using T = Srgb8Tables;
  static const T tables = [] {
    T t;
    for (int k = 1; k <= 255; ++k) {
      std::uint32_t below = 0, at = T::kOneBits;  // encode(below) < k <= encode(at)
      while (at - below > 1) {
        const std::uint32_t mid = below + (at - below) / 2;
        (encode_srgb8(std::bit_cast<float>(mid)) >= k ? at : below) = mid;
      }
      t.threshold[std::size_t(k - 1)] = std::bit_cast<float>(at);
    }
    t.threshold[255] = std::numeric_limits<float>::infinity();
    std::size_t k = 0;  // thresholds at or below the bucket's first float
    for (std::size_t b = 0; b < T::kBuckets; ++b) {
      const float lowest = std::bit_cast<float>(std::uint32_t(b << T::kBucketShift));
      while (k < 255 && t.threshold[k] <= lowest) ++k;
      const float highest = std::bit_cast<float>(std::uint32_t(((b + 1) << T::kBucketShift) - 1));
      if (k + 1 < 255 && t.threshold[k + 1] <= highest)  // two steps in one bucket: the premise broke
        throw Error("srgb8_tables: two sRGB steps in one bucket; kBucketShift is too large");
      const std::uint32_t next = std::bit_cast<std::uint32_t>(t.threshold[k]);  // infinity for k = 255
      const std::uint32_t edge = next >> T::kBucketShift == b ? (next & T::kLowBits) : T::kLowBits + 1;
      t.step[b] = std::uint32_t(k) << 24 | edge;
    }
    for (int c = 0; c < 256; ++c) t.decode[std::size_t(c)] = srgb_to_linear(float(c) / 255.0f);
    return t;
  }();
  return tables;
}

std::uint8_t encode_srgb8_table(float linear) { return srgb8_tables().encode(linear); }

Srgb8Image::Srgb8Image(int w, int h) : width(w), height(h) {
  if (const std::string why = size_problem(w, h); !why.empty())
    throw Error("image size " + size_text(w, h) + " is " + why);
  bytes.assign(std::size_t(w) * std::size_t(h) * 4, 0);
}

vec4 Srgb8Image::color(int x, int y) const {
  const std::uint8_t* p = at(x, y);
  const Srgb8Tables& t = srgb8_tables();
  return vec4(t.decode[p[0]], t.decode[p[1]], t.decode[p[2]], float(p[3]) / 255.0f);
}

Image decode_srgb8_image(const Srgb8Image& image) {
  Image out(image.width, image.height);
  const Srgb8Tables& t = srgb8_tables();
  for (std::size_t i = 0; i < out.pixels.size(); ++i) {
    const std::uint8_t* p = &image.bytes[4 * i];
    out.pixels[i] = vec4(t.decode[p[0]], t.decode[p[1]], t.decode[p[2]], float(p[3]) / 255.0f);
  }
  return out;
}

Srgb8Image encode_srgb8_image(const Image& image) {
  Srgb8Image out(image.width, image.height);
  const Srgb8Tables& t = srgb8_tables();
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const vec4& c = image.pixels[i];
    std::uint8_t* p = &out.bytes[4 * i];
    p[0] = t.encode(c.r), p[1] = t.encode(c.g), p[2] = t.encode(c.b), p[3] = encode_unorm8(c.a);
  }
  return out;
}

namespace {

std::string quoted(const std::filesystem::path& p) {
  std::string s(1, '\'');  // built step by step: g++ 12 warns falsely (-Wrestrict) on "'" + s + "'"
  s += p.string();
  s += '\'';
  return s;
}

bool is_srgb_file(const OIIO::ImageSpec& spec) {
  const std::string space = spec.get_string_attribute("oiio:ColorSpace");
  if (!space.empty()) return OIIO::Strutil::iequals(space, "sRGB");
  return spec.format.basetype == OIIO::TypeDesc::UINT8 || spec.format.basetype == OIIO::TypeDesc::UINT16;
}

}  // namespace

Image load_image(const std::filesystem::path& path, ColorRole role) {
  // In plain words what OpenImageIO would say less clearly ("Not a PNG file" for a folder).
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error("cannot read image " + quoted(path) + ": it is a folder");
  if (!std::filesystem::exists(path, ec)) throw Error("cannot read image " + quoted(path) + ": no such file");
  // Alpha stays as stored (straight, as PNG keeps it): OpenImageIO would otherwise
  // premultiply on read, in the file's encoded colour space.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) throw Error("cannot read image " + quoted(path) + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  // The header's word, checked before a pixel is read or allocated (image.hpp's limits).
  if (const std::string why = size_problem(spec.width, spec.height); !why.empty())
    throw Error("image " + quoted(path) + ": its header says " + size_text(spec.width, spec.height) + ", " + why);
  // read_image reads all `depth` slices of a volume: the buffer below holds one.
  if (spec.depth != 1)
    throw Error("image " + quoted(path) + " is a volume (depth " + std::to_string(spec.depth) +
                "), not a 2D image");
  // Channels past the fourth (an EXR's depth, say) are not read: the buffer stays 4 per texel at most.
  const int channels = std::min(spec.nchannels, 4);
  if (channels < 1) throw Error("image " + quoted(path) + " has no channels");
  std::vector<float> raw(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data()))
    throw Error("cannot read image " + quoted(path) + ": " + in->geterror());
  const bool decode = role == ColorRole::color && is_srgb_file(spec);
  const auto colour = [decode](float c) { return decode ? srgb_to_linear(c) : c; };

  Image image(spec.width, spec.height);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const float* p = &raw[i * std::size_t(channels)];
    vec4& out = image.pixels[i];
    if (channels <= 2)
      out = vec4(colour(p[0]), colour(p[0]), colour(p[0]), channels == 2 ? p[1] : 1.0f);
    else
      out = vec4(colour(p[0]), colour(p[1]), colour(p[2]), channels >= 4 ? p[3] : 1.0f);
  }
  return image;
}

namespace {

// "" for an image whose members agree and whose size is within the limits; otherwise why not.
// (Image and Srgb8Image are plain structs: their members may disagree, and OpenImageIO would
// read past the pixels.)
std::string save_size_problem(int width, int height, std::size_t values, std::size_t per_pixel, const char* what) {
  if (const std::string why = size_problem(width, height); !why.empty())
    return "its size " + size_text(width, height) + " is " + why;
  if (values != std::size_t(width) * std::size_t(height) * per_pixel)
    return "it is " + size_text(width, height) + " but has " + std::to_string(values) + " " + what;
  return "";
}

// By extension: true for the 8-bit formats, false for the float ones; glass::Error for others.
bool is_eight_bit_file(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tga" || ext == ".bmp") return true;
  if (ext == ".exr" || ext == ".tif" || ext == ".tiff") return false;
  throw Error("cannot save image " + quoted(path) + ": unknown extension '" + ext +
              "' (use .png, .jpg, .tga, .bmp for 8-bit sRGB, .exr, .tif for linear float)");
}

// Writes width × height RGBA pixels, `bytes` (8-bit, sRGB-encoded when `srgb`) or `floats`
// (linear), through a temporary file renamed into place.
void write_pixels(const std::filesystem::path& path, int width, int height, const std::uint8_t* bytes, bool srgb,
                  const vec4* floats) {
  const bool eight_bit = bytes != nullptr;
  OIIO::ImageSpec spec(width, height, 4, eight_bit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  spec.attribute("oiio:ColorSpace", eight_bit && srgb ? "sRGB" : "Linear");
  spec.attribute("oiio:UnassociatedAlpha", 1);  // the pixels are straight alpha: store them as they are

  // Where it goes, checked first so the message says why in plain words.
  std::error_code ec;
  const std::filesystem::path folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (!std::filesystem::exists(folder, ec))
    throw Error("cannot save image " + quoted(path) + ": the folder " + quoted(folder) + " does not exist");
  if (!std::filesystem::is_directory(folder, ec))
    throw Error("cannot save image " + quoted(path) + ": " + quoted(folder) + " is not a folder");
  if (std::filesystem::is_directory(path, ec)) throw Error("cannot save image " + quoted(path) + ": it is a folder");

  // The temporary keeps the extension, which tells OpenImageIO the format; the process id and
  // a counter keep it apart from other processes' and threads' saves.
  static std::atomic<unsigned> counter{0};
  std::filesystem::path tmp = path;
  std::string tmp_name(1, '.');
  tmp_name += path.stem().string();
  tmp_name += ".tmp";
  tmp_name += std::to_string(detail::process_id());
  tmp_name += '-';
  tmp_name += std::to_string(counter++);
  tmp_name += path.extension().string();
  tmp.replace_filename(tmp_name);
  bool created = false;  // only a temporary this call made is removed
  const auto fail = [&](const std::string& why) {
    std::error_code ignored;
    if (created) std::filesystem::remove(tmp, ignored);
    throw Error("cannot save image " + quoted(path) + ": " + why);
  };
  // Created here first for the system's reason when it cannot be (a read-only or full disk,
  // no permission); OpenImageIO's own message would not say. OpenImageIO then rewrites it.
  if (detail::create_empty_file(tmp)) {
    created = true;
  } else {
    fail("cannot create the temporary file " + quoted(tmp) + " beside it: " + std::strerror(errno));
  }
  {
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) fail(OIIO::geterror());
    if (!out->open(tmp.string(), spec)) fail(out->geterror());
    const bool wrote = eight_bit ? out->write_image(OIIO::TypeDesc::UINT8, bytes)
                                 : out->write_image(OIIO::TypeDesc::FLOAT, floats);
    if (!wrote) fail(out->geterror());
    if (!out->close()) fail(out->geterror());
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail(ec.message());
}

}  // namespace

void save_image(const std::filesystem::path& path, const Image& image, ColorRole role) {
  if (const std::string why = save_size_problem(image.width, image.height, image.pixels.size(), 1, "pixels"); !why.empty())
    throw Error("cannot save image " + quoted(path) + ": " + why);
  if (!is_eight_bit_file(path)) return write_pixels(path, image.width, image.height, nullptr, false, image.pixels.data());
  const std::size_t n = image.pixels.size();
  std::vector<std::uint8_t> bytes(n * 4);
  const auto encode = role == ColorRole::color ? encode_srgb8_table : encode_unorm8;
  for (std::size_t i = 0; i < n; ++i) {
    const vec4& c = image.pixels[i];
    bytes[4 * i + 0] = encode(c.r), bytes[4 * i + 1] = encode(c.g), bytes[4 * i + 2] = encode(c.b);
    bytes[4 * i + 3] = encode_unorm8(c.a);
  }
  write_pixels(path, image.width, image.height, bytes.data(), role == ColorRole::color, nullptr);
}

void save_image(const std::filesystem::path& path, const Srgb8Image& image) {
  if (const std::string why = save_size_problem(image.width, image.height, image.bytes.size(), 4, "bytes"); !why.empty())
    throw Error("cannot save image " + quoted(path) + ": " + why);
  if (is_eight_bit_file(path)) return write_pixels(path, image.width, image.height, image.bytes.data(), true, nullptr);
  const Image decoded = decode_srgb8_image(image);
  write_pixels(path, image.width, image.height, nullptr, false, decoded.pixels.data());
}

}  // namespace glass
