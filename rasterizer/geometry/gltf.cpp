#include "gltf.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include "../error.hpp"
#include "../platform.hpp"
#include "tangents.hpp"

namespace glass {

namespace {

using Path = std::filesystem::path;
using glm::dmat3;
using glm::dmat4;
using glm::dvec3;

using detail::in_quotes;

std::string num(std::size_t n) { return std::to_string(n); }
std::string num(int n) { return std::to_string(n); }

// "material 2 'Skin'" ("material 2" without a name), built by appending: GCC 12 at -O3 warns
// falsely (-Wrestrict) on " " + in_quotes(name).
template <class N>
std::string named(const char* kind, N index, const std::string& name) {
  std::string s = kind;
  s.append(" ").append(num(index));
  if (!name.empty()) s.append(" ").append(in_quotes(name));
  return s;
}

// tinygltf's image callback: decode nothing. A data-URI image keeps its encoded bytes
// (tinygltf would otherwise drop them); external files and bufferView images are read by
// Glass itself, through load_image, after parsing.
bool keep_encoded_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
  if (image->uri.empty() && image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

// Extensions Glass understands well enough to honour when a file requires them.
// KHR_mesh_quantization only widens the accessor types, which the reader below decodes;
// KHR_materials_unlit and KHR_materials_emissive_strength are read into GltfMaterial.
const std::set<std::string> kSupportedRequired = {"KHR_mesh_quantization", "KHR_texture_transform",
                                                  "KHR_materials_unlit", "KHR_materials_emissive_strength"};

// What an extension Glass lacks would have needed; compressions and image formats also say what
// Glass reads instead.
std::string why_unsupported(const std::string& ext) {
  if (ext == "KHR_draco_mesh_compression") return " (Draco-compressed geometry; Glass reads uncompressed buffers only)";
  if (ext == "EXT_meshopt_compression") return " (meshoptimizer-compressed buffers; Glass reads uncompressed buffers only)";
  if (ext == "KHR_texture_basisu") return " (Basis Universal / KTX2 textures; Glass reads PNG and JPEG images only)";
  if (ext == "EXT_texture_webp") return " (WebP textures; Glass reads PNG and JPEG images only)";
  return "";
}

// Refuses a file whose extensionsRequired names an extension Glass lacks, naming every one.
void check_required(const std::vector<std::string>& required, const Path& path) {
  std::string unsupported;
  for (const std::string& ext : required) {
    if (kSupportedRequired.count(ext)) continue;
    if (!unsupported.empty()) unsupported += ", ";
    unsupported += in_quotes(ext) + why_unsupported(ext);
  }
  if (!unsupported.empty())
    throw Error(path.string() + ": extensionsRequired names " + unsupported + ", which Glass does not support");
}

// The file's extensionsRequired, read before tinygltf parses it: tinygltf fails on what a required
// extension changes (a Draco primitive's accessors have no bufferView) with an error that does not
// name the extension. A .glb's JSON is its first chunk (Binary glTF: a 12-byte header, then the
// chunk's length, its type "JSON" and the text). What is not readable JSON is left to tinygltf's error.
std::vector<std::string> extensions_required(const Path& path, bool binary) {
  std::ifstream in(path, std::ios::binary);
  std::string text;
  if (binary) {
    unsigned char header[20] = {};
    in.read(reinterpret_cast<char*>(header), sizeof header);
    if (in.gcount() != sizeof header || std::memcmp(header + 16, "JSON", 4) != 0) return {};
    const std::uint32_t length = std::uint32_t(header[12]) | std::uint32_t(header[13]) << 8 |
                                 std::uint32_t(header[14]) << 16 | std::uint32_t(header[15]) << 24;
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec || length > size - sizeof header) return {};
    text.resize(length);
    in.read(text.data(), std::streamsize(length));
    if (in.gcount() != std::streamsize(length)) return {};
  } else {
    std::ostringstream all;
    all << in.rdbuf();
    text = all.str();
  }
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  std::vector<std::string> names;
  if (!j.is_object()) return names;
  const auto it = j.find("extensionsRequired");
  if (it == j.end() || !it->is_array()) return names;
  for (const nlohmann::json& e : *it)
    if (e.is_string()) names.push_back(e.get<std::string>());
  return names;
}

// Percent-decoding of a relative URI (glTF's uris are RFC 3986: a space is %20).
std::string uri_decode(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    const auto hex = [](char c) {
      return c >= '0' && c <= '9'   ? c - '0'
             : c >= 'a' && c <= 'f' ? c - 'a' + 10
             : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                    : -1;
    };
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out.push_back(char(hex(uri[i + 1]) * 16 + hex(uri[i + 2])));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

void add_lines(std::vector<std::string>& out, const std::string& text, const Path& path) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(path.string() + ": " + line);
}

// glTF's images are 8-bit PNG or JPEG; a base colour texture "MUST contain 8-bit values
// encoded with the sRGB opto-electronic transfer function", whatever the file's own colour
// tag (a PNG's gAMA or a "Linear" tag that load_image would honour). So every image is read
// as numbers (ColorRole::data) and the colour ones are decoded here, always (alpha never).
Texture load_gltf_texture(const Path& file, ColorRole role) {
  Image image = load_image(file, ColorRole::data);
  if (role == ColorRole::color)
    for (vec4& p : image.pixels) p = vec4(srgb_to_linear(p.r), srgb_to_linear(p.g), srgb_to_linear(p.b), p.a);
  return Texture(image);
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  std::replace(s.begin(), s.end(), '\n', ';');
  return s;
}

// One accessor, bounds-checked once, then read element by element.
struct View {
  const unsigned char* data = nullptr;  // nullptr: no bufferView, every element is zero
  std::size_t stride = 0, count = 0;
  int components = 0, component_type = 0, component_size = 0;
  bool normalized = false;

