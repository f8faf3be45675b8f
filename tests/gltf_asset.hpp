// Small glTF 2.0 assets written by a test: primitives in glTF's own terms, built into JSON with
// a base64 data-URI buffer, a separate .bin, or a .glb. Shared by gltf_test and file_materials_test.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <math.hpp>

namespace gltf_asset {

namespace fs = std::filesystem;
using glass::vec2;
using glass::vec3;
using glass::vec4;

inline void write_bytes(const fs::path& p, const std::vector<unsigned char>& bytes) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}
inline void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

inline std::string base64(const std::vector<unsigned char>& in) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const unsigned v = unsigned(in[i]) << 16 | (i + 1 < in.size() ? unsigned(in[i + 1]) << 8 : 0u) |
                       (i + 2 < in.size() ? unsigned(in[i + 2]) : 0u);
    out.push_back(abc[v >> 18 & 63]);
    out.push_back(abc[v >> 12 & 63]);
    out.push_back(i + 1 < in.size() ? abc[v >> 6 & 63] : '=');
    out.push_back(i + 2 < in.size() ? abc[v & 63] : '=');
  }
  return out;
}

// One triangle primitive's data, in glTF's own terms (uvs with (0, 0) at the image's top-left).
struct Prim {
  std::vector<vec3> positions, normals;
  std::vector<vec2> uvs;
  std::vector<vec4> tangents;
  std::vector<std::uint32_t> indices;
  int index_type = 5123;  // 5121 u8, 5123 u16, 5125 u32; 0 = not indexed
  int mode = 4;           // TRIANGLES
  int material = -1;
  bool uvs_u16 = false;  // TEXCOORD_0 as normalised unsigned shorts
  std::vector<vec4> colors;      // COLOR_0, if any
  int color_component = 5126;    // 5126 float; 5121, 5123 normalised u8, u16
  bool color_vec3 = false;       // VEC3 (the alpha dropped) instead of VEC4
  bool color_normalized = true;  // for u8 and u16 (false: not allowed by glTF)
};

// A whole asset: the primitives make mesh 0. Optional JSON arrays are written as given.
struct Asset {
  std::vector<Prim> prims;
  std::string nodes = R"([{"mesh":0}])";
  std::string scenes = R"([{"nodes":[0]}])";
  std::string materials, textures, images;
  std::string extra;                       // further top-level members, each followed by ','
  std::vector<unsigned char> image_bytes;  // if any: bufferView 0, for a bufferView image
};

struct Built {
  std::string json;  // with the buffer's uri left as the token @URI@ (or no uri for .glb)
  std::vector<unsigned char> bin;
};