  // Component c of element i, decoded as glTF defines normalised integers
  // (f = c / (2^b − 1) unsigned, max(c / (2^(b−1) − 1), −1) signed).
  double get(std::size_t i, int c) const {
    if (!data) return 0.0;
    const unsigned char* p = data + i * stride + std::size_t(c) * std::size_t(component_size);
    const auto as = [p]<typename T>(T) {
      T v;
      std::memcpy(&v, p, sizeof v);
      return v;
    };
    switch (component_type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return as(float());
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const double v = as(std::int8_t());
        return normalized ? std::max(v / 127.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        const double v = as(std::uint8_t());
        return normalized ? v / 255.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        const double v = as(std::int16_t());
        return normalized ? std::max(v / 32767.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        const double v = as(std::uint16_t());
        return normalized ? v / 65535.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return as(std::uint32_t());
      default:
        return 0.0;  // refused in view()
    }
  }
};

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    default:
      return "a matrix type";
  }
}

}  // namespace

SamplerState gltf_sampler(int wrap_s, int wrap_t, int mag_filter, int min_filter, const std::string& where) {
  const auto wrap = [&](int code, const char* name) {
    switch (code) {
      case 10497: return Wrap::repeat;
      case 33648: return Wrap::mirrored_repeat;
      case 33071: return Wrap::clamp_to_edge;
      default: throw Error(where + ": " + name + " " + std::to_string(code) + " is not a glTF wrap mode (10497, 33648, 33071)");
    }
  };
  SamplerState s;
  s.wrap_u = wrap(wrap_s, "wrapS");
  s.wrap_v = wrap(wrap_t, "wrapT");
  switch (mag_filter) {
    case -1: case 9729: s.mag_filter = Filter::linear; break;
    case 9728: s.mag_filter = Filter::nearest; break;
    default: throw Error(where + ": magFilter " + std::to_string(mag_filter) + " is not a glTF filter (9728, 9729)");
  }
  switch (min_filter) {
    case 9728: s.min_filter = Filter::nearest, s.mip_filter = MipFilter::none; break;
    case 9729: s.min_filter = Filter::linear, s.mip_filter = MipFilter::none; break;
    case 9984: s.min_filter = Filter::nearest, s.mip_filter = MipFilter::nearest; break;
    case 9985: s.min_filter = Filter::linear, s.mip_filter = MipFilter::nearest; break;
    case 9986: s.min_filter = Filter::nearest, s.mip_filter = MipFilter::linear; break;
    case -1: case 9987: s.min_filter = Filter::linear, s.mip_filter = MipFilter::linear; break;
    default:
      throw Error(where + ": minFilter " + std::to_string(min_filter) + " is not a glTF filter (9728, 9729, 9984 to 9987)");
  }
  return s;
}

namespace {

class Loader {
 public:
  Loader(const Path& path, const tinygltf::Model& model, const GltfOptions& options, GltfModel& out)
      : path_(path), m_(model), options_(options), out_(out) {}

  void run() {
    check_required_extensions();
    load_materials();
    walk_scene();
    if (out_.meshes.empty())
      fail(triangle_primitives_seen_ == 0 ? "no triangle primitive in the scene (points and lines are skipped)"
                                          : "no triangles left to draw in the scene (its nodes are singular or its "
                                            "primitives empty)");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw Error(path_.string() + ": " + what); }
  // Once each: a mesh placed by many nodes would otherwise repeat its warnings.
  void warn(const std::string& what) {
    std::string line = path_.string() + ": " + what;
    if (std::find(out_.warnings.begin(), out_.warnings.end(), line) == out_.warnings.end())
      out_.warnings.push_back(std::move(line));
  }

  void check_required_extensions() {
    check_required(m_.extensionsRequired, path_);
    // Optional extensions degrade gracefully by design, but what they would change is lost.
    for (const std::string& ext : m_.extensionsUsed)
      if (!kSupportedRequired.count(ext)) warn("extension " + in_quotes(ext) + why_unsupported(ext) + " is ignored");
  }

  // ---- materials and textures ----

  void load_materials() {
    for (std::size_t i = 0; i < m_.materials.size(); ++i) {
      const tinygltf::Material& src = m_.materials[i];
      const std::string where = named("material", i, src.name);
      GltfMaterial mat;
      mat.name = src.name;
      const tinygltf::PbrMetallicRoughness& pbr = src.pbrMetallicRoughness;
      if (pbr.baseColorFactor.size() != 4) fail(where + ": baseColorFactor needs 4 numbers");
      mat.base_color_factor =
          vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
      mat.metallic_factor = float(pbr.metallicFactor);
      mat.roughness_factor = float(pbr.roughnessFactor);
      if (!src.emissiveFactor.empty() && src.emissiveFactor.size() != 3) fail(where + ": emissiveFactor needs 3 numbers");
      if (src.emissiveFactor.size() == 3)
        mat.emissive_factor = vec3(src.emissiveFactor[0], src.emissiveFactor[1], src.emissiveFactor[2]);
      mat.alpha_mode = src.alphaMode;
      mat.alpha_cutoff = float(src.alphaCutoff);
      mat.double_sided = src.doubleSided;
      mat.normal_scale = float(src.normalTexture.scale);
      mat.occlusion_strength = float(src.occlusionTexture.strength);
      material_extensions(src.extensions, mat, where);
      check_factors(mat, where);
      const auto load = [&](const auto& info, ColorRole role, const char* name, std::optional<Texture>& out,
                            SamplerState& sampler, UvTransform& transform, std::string& source) {
        if (info.index < 0 || !options_.textures) return;
        const std::string what = std::string("the ") + name + " of " + where;
        out = texture(info.index, info.texCoord, role, what, source);
        sampler = sampler_of(info.index, what);
        transform = texture_transform(info.extensions, what);
      };
      load(pbr.baseColorTexture, ColorRole::color, "baseColorTexture", mat.base_color_texture, mat.base_color_sampler,
           mat.base_color_transform, mat.base_color_source);
      load(src.normalTexture, ColorRole::data, "normalTexture", mat.normal_texture, mat.normal_sampler,
           mat.normal_transform, mat.normal_source);
      load(pbr.metallicRoughnessTexture, ColorRole::data, "metallicRoughnessTexture", mat.metallic_roughness_texture,
           mat.metallic_roughness_sampler, mat.metallic_roughness_transform, mat.metallic_roughness_source);
      load(src.occlusionTexture, ColorRole::data, "occlusionTexture", mat.occlusion_texture, mat.occlusion_sampler,
           mat.occlusion_transform, mat.occlusion_source);
      load(src.emissiveTexture, ColorRole::color, "emissiveTexture", mat.emissive_texture, mat.emissive_sampler,
           mat.emissive_transform, mat.emissive_source);
      out_.materials.push_back(std::move(mat));
    }
  }

  // KHR_materials_unlit (an object, its presence the whole meaning) and
  // KHR_materials_emissive_strength ({"emissiveStrength": a number ≥ 0, default 1}).
  void material_extensions(const tinygltf::ExtensionMap& extensions, GltfMaterial& m, const std::string& where) const {
    if (const auto it = extensions.find("KHR_materials_unlit"); it != extensions.end()) {
      if (!it->second.IsObject()) fail(where + ": its KHR_materials_unlit is not an object");
      m.unlit = true;
    }
    if (const auto it = extensions.find("KHR_materials_emissive_strength"); it != extensions.end()) {
      const tinygltf::Value& e = it->second;
      if (!e.IsObject()) fail(where + ": its KHR_materials_emissive_strength is not an object");
      if (e.Has("emissiveStrength")) {
        const tinygltf::Value& v = e.Get("emissiveStrength");
        if (!v.IsNumber()) fail(where + ": KHR_materials_emissive_strength.emissiveStrength is not a number");
        m.emissive_strength = float(v.GetNumberAsDouble());
      }
    }
  }

  // glTF's ranges ("Materials"): a factor outside them, or NaN, names the material and the value.
  void check_factors(const GltfMaterial& m, const std::string& where) const {
    const auto unit = [&](const char* name, float x) {
      if (!(x >= 0 && x <= 1)) fail(where + ": " + name + " " + number(x) + " is outside glTF's range [0, 1]");
    };
    for (int c = 0; c < 4; ++c) unit("baseColorFactor", m.base_color_factor[c]);
    unit("metallicFactor", m.metallic_factor);
    unit("roughnessFactor", m.roughness_factor);
    unit("occlusionTexture.strength", m.occlusion_strength);
    for (int c = 0; c < 3; ++c)
      if (!(m.emissive_factor[c] >= 0 && std::isfinite(m.emissive_factor[c])))
        fail(where + ": emissiveFactor " + number(m.emissive_factor[c]) + " must be finite and at least 0");
    if (!(m.emissive_strength >= 0 && std::isfinite(m.emissive_strength)))
      fail(where + ": KHR_materials_emissive_strength.emissiveStrength " + number(m.emissive_strength) +
           " must be finite and at least 0");
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(m.emissive_factor[c] * m.emissive_strength))
        fail(where + ": emissiveFactor " + number(m.emissive_factor[c]) + " times emissiveStrength " +
             number(m.emissive_strength) + " is not a finite float");
    if (!std::isfinite(m.normal_scale)) fail(where + ": normalTexture.scale " + number(m.normal_scale) + " is not finite");
    if (!(m.alpha_cutoff >= 0) || !std::isfinite(m.alpha_cutoff))
      fail(where + ": alphaCutoff " + number(m.alpha_cutoff) + " must be finite and at least 0");
    if (m.alpha_mode != "OPAQUE" && m.alpha_mode != "MASK" && m.alpha_mode != "BLEND")
      fail(where + ": alphaMode " + in_quotes(m.alpha_mode) + " is not OPAQUE, MASK or BLEND");
  }

  static std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return buf;
  }

  // A textureInfo's KHR_texture_transform: offset [2], rotation, scale [2], each optional with the
  // extension's defaults, each finite; its texCoord warns as a textureInfo's own does.
  UvTransform texture_transform(const tinygltf::ExtensionMap& extensions, const std::string& what) {
    const auto it = extensions.find("KHR_texture_transform");
    if (it == extensions.end()) return {};
    const tinygltf::Value& t = it->second;
    const std::string where = "the KHR_texture_transform of " + what;
    if (!t.IsObject()) fail(where + " is not an object");
    const auto number = [&](const tinygltf::Value& v, const std::string& name) {
      if (!v.IsNumber()) fail(where + ": " + name + " is not a number");
      const double x = v.GetNumberAsDouble();
      if (!std::isfinite(x) || std::abs(x) > 1e9) fail(where + ": " + name + " " + Loader::number(x) + " is not a finite number within ±1e9");
      return float(x);
    };
    const auto pair = [&](const char* name, vec2 fallback) {
      if (!t.Has(name)) return fallback;
      const tinygltf::Value& v = t.Get(name);
      if (!v.IsArray() || v.ArrayLen() != 2) fail(where + ": " + name + " needs 2 numbers");
      return vec2(number(v.Get(0), std::string(name) + "[0]"), number(v.Get(1), std::string(name) + "[1]"));
    };
    const vec2 offset = pair("offset", vec2(0.0f)), scale = pair("scale", vec2(1.0f));
    const float rotation = t.Has("rotation") ? number(t.Get("rotation"), "rotation") : 0.0f;
    if (t.Has("texCoord")) {
      const tinygltf::Value& c = t.Get("texCoord");
      if (!c.IsNumber() || c.GetNumberAsDouble() != 0)
        warn(where + " reads TEXCOORD_" + (c.IsNumber() ? num(std::size_t(std::max(0.0, c.GetNumberAsDouble()))) : "?") +
             "; Glass loads only TEXCOORD_0 and uses that");
    }
    return gltf_uv_transform(offset, rotation, scale);
  }