inline Built build(const Asset& a, bool glb) {
  std::vector<unsigned char> bin;
  std::string views, accessors;
  const auto align = [&] {
    while (bin.size() % 4) bin.push_back(0);
  };
  const auto add_view = [&](const void* data, std::size_t size) {
    align();
    if (!views.empty()) views += ',';
    views +=
        R"({"buffer":0,"byteOffset":)" + std::to_string(bin.size()) + R"(,"byteLength":)" + std::to_string(size) + '}';
    const auto* p = static_cast<const unsigned char*>(data);
    bin.insert(bin.end(), p, p + size);
  };
  int view_count = 0, accessor_count = 0;
  if (!a.image_bytes.empty()) {
    add_view(a.image_bytes.data(), a.image_bytes.size());
    ++view_count;
  }
  const auto add_accessor = [&](const void* data, std::size_t size, std::size_t count, int component, const char* type,
                                bool normalized) {
    add_view(data, size);
    if (!accessors.empty()) accessors += ',';
    accessors += R"({"bufferView":)" + std::to_string(view_count++) + R"(,"componentType":)" +
                 std::to_string(component) + R"(,"count":)" + std::to_string(count) + R"(,"type":")" + type + '"' +
                 (normalized ? R"(,"normalized":true)" : "") + '}';
    return accessor_count++;
  };
  std::string prims;
  for (const Prim& p : a.prims) {
    std::string attributes = R"("POSITION":)" + std::to_string(add_accessor(p.positions.data(), p.positions.size() * 12,
                                                                            p.positions.size(), 5126, "VEC3", false));
    if (!p.normals.empty())
      attributes += R"(,"NORMAL":)" + std::to_string(add_accessor(p.normals.data(), p.normals.size() * 12,
                                                                  p.normals.size(), 5126, "VEC3", false));
    if (!p.tangents.empty())
      attributes += R"(,"TANGENT":)" + std::to_string(add_accessor(p.tangents.data(), p.tangents.size() * 16,
                                                                   p.tangents.size(), 5126, "VEC4", false));
    if (!p.uvs.empty()) {
      if (p.uvs_u16) {
        std::vector<std::uint16_t> q;
        for (vec2 uv : p.uvs)
          q.insert(q.end(), {std::uint16_t(std::lround(uv.x * 65535)), std::uint16_t(std::lround(uv.y * 65535))});
        attributes += R"(,"TEXCOORD_0":)" +
                      std::to_string(add_accessor(q.data(), q.size() * 2, p.uvs.size(), 5123, "VEC2", true));
      } else {
        attributes += R"(,"TEXCOORD_0":)" +
                      std::to_string(add_accessor(p.uvs.data(), p.uvs.size() * 8, p.uvs.size(), 5126, "VEC2", false));
      }
    }
    if (!p.colors.empty()) {
      const int n = p.color_vec3 ? 3 : 4;
      std::vector<unsigned char> bytes;
      for (vec4 c : p.colors)
        for (int k = 0; k < n; ++k) {
          if (p.color_component == 5126) {
            const float f = c[k];
            const auto* b = reinterpret_cast<const unsigned char*>(&f);
            bytes.insert(bytes.end(), b, b + 4);
          } else {
            const std::uint32_t q = std::uint32_t(std::lround(c[k] * (p.color_component == 5121 ? 255.0f : 65535.0f)));
            bytes.push_back((unsigned char)(q & 255));
            if (p.color_component == 5123) bytes.push_back((unsigned char)(q >> 8));
          }
        }
      attributes += R"(,"COLOR_0":)" + std::to_string(add_accessor(bytes.data(), bytes.size(), p.colors.size(),
                                                                   p.color_component, p.color_vec3 ? "VEC3" : "VEC4",
                                                                   p.color_component != 5126 && p.color_normalized));
    }
    std::string prim = R"({"attributes":{)" + attributes + "}";
    if (p.index_type != 0) {
      std::vector<unsigned char> idx;
      for (std::uint32_t i : p.indices) {
        const std::size_t size = p.index_type == 5121 ? 1 : p.index_type == 5123 ? 2 : 4;
        for (std::size_t k = 0; k < size; ++k) idx.push_back((unsigned char)(i >> (8 * k)));
      }
      prim += R"(,"indices":)" +
              std::to_string(add_accessor(idx.data(), idx.size(), p.indices.size(), p.index_type, "SCALAR", false));
    }
    prim += R"(,"mode":)" + std::to_string(p.mode);
    if (p.material >= 0) prim += R"(,"material":)" + std::to_string(p.material);
    prim += "}";
    if (!prims.empty()) prims += ',';
    prims += prim;
  }
  align();
  std::string json = R"({"asset":{"version":"2.0"},)" + a.extra;
  if (!a.scenes.empty()) json += R"("scene":0,"scenes":)" + a.scenes + ",";
  if (!a.nodes.empty()) json += R"("nodes":)" + a.nodes + ",";
  json += R"("meshes":[{"name":"m","primitives":[)" + prims + "]}],";
  if (!a.materials.empty()) json += R"("materials":)" + a.materials + ",";
  if (!a.textures.empty()) json += R"("textures":)" + a.textures + ",";
  if (!a.images.empty()) json += R"("images":)" + a.images + ",";
  json += R"("buffers":[{)" + std::string(glb ? "" : R"("uri":"@URI@",)") + R"("byteLength":)" +
          std::to_string(bin.size()) + R"(}],"bufferViews":[)" + views + R"(],"accessors":[)" + accessors + "]}";
  return {json, bin};
}

inline std::string replaced(std::string s, const std::string& token, const std::string& by) {
  const std::size_t at = s.find(token);
  if (at != std::string::npos) s.replace(at, token.size(), by);
  return s;
}

// name.gltf with the buffer as a base64 data URI.
inline fs::path write_gltf(const fs::path& dir, const std::string& name, const Asset& a) {
  const Built b = build(a, false);
  const fs::path p = dir / (name + ".gltf");
  write_text(p, replaced(b.json, "@URI@", "data:application/octet-stream;base64," + base64(b.bin)));
  return p;
}

// name.gltf beside name.bin.
inline fs::path write_gltf_bin(const fs::path& dir, const std::string& name, const Asset& a) {
  const Built b = build(a, false);
  const fs::path p = dir / (name + ".gltf");
  write_bytes(dir / (name + ".bin"), b.bin);
  write_text(p, replaced(b.json, "@URI@", name + ".bin"));
  return p;
}

// name.glb: the 12-byte header, a JSON chunk (space-padded) and a BIN chunk (zero-padded).
inline fs::path write_glb(const fs::path& dir, const std::string& name, Built b) {
  while (b.json.size() % 4) b.json.push_back(' ');
  std::vector<unsigned char> out;
  const auto u32 = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back((unsigned char)(v >> (8 * k)));
  };
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  u32(2);
  u32(std::uint32_t(12 + 8 + b.json.size() + 8 + b.bin.size()));
  u32(std::uint32_t(b.json.size()));
  u32(0x4E4F534A);  // "JSON"
  out.insert(out.end(), b.json.begin(), b.json.end());
  u32(std::uint32_t(b.bin.size()));
  u32(0x004E4942);  // "BIN\0"
  out.insert(out.end(), b.bin.begin(), b.bin.end());
  const fs::path p = dir / (name + ".glb");
  write_bytes(p, out);
  return p;
}
inline fs::path write_glb(const fs::path& dir, const std::string& name, const Asset& a) {
  return write_glb(dir, name, build(a, true));
}

}  // namespace gltf_asset