  SamplerState sampler_of(int texture_index, const std::string& what) const {
    const tinygltf::Texture& t = m_.textures[std::size_t(texture_index)];
    if (t.sampler < 0) return gltf_sampler(TINYGLTF_TEXTURE_WRAP_REPEAT, TINYGLTF_TEXTURE_WRAP_REPEAT, -1, -1, what);
    if (std::size_t(t.sampler) >= m_.samplers.size())
      fail(what + ": texture " + num(texture_index) + " names sampler " + num(t.sampler) + " of " + num(m_.samplers.size()));
    const tinygltf::Sampler& s = m_.samplers[std::size_t(t.sampler)];
    try {
      return gltf_sampler(s.wrapS, s.wrapT, s.magFilter, s.minFilter, "sampler " + num(t.sampler) + " (" + what + ")");
    } catch (const Error& e) {
      fail(e.what());
    }
  }

  Texture texture(int index, int tex_coord, ColorRole role, const std::string& what, std::string& source) {
    if (index < 0 || std::size_t(index) >= m_.textures.size())
      fail(what + " names texture " + num(index) + " of " + num(m_.textures.size()));
    if (tex_coord != 0)
      warn(what + " reads TEXCOORD_" + num(tex_coord) + "; Glass loads only TEXCOORD_0 and uses that");
    const tinygltf::Texture& t = m_.textures[std::size_t(index)];
    if (t.source < 0 || std::size_t(t.source) >= m_.images.size()) {
      std::string ext;
      for (const auto& [name, value] : t.extensions) ext += (ext.empty() ? " (its extensions: " : ", ") + name;
      fail(what + ": texture " + num(index) + " has no image source Glass can read" + (ext.empty() ? "" : ext + ")"));
    }
    const auto key = std::make_pair(t.source, role);
    if (const auto it = cache_.find(key); it != cache_.end()) {
      source = it->second.second;
      return it->second.first;
    }
    Texture loaded = load_image_source(t.source, role, what, source);
    cache_.emplace(key, std::make_pair(loaded, source));
    return loaded;
  }

  Texture load_image_source(int image_index, ColorRole role, const std::string& what, std::string& source) {
    const tinygltf::Image& img = m_.images[std::size_t(image_index)];
    const std::string image_where = "image " + num(image_index);
    if (!img.uri.empty()) {  // an external file
      if (img.uri.find("://") != std::string::npos)
        fail(what + ": " + image_where + " has a remote uri " + in_quotes(img.uri) + " (only files are read)");
      const Path file = path_.parent_path() / Path(uri_decode(img.uri));
      source = file.string();
      try {
        return load_gltf_texture(file, role);
      } catch (const Error& e) {
        fail("cannot load texture " + in_quotes(file.string()) + " (" + image_where + ", " + what + "): " + e.what());
      }
    }
    // Embedded: a data URI (bytes kept by keep_encoded_bytes) or a bufferView.
    std::vector<unsigned char> bytes = img.image;
    if (img.bufferView >= 0) {
      source = image_where + " (bufferView " + num(img.bufferView) + ")";
      const auto [data, size] = buffer_view_bytes(img.bufferView, image_where);
      bytes.assign(data, data + size);
    } else {
      source = image_where + " (data URI)";
    }
    const char* ext = nullptr;
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0) ext = ".png";
    if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) ext = ".jpg";
    if (!ext)
      fail("cannot load texture " + source + " (" + what + "): not a PNG or JPEG image (mimeType " + in_quotes(img.mimeType) +
           ", " + num(bytes.size()) + " bytes)");
    // load_image reads files; the bytes go through a temporary file, unique to this process
    // and call, removed again whatever happens.
    static std::atomic<unsigned> counter{0};
    const Path tmp = std::filesystem::temp_directory_path() /
                     ("glass_gltf_" + std::to_string(detail::process_id()) + "_" + std::to_string(counter++) + ext);
    struct Remove {
      const Path& p;
      ~Remove() {
        std::error_code ec;
        std::filesystem::remove(p, ec);
      }
    } remove{tmp};
    {
      std::ofstream f(tmp, std::ios::binary);
      f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
      if (!f) fail("cannot write the temporary file " + in_quotes(tmp.string()) + " for texture " + source);
    }
    try {
      return load_gltf_texture(tmp, role);
    } catch (const Error& e) {
      fail("cannot load texture " + source + " (" + what + "): " + e.what());
    }
  }

  // ---- buffers and accessors ----

  std::pair<const unsigned char*, std::size_t> buffer_view_bytes(int index, const std::string& user) const {
    if (index < 0 || std::size_t(index) >= m_.bufferViews.size())
      fail(user + " names bufferView " + num(index) + " of " + num(m_.bufferViews.size()));
    const tinygltf::BufferView& bv = m_.bufferViews[std::size_t(index)];
    const std::string where = "bufferView " + num(index);
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= m_.buffers.size())
      fail(where + " names buffer " + num(bv.buffer) + " of " + num(m_.buffers.size()));
    const std::size_t size = m_.buffers[std::size_t(bv.buffer)].data.size();
    if (bv.byteOffset > size || bv.byteLength > size - bv.byteOffset)
      fail(where + " (bytes " + num(bv.byteOffset) + " + " + num(bv.byteLength) + ") is out of bounds of buffer " +
           num(bv.buffer) + " (" + num(size) + " bytes)" +
           (bv.extensions.count("EXT_meshopt_compression") ? "; it is EXT_meshopt_compression-compressed" : ""));
    return {m_.buffers[std::size_t(bv.buffer)].data.data() + bv.byteOffset, bv.byteLength};
  }

  View view(int index, const std::string& user, std::initializer_list<int> types) const {
    if (index < 0 || std::size_t(index) >= m_.accessors.size())
      fail(user + " names accessor " + num(index) + " of " + num(m_.accessors.size()));
    const tinygltf::Accessor& a = m_.accessors[std::size_t(index)];
    const std::string where = user + " (accessor " + num(index) + ")";
    if (a.sparse.isSparse) fail(where + " is sparse; Glass does not read sparse accessors");
    if (std::find(types.begin(), types.end(), a.type) == types.end())
      fail(where + " has type " + type_name(a.type) + ", not " + type_name(*types.begin()));
    View v;
    v.count = a.count;
    v.components = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
    v.component_type = a.componentType;
    v.component_size = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
    v.normalized = a.normalized;
    if (v.component_size <= 0 || v.components <= 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_INT ||
        a.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE)
      fail(where + " has component type " + num(a.componentType) + ", which glTF does not allow");
    if (a.bufferView < 0) {  // all zeros (glTF 3.6.2.3); nothing in the file bounds the count, so Glass does
      if (a.count > kMaxGltfZeroAccessorCount)
        fail(where + " has no bufferView and " + num(a.count) + " elements (all zeros); Glass reads at most " +
             num(kMaxGltfZeroAccessorCount) + " such elements");
      return v;
    }
    const auto [data, length] = buffer_view_bytes(a.bufferView, where);
    const std::size_t element = std::size_t(v.components) * std::size_t(v.component_size);
    const std::size_t byte_stride = m_.bufferViews[std::size_t(a.bufferView)].byteStride;
    v.stride = byte_stride ? byte_stride : element;
    if (v.stride < element)
      fail(where + ": byteStride " + num(v.stride) + " is less than an element's " + num(element) + " bytes");
    // a.byteOffset + (count − 1) · stride + element <= length, checked without overflow.
    if (a.count > 0 && (a.byteOffset > length || length - a.byteOffset < element ||
                        (a.count - 1) > (length - a.byteOffset - element) / v.stride))
      fail(where + ": " + num(a.count) + " elements of " + num(element) + " bytes (stride " + num(v.stride) +
           ") from byte " + num(a.byteOffset) + " are out of bounds of bufferView " + num(a.bufferView) + " (" +
           num(length) + " bytes)");
    v.data = data + a.byteOffset;
    return v;
  }

  // ---- the scene ----

  void walk_scene() {
    if (m_.defaultScene >= 0 && std::size_t(m_.defaultScene) >= m_.scenes.size())
      fail("scene " + num(m_.defaultScene) + " does not exist (" + num(m_.scenes.size()) + " scenes)");
    std::vector<int> roots;
    if (!m_.scenes.empty()) {
      roots = m_.scenes[std::size_t(std::max(m_.defaultScene, 0))].nodes;
    } else if (!m_.nodes.empty()) {
      std::vector<bool> is_child(m_.nodes.size(), false);
      for (const tinygltf::Node& n : m_.nodes)
        for (int c : n.children)
          if (c >= 0 && std::size_t(c) < m_.nodes.size()) is_child[std::size_t(c)] = true;
      for (std::size_t i = 0; i < m_.nodes.size(); ++i)
        if (!is_child[i]) roots.push_back(int(i));
    } else {
      for (std::size_t i = 0; i < m_.meshes.size(); ++i) add_mesh(int(i), -1, dmat4(1.0));
      return;
    }
    on_path_.assign(m_.nodes.size(), false);
    for (int r : roots) visit(r, dmat4(1.0), "the scene");
  }

  static dmat4 local_matrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());  // column-major in both
    dmat4 m(1.0);
    if (n.translation.size() == 3) m = glm::translate(m, dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4)  // glTF stores (x, y, z, w); glm::dquat takes (w, x, y, z)
      m *= glm::mat4_cast(glm::normalize(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2])));
    if (n.scale.size() == 3) m = glm::scale(m, dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
  }

  void visit(int index, const dmat4& parent, const std::string& from) {
    if (index < 0 || std::size_t(index) >= m_.nodes.size())
      fail(from + " names node " + num(index) + " of " + num(m_.nodes.size()));
    if (on_path_[std::size_t(index)]) fail("node " + num(index) + " is its own ancestor (the node graph has a cycle)");
    on_path_[std::size_t(index)] = true;
    const tinygltf::Node& n = m_.nodes[std::size_t(index)];
    const dmat4 world = parent * local_matrix(n);
    if (n.camera >= 0) add_camera(n.camera, index, world);
    if (n.mesh >= 0) {
      if (n.skin >= 0) warn("node " + num(index) + " is skinned; Glass draws its mesh in the bind pose");
      add_mesh(n.mesh, index, world);
    }
    for (int c : n.children) visit(c, world, "node " + num(index));
    on_path_[std::size_t(index)] = false;
  }

  // glTF "Cameras": the camera looks down its node's −Z, +Y up; its numbers within the spec's ranges.
  void add_camera(int camera, int node, const dmat4& world) {
    if (std::size_t(camera) >= m_.cameras.size())
      fail("node " + num(node) + " names camera " + num(camera) + " of " + num(m_.cameras.size()));
    const tinygltf::Camera& c = m_.cameras[std::size_t(camera)];
    const std::string where = named("camera", camera, c.name);
    GltfCamera out;
    out.name = c.name, out.index = camera, out.node = node;
    const auto finite = [&](const char* name, double x) {
      if (!std::isfinite(x)) fail(where + ": " + name + " " + number(x) + " is not finite");
      return float(x);
    };
    if (c.type == "perspective") {
      const tinygltf::PerspectiveCamera& p = c.perspective;
      out.yfov = finite("yfov", p.yfov);
      out.znear = finite("znear", p.znear);
      if (!(out.yfov > 0 && out.yfov < 3.14159265f))
        fail(where + ": yfov " + number(p.yfov) + " must be more than 0 and less than pi (radians)");
      if (!(out.znear > 0)) fail(where + ": znear " + number(p.znear) + " must be more than 0");
      if (p.aspectRatio != 0) {  // tinygltf's 0: not given
        out.aspect_ratio = finite("aspectRatio", p.aspectRatio);
        if (!(*out.aspect_ratio > 0)) fail(where + ": aspectRatio " + number(p.aspectRatio) + " must be more than 0");
      }
      if (p.zfar != 0) {  // tinygltf's 0: not given, an infinite projection
        out.zfar = finite("zfar", p.zfar);
        if (!(*out.zfar > out.znear))
          fail(where + ": zfar " + number(p.zfar) + " must be more than znear " + number(p.znear));
      }
    } else if (c.type == "orthographic") {
      const tinygltf::OrthographicCamera& o = c.orthographic;
      out.orthographic = true;
      out.xmag = finite("xmag", o.xmag), out.ymag = finite("ymag", o.ymag);
      out.znear = finite("znear", o.znear);
      out.zfar = finite("zfar", o.zfar);
      if (out.xmag == 0 || out.ymag == 0) fail(where + ": xmag and ymag must not be 0");
      if (!(out.znear >= 0)) fail(where + ": znear " + number(o.znear) + " must be at least 0");
      if (!(*out.zfar > out.znear))
        fail(where + ": zfar " + number(o.zfar) + " must be more than znear " + number(o.znear));
    } else {
      fail(where + ": type " + in_quotes(c.type) + " is not perspective or orthographic");
    }
    const dvec3 eye(world * glm::dvec4(0, 0, 0, 1));
    const dvec3 forward(world * glm::dvec4(0, 0, -1, 0)), up(world * glm::dvec4(0, 1, 0, 0));
    const double fl = glm::length(forward), ul = glm::length(up);
    if (!(fl > 0 && ul > 0 && std::isfinite(fl) && std::isfinite(ul)) || !std::isfinite(glm::dot(eye, eye)))
      fail(where + ": node " + num(node) + "'s transform leaves it no direction to look in");
    out.eye = vec3(eye), out.forward = vec3(forward / fl), out.up = vec3(up / ul);
    out_.cameras.push_back(std::move(out));
  }

  void add_mesh(int mesh_index, int node, const dmat4& world) {
    if (mesh_index < 0 || std::size_t(mesh_index) >= m_.meshes.size())
      fail("node " + num(node) + " names mesh " + num(mesh_index) + " of " + num(m_.meshes.size()));
    const tinygltf::Mesh& mesh = m_.meshes[std::size_t(mesh_index)];
    const double det = glm::determinant(dmat3(world));
    if (!(std::abs(det) > 0) || !std::isfinite(det)) {
      warn("node " + num(node) + " has a singular transform (determinant " + std::to_string(det) +
           "); its mesh is skipped");
      return;
    }
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string where = "primitive " + num(p) + " of mesh " + num(mesh_index) +
                                (mesh.name.empty() ? std::string() : " " + in_quotes(mesh.name));
      std::optional<GltfMesh> part = primitive(mesh.primitives[p], where);
      if (!part) continue;
      part->name = mesh.name;
      part->mesh_index = mesh_index;
      part->primitive_index = int(p);
      part->node = node;
      bake(*part, world, det);
      out_.meshes.push_back(std::move(*part));
    }
  }

  // ---- one primitive, in its mesh's own space ----

  std::vector<std::uint32_t> triangle_indices(const tinygltf::Primitive& prim, std::size_t vertex_count,
                                              const std::string& where) const {
    std::vector<std::uint32_t> list;  // the primitive's index list, as stored
    if (prim.indices >= 0) {
      const View v = view(prim.indices, "the indices of " + where, {TINYGLTF_TYPE_SCALAR});
      if (v.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
          v.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
          v.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail("the indices of " + where + " have component type " + num(v.component_type) +
             " (u8, u16 or u32 expected)");
      if (v.normalized) fail("the indices of " + where + " are normalized, which glTF does not allow");
      list.resize(v.count);
      for (std::size_t i = 0; i < v.count; ++i) {
        const double x = v.get(i, 0);
        if (!(x < double(vertex_count)))
          fail(where + ": index " + std::to_string(std::uint64_t(x)) + " (element " + num(i) + ") is out of range (" +
               num(vertex_count) + " vertices)");
        list[i] = std::uint32_t(x);
      }
    } else {
      if (vertex_count > std::numeric_limits<std::uint32_t>::max()) fail(where + ": too many vertices");
      list.resize(vertex_count);
      for (std::size_t i = 0; i < vertex_count; ++i) list[i] = std::uint32_t(i);
    }
    // glTF's topologies (Meshes, "primitive.mode"): strips p_i = {v_i, v_(i+1+i%2), v_(i+2−i%2)},
    // fans p_i = {v_(i+1), v_(i+2), v_0}; both keep every triangle's winding.
    std::vector<std::uint32_t> tris;
    const std::size_t n = list.size();
    if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
      if (n % 3 != 0) fail(where + ": " + num(n) + " indices, not a multiple of 3, for TRIANGLES");
      tris = std::move(list);
    } else if (prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t i = 0; i + 2 < n; ++i)
        tris.insert(tris.end(), {list[i], list[i + 1 + i % 2], list[i + 2 - i % 2]});
    } else {  // TRIANGLE_FAN
      for (std::size_t i = 0; i + 2 < n; ++i) tris.insert(tris.end(), {list[i + 1], list[i + 2], list[0]});
    }
    return tris;
  }

  std::optional<GltfMesh> primitive(const tinygltf::Primitive& prim, const std::string& where) {
    const int mode = prim.mode;
    if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
        mode == TINYGLTF_MODE_LINE_STRIP) {
      warn(where + " draws " + (mode == TINYGLTF_MODE_POINTS ? "points" : "lines") + "; skipped");
      return std::nullopt;
    }
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
      fail(where + " has mode " + num(mode) + ", not a glTF primitive mode");
    ++triangle_primitives_seen_;
    if (!prim.targets.empty()) warn(where + " has morph targets; Glass draws the base shape");
    if (prim.material >= 0 && std::size_t(prim.material) >= out_.materials.size())
      fail(where + " names material " + num(prim.material) + " of " + num(out_.materials.size()));

    const auto attribute = [&](const char* name) {
      const auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    const int position_id = attribute("POSITION");
    if (position_id < 0) fail(where + " has no POSITION attribute");
    const View positions = view(position_id, "the POSITION of " + where, {TINYGLTF_TYPE_VEC3});
    if (!positions.data && prim.extensions.count("KHR_draco_mesh_compression"))
      fail(where +
           " is Draco-compressed (KHR_draco_mesh_compression) without an uncompressed fallback; "
           "Glass reads only uncompressed geometry");
    const std::size_t n = positions.count;
    const auto same_count = [&](const View& v, const char* name) {
      if (v.count != n) fail(where + ": " + name + " has " + num(v.count) + " elements but POSITION has " + num(n));
      return v;
    };
    const int normal_id = attribute("NORMAL"), tangent_id = attribute("TANGENT"), uv_id = attribute("TEXCOORD_0");
    std::optional<View> normals, tangents, uvs;
    if (normal_id >= 0) normals = same_count(view(normal_id, "the NORMAL of " + where, {TINYGLTF_TYPE_VEC3}), "NORMAL");
    if (tangent_id >= 0)
      tangents = same_count(view(tangent_id, "the TANGENT of " + where, {TINYGLTF_TYPE_VEC4}), "TANGENT");
    if (uv_id >= 0) uvs = same_count(view(uv_id, "the TEXCOORD_0 of " + where, {TINYGLTF_TYPE_VEC2}), "TEXCOORD_0");
    std::optional<View> colors;
    if (const int color_id = attribute("COLOR_0"); color_id >= 0) {
      const std::string what = "the COLOR_0 of " + where;
      colors = same_count(view(color_id, what, {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}), "COLOR_0");
      // glTF ("Meshes"): float, or normalized unsigned byte or short.
      const int c = colors->component_type;
      if (!(c == TINYGLTF_COMPONENT_TYPE_FLOAT ||
            (colors->normalized &&
             (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))))
        fail(what + " (accessor " + num(color_id) + ") has component type " + num(c) +
             (colors->normalized ? " normalized" : "") +
             "; glTF allows float (5126) or normalized unsigned byte (5121) or short (5123)");
    }
    for (const auto& [name, id] : prim.attributes)
      if (name.rfind("COLOR_", 0) == 0 && name != "COLOR_0")
        warn(where + " has " + name + "; Glass reads only COLOR_0");

    GltfMesh part;
    part.material = prim.material;
    part.has_normals = normals.has_value();
    part.has_uvs = uvs.has_value();
    part.has_tangents = tangents.has_value() && normals.has_value();
    part.has_colors = colors.has_value();
    if (tangents && !normals) warn(where + " has TANGENT but no NORMAL; glTF says to ignore the tangents");

    std::vector<MeshVertex> vertices(n, MeshVertex{vec3(0), vec3(0), vec2(0), vec4(0)});
    std::size_t bad_normals = 0, bad_tangents = 0;
    for (std::size_t i = 0; i < n; ++i) {
      MeshVertex& v = vertices[i];
      const dvec3 p(positions.get(i, 0), positions.get(i, 1), positions.get(i, 2));
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        fail(where + ": POSITION " + num(i) + " is not finite (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
             ", " + std::to_string(p.z) + ")");
      v.position = vec3(p);
      if (uvs) {
        const double u = uvs->get(i, 0), w = uvs->get(i, 1);
        if (!std::isfinite(u) || !std::isfinite(w))  // a NaN uv would reach the sampler
          fail(where + ": TEXCOORD_0 " + num(i) + " is not finite (" + std::to_string(u) + ", " + std::to_string(w) +
               ")");
        v.uv = vec2(float(u), float(1.0 - w));  // v_glass = 1 − v_gltf
      }
      if (colors) {  // linear RGB(A), as glTF defines COLOR_0; alpha 1 for VEC3
        vec4 c(1.0f);
        for (int k = 0; k < colors->components; ++k) {
          const double x = colors->get(i, k);
          if (!std::isfinite(x) || x < 0)
            fail(where + ": COLOR_0 " + num(i) + " has component " + num(k) + " " + number(x) +
                 " (a colour is finite and at least 0)");
          c[k] = float(x);
        }
        v.color = c;
      }
      if (normals) {
        const dvec3 nn(normals->get(i, 0), normals->get(i, 1), normals->get(i, 2));
        const double len = glm::length(nn);
        if (len > 0 && std::isfinite(len)) {
          v.normal = vec3(nn / len);
        } else {
          v.normal = vec3(0, 0, 1);
          ++bad_normals;
        }
      }
      if (part.has_tangents) {
        const dvec3 t(tangents->get(i, 0), tangents->get(i, 1), tangents->get(i, 2));
        const double len = glm::length(t), w = tangents->get(i, 3);
        if (len > 0 && std::isfinite(len) && std::isfinite(w))
          v.tangent = vec4(vec3(t / len), w < 0 ? -1.0f : 1.0f);  // glTF's w, kept (see gltf.hpp)
        else
          ++bad_tangents;
      }
    }
    if (bad_normals) warn(where + ": " + num(bad_normals) + " zero-length or non-finite normals set to (0, 0, 1)");
    if (bad_tangents) {
      warn(where + ": " + num(bad_tangents) + " zero-length or non-finite tangents; its TANGENTs are not used");
      part.has_tangents = false;
      for (MeshVertex& v : vertices) v.tangent = vec4(0);
    }

    std::vector<std::uint32_t> tris = triangle_indices(prim, n, where);
    if (tris.empty()) {
      warn(where + " has no triangles; skipped");
      return std::nullopt;
    }
    if (normals) {
      part.mesh.vertices = std::move(vertices);
      part.mesh.indices = std::move(tris);
    } else {
      // Flat normals (glTF: "client implementations MUST calculate flat normals"): every
      // triangle its own three vertices, with its face normal.
      part.mesh.vertices.reserve(tris.size());
      part.mesh.indices.reserve(tris.size());
      for (std::size_t t = 0; t < tris.size(); t += 3) {
        const vec3 a = vertices[tris[t]].position, b = vertices[tris[t + 1]].position,
                   c = vertices[tris[t + 2]].position;
        const dvec3 cr = glm::cross(dvec3(b) - dvec3(a), dvec3(c) - dvec3(a));
        const double len = glm::length(cr);
        const vec3 face = len > 0 && std::isfinite(len) ? vec3(cr / len) : vec3(0, 0, 1);
        for (int k = 0; k < 3; ++k) {
          MeshVertex v = vertices[tris[t + std::size_t(k)]];
          v.normal = face;
          part.mesh.indices.push_back(std::uint32_t(part.mesh.vertices.size()));
          part.mesh.vertices.push_back(v);
        }
      }
    }

    const bool normal_mapped = part.material >= 0 && out_.materials[std::size_t(part.material)].normal_texture;
    const bool generate =
        !part.has_tangents && (options_.tangents == GltfTangents::always ||
                               (options_.tangents == GltfTangents::if_normal_mapped && normal_mapped));
    if (generate) {
      if (normal_mapped && !part.has_uvs)
        warn(where + " is normal-mapped but has no TEXCOORD_0; its tangents are built from zero uvs");
      try {
        generate_tangents(part.mesh, TangentMethod::mikktspace);
      } catch (const Error& e) {
        fail(where + ": generating MikkTSpace tangents: " + e.what());
      }
      part.tangents_generated = true;
    }
    return part;
  }

  // World space: positions by W, normals by W's inverse transpose, tangents by W (w negated
  // and the winding reversed when W mirrors; see gltf.hpp).
  static void bake(GltfMesh& part, const dmat4& world, double det) {
    const dmat3 m(world);
    const dmat3 normal_matrix = glm::transpose(glm::inverse(m));
    const bool has_frames = part.has_tangents || part.tangents_generated;
    part.mirrored = det < 0;
    for (MeshVertex& v : part.mesh.vertices) {
      v.position = vec3(world * glm::dvec4(dvec3(v.position), 1.0));
      const dvec3 nn = normal_matrix * dvec3(v.normal);
      const double nl = glm::length(nn);
      v.normal = nl > 0 && std::isfinite(nl) ? vec3(nn / nl) : vec3(0, 0, 1);
      if (has_frames) {
        const dvec3 t = m * dvec3(vec3(v.tangent));
        const double tl = glm::length(t);
        if (tl > 0 && std::isfinite(tl)) v.tangent = vec4(vec3(t / tl), part.mirrored ? -v.tangent.w : v.tangent.w);
      }
    }
    if (part.mirrored)
      for (std::size_t t = 0; t + 2 < part.mesh.indices.size(); t += 3)
        std::swap(part.mesh.indices[t + 1], part.mesh.indices[t + 2]);
  }

  const Path& path_;
  const tinygltf::Model& m_;
  const GltfOptions& options_;
  GltfModel& out_;
  std::map<std::pair<int, ColorRole>, std::pair<Texture, std::string>> cache_;  // (image, role) → texture, source
  std::vector<bool> on_path_;
  std::size_t triangle_primitives_seen_ = 0;
};

}  // namespace

GltfModel load_gltf(const std::filesystem::path& path, const GltfOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error("load_gltf: cannot open glTF file " + in_quotes(path.string()));
  // .glb files start with the magic "glTF" (Binary glTF header), whatever their name.
  bool binary = false;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("load_gltf: cannot open glTF file " + in_quotes(path.string()));
    char magic[4] = {};
    in.read(magic, 4);
    binary = in.gcount() == 4 && std::memcmp(magic, "glTF", 4) == 0;
  }
  check_required(extensions_required(path, binary), path);
  tinygltf::TinyGLTF reader;
  reader.SetImageLoader(&keep_encoded_bytes, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = binary ? reader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                         : reader.LoadASCIIFromFile(&model, &err, &warn, path.string());
  if (!ok)
    throw Error(path.string() +
                ": tinygltf cannot load it: " + (err.empty() ? std::string("(no message)") : trimmed(err)));
  GltfModel out;
  add_lines(out.warnings, warn, path);
  add_lines(out.warnings, err, path);  // on success, errors are only notes
  Loader(path, model, options, out).run();
  return out;
}

}  // namespace glass
