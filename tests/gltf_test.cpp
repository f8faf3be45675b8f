// rasterizer/geometry/gltf: glTF 2.0 loading through tinygltf. Every asset is small and written
// by the test itself (JSON with base64 data-URI buffers, a separate .bin, or a .glb; PNG
// textures through glass::save_image) into test_output/gltf/, under names no other test uses.
#include <cmath>
#include <cstring>
#include <fstream>
#include <geometry/gltf.hpp>
#include <geometry/tangents.hpp>
#include <limits>
#include <string>
#include <vector>

#include "gltf_asset.hpp"
#include "test_util.hpp"

namespace {

namespace fs = std::filesystem;
using glass::GltfModel;
using glass::Mesh;
using glass::vec2;
using glass::vec3;
using glass::vec4;

fs::path dir() {
  const fs::path d = glass::testing::output_dir() / "gltf";
  fs::create_directories(d);
  return d;
}

std::vector<unsigned char> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using gltf_asset::Asset;
using gltf_asset::Prim;
using gltf_asset::write_bytes;
using gltf_asset::base64;
using gltf_asset::build;
using gltf_asset::replaced;
using gltf_asset::write_text;
fs::path write_gltf(const std::string& name, const Asset& a) { return gltf_asset::write_gltf(dir(), name, a); }
fs::path write_gltf_bin(const std::string& name, const Asset& a) { return gltf_asset::write_gltf_bin(dir(), name, a); }
fs::path write_glb(const std::string& name, const Asset& a) { return gltf_asset::write_glb(dir(), name, a); }

std::string error_of(const fs::path& p) {
  try {
    glass::load_gltf(p);
  } catch (const glass::Error& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The unit quad in z = 0, counter-clockwise seen from +z, textured upright: the image's
// top-left (glTF uv (0, 0)) at the quad's top-left corner (0, 1, 0).
Prim quad() {
  Prim p;
  p.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  p.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  p.indices = {0, 1, 2, 0, 2, 3};
  return p;
}

vec3 face_normal(const Mesh& m, std::size_t t) {
  const vec3 a = m.vertices[m.indices[3 * t]].position, b = m.vertices[m.indices[3 * t + 1]].position,
             c = m.vertices[m.indices[3 * t + 2]].position;
  return glm::cross(b - a, c - a);
}

// The tangent frame glTF itself defines for a triangle (the spec, "Meshes" and "Normal
// Texture"), computed in glTF's uv space without any reference to Glass: T along +u, and the
// bitangent the +Y axis of the normal texture, "up" in the image, i.e. towards row 0, i.e.
// along −∂p/∂v_gltf. w = sign(dot(cross(N, T), B)) so that B = cross(N, T) · w.
vec4 gltf_reference_tangent(vec3 p0, vec3 p1, vec3 p2, vec2 t0, vec2 t1, vec2 t2, vec3 n) {
  const vec3 e1 = p1 - p0, e2 = p2 - p0;
  const vec2 d1 = t1 - t0, d2 = t2 - t0;
  const float det = d1.x * d2.y - d1.y * d2.x;
  const vec3 dp_du = (d2.y * e1 - d1.y * e2) / det;  // ∂p/∂u
  const vec3 dp_dv = (d1.x * e2 - d2.x * e1) / det;  // ∂p/∂v_gltf (v down the image)
  const vec3 up = -dp_dv;
  const vec3 t = glm::normalize(dp_du - n * glm::dot(n, dp_du));
  return vec4(t, glm::dot(glm::cross(n, t), up) < 0 ? -1.0f : 1.0f);
}

// Well-formed tangent frames: unit tangent orthogonal to a unit normal, w = ±1.
::testing::AssertionResult frames_well_formed(const Mesh& m, float tol = 1e-5f) {
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const glass::MeshVertex& v = m.vertices[i];
    if (std::abs(glm::length(v.normal) - 1.0f) > tol)
      return ::testing::AssertionFailure() << "vertex " << i << " |N| " << glm::length(v.normal);
    if (std::abs(glm::length(vec3(v.tangent)) - 1.0f) > tol)
      return ::testing::AssertionFailure() << "vertex " << i << " |T| " << glm::length(vec3(v.tangent));
    if (std::abs(glm::dot(vec3(v.tangent), v.normal)) > tol)
      return ::testing::AssertionFailure() << "vertex " << i << " T·N " << glm::dot(vec3(v.tangent), v.normal);
    if (v.tangent.w != 1.0f && v.tangent.w != -1.0f)
      return ::testing::AssertionFailure() << "vertex " << i << " w " << v.tangent.w;
  }
  return ::testing::AssertionSuccess();
}

// A 2×2 picture: top row red, green; bottom row blue, 128/255 grey.
glass::Image picture() {
  glass::Image img(2, 2);
  img.at(0, 0) = vec4(1, 0, 0, 1);
  img.at(1, 0) = vec4(0, 1, 0, 1);
  img.at(0, 1) = vec4(0, 0, 1, 1);
  img.at(1, 1) = vec4(128.0f / 255.0f, 128.0f / 255.0f, 128.0f / 255.0f, 1);
  return img;
}

// ---- loading ----

TEST(Gltf, AQuadWithTangentsLoadsWithFlippedVAndItsFramesKept) {
  Asset a;
  a.prims = {quad()};
  a.prims[0].tangents = {{1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}};
  const GltfModel model = glass::load_gltf(write_gltf("quad_tangents", a));
  ASSERT_EQ(model.meshes.size(), 1u);
  const glass::GltfMesh& part = model.meshes[0];
  EXPECT_TRUE(part.has_normals && part.has_uvs && part.has_tangents);
  EXPECT_FALSE(part.tangents_generated);
  EXPECT_FALSE(part.mirrored);
  EXPECT_EQ(part.material, -1);
  EXPECT_EQ(part.name, "m");
  EXPECT_EQ(part.node, 0);
  ASSERT_EQ(part.mesh.vertices.size(), 4u);
  ASSERT_EQ(part.mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  for (std::size_t t = 0; t < 2; ++t) EXPECT_GT(face_normal(part.mesh, t).z, 0.0f);  // still counter-clockwise
  for (std::size_t i = 0; i < 4; ++i) {
    const glass::MeshVertex& v = part.mesh.vertices[i];
    EXPECT_EQ(v.position, a.prims[0].positions[i]);
    EXPECT_EQ(v.normal, vec3(0, 0, 1));
    EXPECT_EQ(v.uv, vec2(a.prims[0].uvs[i].x, 1.0f - a.prims[0].uvs[i].y));  // v_glass = 1 − v_gltf
    EXPECT_EQ(v.tangent, vec4(1, 0, 0, 1));
  }
  // An upright texture: v_glass grows upwards on the quad, as in the picture.
  EXPECT_EQ(part.mesh.vertices[0].uv, vec2(0, 0));
  EXPECT_EQ(part.mesh.vertices[2].uv, vec2(1, 1));
  // The normal map's +Y (up in the image) is world +y on this upright quad.
  EXPECT_EQ(glass::bitangent(part.mesh.vertices[0].normal, part.mesh.vertices[0].tangent), vec3(0, 1, 0));
}

// The handedness rule (gltf.hpp): stored glTF tangents that are correct for glTF's own
// convention, loaded, carry the w that Glass's lecture generator computes from the loaded
// (v-flipped) uvs, so w_glass = w_gltf. Four uv layouts: upright, mirrored in u, upside down
// (mirrored in v) and turned a quarter, so both handednesses and a non-axis tangent appear.
TEST(Gltf, StoredTangentHandednessAgreesWithTheLectureGeneratorAfterTheVFlip) {
  const std::vector<std::vector<vec2>> layouts = {
      {{0, 1}, {1, 1}, {1, 0}, {0, 0}},  // upright
      {{1, 1}, {0, 1}, {0, 0}, {1, 0}},  // mirrored left-right
      {{0, 0}, {1, 0}, {1, 1}, {0, 1}},  // upside down
      {{1, 1}, {1, 0}, {0, 0}, {0, 1}},  // turned a quarter
  };
  const float expected_w[] = {1, -1, -1, 1};  // by hand from the spec: B is "up" in the image
  for (std::size_t l = 0; l < layouts.size(); ++l) {
    SCOPED_TRACE("layout " + std::to_string(l));
    Asset a;
    a.prims = {quad()};
    Prim& p = a.prims[0];
    p.uvs = layouts[l];
    const vec4 t = gltf_reference_tangent(p.positions[0], p.positions[1], p.positions[2], p.uvs[0], p.uvs[1], p.uvs[2],
                                          vec3(0, 0, 1));
    EXPECT_EQ(t.w, expected_w[l]);
    p.tangents.assign(4, t);
    const GltfModel model = glass::load_gltf(write_gltf("handedness_" + std::to_string(l), a));
    ASSERT_EQ(model.meshes.size(), 1u);
    ASSERT_TRUE(model.meshes[0].has_tangents);
    const Mesh& loaded = model.meshes[0].mesh;
    Mesh lecture = loaded;
    const glass::TangentReport report = glass::generate_tangents(lecture);
    ASSERT_EQ(report.split_vertices, 0u);
    ASSERT_EQ(lecture.vertices.size(), loaded.vertices.size());
    for (std::size_t i = 0; i < loaded.vertices.size(); ++i) {
      EXPECT_EQ(loaded.vertices[i].tangent.w, lecture.vertices[i].tangent.w) << "vertex " << i;
      EXPECT_EQ(loaded.vertices[i].tangent.w, expected_w[l]) << "vertex " << i;
      EXPECT_GT(glm::dot(vec3(loaded.vertices[i].tangent), vec3(lecture.vertices[i].tangent)), 0.9999f)
          << "vertex " << i;
    }
  }
}

TEST(Gltf, MissingNormalsAreFlatAndStoredTangentsThenIgnored) {
  Asset a;
  a.prims = {quad()};
  a.prims[0].normals.clear();
  a.prims[0].tangents.assign(4, vec4(1, 0, 0, 1));
  a.prims[0].positions[2].z = 0.5f;  // bend the quad so its two triangles' normals differ
  const GltfModel model = glass::load_gltf(write_gltf("flat_normals", a));
  ASSERT_EQ(model.meshes.size(), 1u);
  const glass::GltfMesh& part = model.meshes[0];
  EXPECT_FALSE(part.has_normals);
  EXPECT_FALSE(part.has_tangents);
  EXPECT_FALSE(part.tangents_generated);     // no normal texture: none asked for
  ASSERT_EQ(part.mesh.vertices.size(), 6u);  // each triangle its own corners
  for (std::size_t t = 0; t < 2; ++t) {
    const vec3 face = glm::normalize(face_normal(part.mesh, t));
    for (int k = 0; k < 3; ++k) {
      const glass::MeshVertex& v = part.mesh.vertices[part.mesh.indices[3 * t + std::size_t(k)]];
      EXPECT_NEAR(glm::distance(v.normal, face), 0.0f, 1e-6f);
      EXPECT_EQ(v.tangent, vec4(0));
    }
  }
  bool warned = false;
  for (const std::string& w : model.warnings) warned |= contains(w, "TANGENT but no NORMAL");
  EXPECT_TRUE(warned);
}

TEST(Gltf, IndexTypesNonIndexedStripsFansAndNormalisedUvsGiveTheSameTriangles) {
  // The same two triangles (0 1 2), (0 2 3) written six ways.
  std::vector<Prim> ways(6, quad());
  ways[0].index_type = 5121;
  ways[1].index_type = 5125;
  ways[2].uvs_u16 = true;
  {  // non-indexed: the six corners spelled out
    Prim& p = ways[3];
    const Prim q = quad();
    p.positions.clear(), p.normals.clear(), p.uvs.clear();
    for (std::uint32_t i : q.indices) {
      p.positions.push_back(q.positions[i]);
      p.normals.push_back(q.normals[i]);
      p.uvs.push_back(q.uvs[i]);
    }
    p.index_type = 0;
  }
  ways[4].mode = 6;  // fan 0 1 2 3: (1 2 0), (2 3 0)
  ways[4].indices = {0, 1, 2, 3};
  ways[5].mode = 5;  // strip 1 2 0 3: (1 2 0), (2 3 0) by the alternating rule
  ways[5].indices = {1, 2, 0, 3};
  for (std::size_t w = 0; w < ways.size(); ++w) {
    SCOPED_TRACE("way " + std::to_string(w));
    Asset a;
    a.prims = {ways[w]};
    const GltfModel model = glass::load_gltf(write_gltf("ways_" + std::to_string(w), a));
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& m = model.meshes[0].mesh;
    ASSERT_EQ(m.indices.size(), 6u);
    for (std::size_t t = 0; t < 2; ++t) {
      EXPECT_NEAR(face_normal(m, t).z, 1.0f, 1e-6f);  // counter-clockwise, area 1/2 each
      for (int k = 0; k < 3; ++k) {
        const glass::MeshVertex& v = m.vertices[m.indices[3 * t + std::size_t(k)]];
        // Each corner's uv is its position's (the upright mapping), within u16 quantisation.
        EXPECT_NEAR(v.uv.x, v.position.x, 1e-6f);
        EXPECT_NEAR(v.uv.y, v.position.y, 1e-6f);
      }
    }
  }
}

// "A v-flipped UV round trip": the picture's top-left texel, where glTF's uv (0, 0) points,
// is where the loaded uv points in the loaded Texture (v = 0 at the bottom), for an external
// PNG, a data-URI PNG and a bufferView PNG in a .glb. Base colour is sRGB-decoded, the normal
// texture (the same file) is not, although save_image tagged the file linear: glTF says a
// base colour texture is sRGB, whatever the file says.
TEST(Gltf, TexturesKeepEveryTexelWhereTheUvsPointAndTheirColourRoles) {
  const fs::path png = dir() / "round_trip.png";
  glass::save_image(png, picture(), glass::ColorRole::data);  // 8-bit numbers: 255, 0, 128
  const std::vector<unsigned char> bytes = read_bytes(png);
  // Four vertices at the texel centres of the 2×2 picture, in glTF uvs (row 0 at the top).
  Prim p = quad();
  p.uvs = {{0.25f, 0.25f}, {0.75f, 0.25f}, {0.25f, 0.75f}, {0.75f, 0.75f}};
  p.material = 0;
  p.tangents.assign(4, vec4(1, 0, 0, 1));  // so nothing waits on the MikkTSpace generator
  const vec4 texel_at_gltf_uv[4] = {picture().at(0, 0), picture().at(1, 0), picture().at(0, 1), picture().at(1, 1)};
  const std::string materials =
      R"([{"name":"mat","pbrMetallicRoughness":{"baseColorFactor":[1,0.5,0.25,1],"baseColorTexture":{"index":0},)"
      R"("metallicFactor":0.25,"roughnessFactor":0.75},"normalTexture":{"index":0,"scale":0.5}}])";
  for (int how = 0; how < 3; ++how) {
    SCOPED_TRACE("image " + std::string(how == 0 ? "file" : how == 1 ? "data URI" : "bufferView in .glb"));
    Asset a;
    a.prims = {p};
    a.materials = materials;
    a.textures = R"([{"source":0}])";
    fs::path file;
    if (how == 0) {
      a.images = R"([{"uri":"round_trip.png"}])";
      file = write_gltf_bin("textured_file", a);
    } else if (how == 1) {
      a.images = R"([{"uri":"data:image/png;base64,)" + base64(bytes) + R"("}])";
      file = write_gltf("textured_data_uri", a);
    } else {
      a.images = R"([{"bufferView":0,"mimeType":"image/png"}])";
      a.image_bytes = bytes;
      file = write_glb("textured", a);
    }
    const GltfModel model = glass::load_gltf(file);
    ASSERT_EQ(model.materials.size(), 1u);
    const glass::GltfMaterial& mat = model.materials[0];
    EXPECT_EQ(mat.name, "mat");
    EXPECT_EQ(mat.base_color_factor, vec4(1, 0.5f, 0.25f, 1));
    EXPECT_EQ(mat.metallic_factor, 0.25f);
    EXPECT_EQ(mat.roughness_factor, 0.75f);
    EXPECT_EQ(mat.normal_scale, 0.5f);
    ASSERT_TRUE(mat.base_color_texture && mat.normal_texture);
    ASSERT_EQ(mat.base_color_texture->width(), 2);
    ASSERT_EQ(mat.normal_texture->height(), 2);
    if (how == 0) {
      EXPECT_EQ(fs::path(mat.base_color_source), png);
    }
    ASSERT_EQ(model.meshes.size(), 1u);
    EXPECT_EQ(model.meshes[0].material, 0);
    const Mesh& m = model.meshes[0].mesh;
    for (std::size_t i = 0; i < 4; ++i) {
      const vec2 uv = m.vertices[i].uv;
      EXPECT_NEAR(1.0f - uv.y, p.uvs[i].y, 1e-7f);  // back to glTF's v exactly
      // The texel whose centre the loaded uv is: (i, j) = uv · size − 0.5, j from the bottom.
      const int ti = int(std::lround(uv.x * 2 - 0.5f)), tj = int(std::lround(uv.y * 2 - 0.5f));
      const vec4 data = mat.normal_texture->texel(ti, tj), color = mat.base_color_texture->texel(ti, tj);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(data[c], texel_at_gltf_uv[i][c], 1e-6f) << "vertex " << i << " channel " << c;
        EXPECT_NEAR(color[c], glass::srgb_to_linear(texel_at_gltf_uv[i][c]), 1e-6f) << "vertex " << i;
      }
    }
    // The grey texel tells the roles apart: 128/255 as a number, ≈ 0.216 once decoded.
    EXPECT_NEAR(mat.normal_texture->texel(1, 0).r, 128.0f / 255.0f, 1e-6f);
    EXPECT_NEAR(mat.base_color_texture->texel(1, 0).r, 0.2158605f, 1e-5f);
  }
}

// ---- node transforms ----

TEST(Gltf, NodeTransformsAreBakedWithNormalsByTheInverseTranspose) {
  Asset a;
  a.prims = {quad()};
  a.prims[0].tangents.assign(4, vec4(1, 0, 0, 1));
  // Tilt the normals so a non-uniform scale must treat them by the inverse transpose.
  for (vec3& n : a.prims[0].normals) n = glm::normalize(vec3(1, 0, 1));
  for (vec4& t : a.prims[0].tangents) t = vec4(glm::normalize(vec3(1, 0, -1)), 1);
  // Root: translate (10, 0, 0); child: rotate 90° about z, then scale (2, 1, 1).
  a.nodes = R"([{"translation":[10,0,0],"children":[1]},)"
            R"({"mesh":0,"rotation":[0,0,0.70710678118,0.70710678118],"scale":[2,1,1]}])";
  const GltfModel model = glass::load_gltf(write_gltf("nodes", a));
  ASSERT_EQ(model.meshes.size(), 1u);
  const glass::GltfMesh& part = model.meshes[0];
  EXPECT_EQ(part.node, 1);
  EXPECT_FALSE(part.mirrored);
  const glm::mat4 world = glm::translate(glm::mat4(1), vec3(10, 0, 0)) *
                          glm::rotate(glm::mat4(1), glm::radians(90.0f), vec3(0, 0, 1)) *
                          glm::scale(glm::mat4(1), vec3(2, 1, 1));
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
  for (std::size_t i = 0; i < 4; ++i) {
    const glass::MeshVertex& v = part.mesh.vertices[i];
    EXPECT_NEAR(glm::distance(v.position, vec3(world * vec4(a.prims[0].positions[i], 1))), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::distance(v.normal, glm::normalize(normal_matrix * a.prims[0].normals[i])), 0.0f, 1e-6f);
    EXPECT_EQ(v.tangent.w, 1.0f);
  }
  EXPECT_TRUE(frames_well_formed(part.mesh));
  for (std::size_t t = 0; t < 2; ++t) EXPECT_GT(face_normal(part.mesh, t).z, 0.0f);  // a rotation keeps the winding
}

TEST(Gltf, AMirroringNodeReversesTheWindingAndTheHandedness) {
  Asset a;
  a.prims = {quad()};
  a.prims[0].tangents.assign(4, vec4(1, 0, 0, 1));
  a.nodes = R"([{"mesh":0,"scale":[-1,1,1]}])";
  const GltfModel model = glass::load_gltf(write_gltf("mirrored", a));
  ASSERT_EQ(model.meshes.size(), 1u);
  const glass::GltfMesh& part = model.meshes[0];
  EXPECT_TRUE(part.mirrored);
  const Mesh& m = part.mesh;
  for (std::size_t t = 0; t < 2; ++t) {  // counter-clockwise about the (transformed) normal again
    const vec3 n = m.vertices[m.indices[3 * t]].normal;
    EXPECT_GT(glm::dot(face_normal(m, t), n), 0.0f) << "triangle " << t;
  }
  for (const glass::MeshVertex& v : m.vertices) {
    EXPECT_EQ(v.normal, vec3(0, 0, 1));
    EXPECT_EQ(v.tangent, vec4(-1, 0, 0, -1));
  }
  // And it is still the frame the uvs imply: the lecture generator agrees on the baked mesh.
  Mesh lecture = m;
  glass::generate_tangents(lecture);
  ASSERT_EQ(lecture.vertices.size(), m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) EXPECT_EQ(lecture.vertices[i].tangent, m.vertices[i].tangent);
}

TEST(Gltf, EveryInstanceOfAMeshIsItsOwnGltfMeshInSceneOrder) {
  Asset a;
  a.prims = {quad(), quad()};
  a.prims[1].mode = 0;  // points: skipped with a warning
  a.nodes = R"([{"children":[1,2]},{"mesh":0,"translation":[0,0,1]},{"mesh":0,"translation":[0,0,2]}])";
  const GltfModel model = glass::load_gltf(write_gltf("instances", a));
  ASSERT_EQ(model.meshes.size(), 2u);
  EXPECT_EQ(model.meshes[0].node, 1);
  EXPECT_EQ(model.meshes[1].node, 2);
  EXPECT_EQ(model.meshes[0].mesh.vertices[0].position.z, 1.0f);
  EXPECT_EQ(model.meshes[1].mesh.vertices[0].position.z, 2.0f);
  bool warned = false;
  for (const std::string& w : model.warnings) warned |= contains(w, "points; skipped");
  EXPECT_TRUE(warned);
}

// ---- tangents when absent ----

Asset normal_mapped_quad(const std::string& image_name) {
  glass::Image flat(2, 2, vec4(0.5f, 0.5f, 1.0f, 1.0f));
  glass::save_image(dir() / image_name, flat, glass::ColorRole::data);
  Asset a;
  a.prims = {quad()};
  a.prims[0].material = 0;
  a.materials = R"([{"normalTexture":{"index":0}}])";
  a.textures = R"([{"source":0}])";
  a.images = R"([{"uri":")" + image_name + R"("}])";
  return a;
}

TEST(Gltf, WithoutANormalTextureOrWhenToldNeverNoTangentsAreGenerated) {
  Asset plain;
  plain.prims = {quad()};
  const GltfModel model = glass::load_gltf(write_gltf("no_tangents_plain", plain));
  EXPECT_FALSE(model.meshes[0].has_tangents);
  EXPECT_FALSE(model.meshes[0].tangents_generated);
  for (const glass::MeshVertex& v : model.meshes[0].mesh.vertices) EXPECT_EQ(v.tangent, vec4(0));

  const GltfModel never = glass::load_gltf(write_gltf("no_tangents_never", normal_mapped_quad("never_flat.png")),
                                           {.tangents = glass::GltfTangents::never});
  EXPECT_FALSE(never.meshes[0].tangents_generated);
  EXPECT_TRUE(never.materials[0].normal_texture.has_value());
}

// Depends on generate_tangents(mesh, TangentMethod::mikktspace), written in parallel: until it
// exists (it throws "not written yet") the test is skipped, never silently passed.
TEST(Gltf, MissingTangentsAreGeneratedWithMikkTSpaceForANormalMappedPrimitive) {
  const fs::path file = write_gltf("generated_tangents", normal_mapped_quad("generated_flat.png"));
  GltfModel model;
  try {
    model = glass::load_gltf(file);
  } catch (const glass::Error& e) {
    if (contains(e.what(), "not written yet")) GTEST_SKIP() << "the MikkTSpace generator has not landed: " << e.what();
    throw;
  }
  ASSERT_EQ(model.meshes.size(), 1u);
  const glass::GltfMesh& part = model.meshes[0];
  EXPECT_FALSE(part.has_tangents);
  EXPECT_TRUE(part.tangents_generated);
  EXPECT_TRUE(frames_well_formed(part.mesh));
  // An upright mapping: T along +x, and the normal map's +Y (image up) along world +y.
  for (const glass::MeshVertex& v : part.mesh.vertices) {
    EXPECT_NEAR(glm::distance(vec3(v.tangent), vec3(1, 0, 0)), 0.0f, 1e-5f);
    EXPECT_EQ(v.tangent.w, 1.0f);
  }
}

// ---- errors ----

TEST(Gltf, ErrorsNameTheFileAndWhatIsWrong) {
  {
    const std::string e = error_of(dir() / "does_not_exist.gltf");
    EXPECT_TRUE(contains(e, "does_not_exist.gltf") && contains(e, "cannot open")) << e;
  }
  {
    const fs::path p = dir() / "broken_json.gltf";
    write_text(p, R"({"asset":{"version":"2.0"}, "meshes": [ )");
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "parse error")) << e;
  }
  {
    Asset a;
    a.prims = {quad()};
    a.extra = R"("extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"],)";
    const fs::path p = write_gltf("draco", a);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "KHR_draco_mesh_compression") && contains(e, "Draco")) << e;
  }
  {
    Asset a;
    a.prims = {quad()};
    a.extra = R"("extensionsRequired":["KHR_mesh_quantization"],)";  // supported: no error
    EXPECT_EQ(error_of(write_gltf("quantization", a)), "(no error)");
  }
  {
    Asset a;
    a.prims = {quad()};
    a.prims[0].positions[1].y = std::numeric_limits<float>::quiet_NaN();
    const fs::path p = write_gltf("nan_position", a);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "POSITION 1 is not finite")) << e;
  }
  {
    Asset a;
    a.prims = {quad()};
    a.prims[0].indices[4] = 4;
    const fs::path p = write_gltf("index_out_of_range", a);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "index 4") && contains(e, "out of range (4 vertices)")) << e;
  }
  {  // An accessor claiming more elements than its bufferView holds.
    Asset a;
    a.prims = {quad()};
    const fs::path good = write_gltf("accessor_ok", a);
    std::ifstream in(good);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text = replaced(text, R"("count":4,"type":"VEC3")", R"("count":5,"type":"VEC3")");
    const fs::path p = dir() / "accessor_out_of_bounds.gltf";
    write_text(p, text);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "out of bounds")) << e;
  }
  {
    Asset a;
    a.prims = {quad()};
    a.prims[0].mode = 1;  // lines only
    const fs::path p = write_gltf("only_lines", a);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "no triangle primitive")) << e;
  }
  {
    Asset a = normal_mapped_quad("unused.png");
    a.prims[0].tangents.assign(4, vec4(1, 0, 0, 1));
    a.images = R"([{"uri":"missing_texture.png"}])";
    const fs::path p = write_gltf("missing_texture", a);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, (dir() / "missing_texture.png").string())) << e;
  }
  {
    Asset a = normal_mapped_quad("unused2.png");
    a.prims[0].tangents.assign(4, vec4(1, 0, 0, 1));
    write_text(dir() / "broken_texture.png", "this is not a PNG");
    a.images = R"([{"uri":"broken_texture.png"}])";
    const fs::path p = write_gltf("broken_texture", a);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "broken_texture.png") && contains(e, "cannot load texture"))
        << e;
  }
  {  // Draco named only in extensionsUsed, but a primitive with no uncompressed POSITION.
    Asset a;
    a.prims = {quad()};
    a.extra = R"("extensionsUsed":["KHR_draco_mesh_compression"],)";
    std::string text = build(a, false).json;
    text = replaced(text, "@URI@", "data:application/octet-stream;base64," + base64(build(a, false).bin));
    text = replaced(text, R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"})",
                    R"({"componentType":5126,"count":4,"type":"VEC3"})");
    text = replaced(
        text, R"("mode":4)",
        R"("mode":4,"extensions":{"KHR_draco_mesh_compression":{"bufferView":0,"attributes":{"POSITION":0}}})");
    const fs::path p = dir() / "draco_without_fallback.gltf";
    write_text(p, text);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "Draco-compressed") && contains(e, "fallback")) << e;
  }
  {  // Several unsupported required extensions are all named.
    Asset a;
    a.prims = {quad()};
    a.extra = R"("extensionsUsed":["EXT_meshopt_compression","KHR_texture_basisu"],)"
              R"("extensionsRequired":["EXT_meshopt_compression","KHR_texture_basisu"],)";
    const fs::path p = write_gltf("meshopt_basisu", a);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "'EXT_meshopt_compression'") &&
                contains(e, "'KHR_texture_basisu'"))
        << e;
  }
  {
    Asset a;
    a.prims = {quad()};
    std::string text =
        replaced(build(a, false).json, "@URI@", "data:application/octet-stream;base64," + base64(build(a, false).bin));
    text = replaced(text, R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"})",
                    R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","sparse":{"count":1,)"
                    R"("indices":{"bufferView":3,"componentType":5123},"values":{"bufferView":0}}})");
    const fs::path p = dir() / "sparse.gltf";
    write_text(p, text);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "sparse")) << e;
  }
  {
    Asset a;
    a.prims = {quad()};
    a.prims[0].material = 0;
    a.materials = R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":3}}}])";
    const fs::path p = write_gltf("texture_out_of_range", a);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "names texture 3 of 0")) << e;
  }
  {
    Asset a;
    a.prims = {quad()};
    a.nodes = R"([{"mesh":0,"children":[1]},{"children":[0]}])";
    const fs::path p = write_gltf("cycle", a);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string()) && contains(e, "cycle")) << e;
  }
}

// ---- vertex colours, material extensions, required extensions ----

TEST(Gltf, ARequiredExtensionGlassLacksIsNamedBeforeTinygltfsOwnError) {
  // As a Draco encoder writes it: the accessors have no bufferView (the extension's bufferView holds
  // the compressed data). tinygltf refuses indices without one as "accessor[3] invalid bufferView".
  Asset a;
  a.prims = {quad()};
  a.extra = R"("extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"],)";
  for (const bool glb : {false, true}) {
    gltf_asset::Built b = build(a, glb);
    b.json = replaced(b.json, R"({"bufferView":3,"componentType":5123,"count":6,"type":"SCALAR"})",
                      R"({"componentType":5123,"count":6,"type":"SCALAR"})");
    fs::path p;
    if (glb) {
      p = gltf_asset::write_glb(dir(), "draco_required_first", b);
    } else {
      p = dir() / "draco_required_first.gltf";
      write_text(p, replaced(b.json, "@URI@", "data:application/octet-stream;base64," + base64(b.bin)));
    }
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string() + ": extensionsRequired names 'KHR_draco_mesh_compression' (Draco")) << e;
    EXPECT_FALSE(contains(e, "tinygltf")) << e;
  }
  {  // Without the extension, the same file is tinygltf's error: the pre-read changes nothing else.
    Asset plain;
    plain.prims = {quad()};
    gltf_asset::Built b = build(plain, false);
    b.json = replaced(b.json, R"({"bufferView":3,"componentType":5123,"count":6,"type":"SCALAR"})",
                      R"({"componentType":5123,"count":6,"type":"SCALAR"})");
    const fs::path p = dir() / "indices_without_buffer_view.gltf";
    write_text(p, replaced(b.json, "@URI@", "data:application/octet-stream;base64," + base64(b.bin)));
    EXPECT_TRUE(contains(error_of(p), "tinygltf")) << error_of(p);
  }
  {  // A required extension that is not about compression has no word about buffers or images.
    a.extra = R"("extensionsUsed":["KHR_materials_volume"],"extensionsRequired":["KHR_materials_volume"],)";
    const std::string e = error_of(write_gltf("volume_required", a));
    EXPECT_TRUE(contains(e, "extensionsRequired names 'KHR_materials_volume', which Glass does not support")) << e;
    EXPECT_FALSE(contains(e, "uncompressed")) << e;
  }
}

TEST(Gltf, UnlitAndEmissiveStrengthAreReadAndMayBeRequired) {
  Asset a;
  a.prims = {quad()};
  a.prims[0].material = 0;
  a.extra = R"("extensionsUsed":["KHR_materials_unlit","KHR_materials_emissive_strength"],)"
            R"("extensionsRequired":["KHR_materials_unlit","KHR_materials_emissive_strength"],)";
  a.materials = R"([{"emissiveFactor":[0.5,0.25,1],"extensions":{"KHR_materials_unlit":{},)"
                R"("KHR_materials_emissive_strength":{"emissiveStrength":4}}}])";
  const GltfModel m = glass::load_gltf(write_gltf("unlit_emissive", a));
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_TRUE(m.materials[0].unlit);
  EXPECT_EQ(m.materials[0].emissive_strength, 4.0f);
  for (const std::string& w : m.warnings) EXPECT_FALSE(contains(w, "KHR_materials")) << w;  // not "ignored"
  a.materials = R"([{"name":"plain"}])";
  const GltfModel plain = glass::load_gltf(write_gltf("not_unlit", a));
  EXPECT_FALSE(plain.materials[0].unlit);
  EXPECT_EQ(plain.materials[0].emissive_strength, 1.0f);
}

TEST(Gltf, Color0IsReadAsLinearRgbaFromEveryTypeGltfAllows) {
  const std::vector<vec4> colors = {{1, 0, 0, 1}, {0, 1, 0, 0.6f}, {0, 0, 1, 0.2f}, {0.4f, 0.4f, 0.4f, 1}};
  struct Case {
    int component;
    bool vec3;
    float tolerance;
  };
  for (const Case c : {Case{5126, false, 0}, Case{5126, true, 0}, Case{5121, false, 0.5f / 255}, Case{5123, false, 0.5f / 65535}}) {
    SCOPED_TRACE(std::to_string(c.component) + (c.vec3 ? " VEC3" : " VEC4"));
    Asset a;
    a.prims = {quad()};
    a.prims[0].colors = colors;
    a.prims[0].color_component = c.component;
    a.prims[0].color_vec3 = c.vec3;
    const GltfModel m = glass::load_gltf(write_gltf("color0_" + std::to_string(c.component) + (c.vec3 ? "_vec3" : ""), a));
    ASSERT_EQ(m.meshes.size(), 1u);
    EXPECT_TRUE(m.meshes[0].has_colors);
    ASSERT_EQ(m.meshes[0].mesh.vertices.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      const vec4 want = c.vec3 ? vec4(vec3(colors[i]), 1) : colors[i];
      const vec4 got = m.meshes[0].mesh.vertices[i].color;
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], c.tolerance) << "vertex " << i << " component " << k;
    }
  }
  Asset a;
  a.prims = {quad()};
  const GltfModel none = glass::load_gltf(write_gltf("no_color0", a));
  EXPECT_FALSE(none.meshes[0].has_colors);
  for (const glass::MeshVertex& v : none.meshes[0].mesh.vertices) EXPECT_EQ(v.color, vec4(1));
  // Flat normals (no NORMAL) split the vertices: each copy keeps its colour.
  a.prims[0].normals.clear();
  a.prims[0].colors = colors;
  const GltfModel flat = glass::load_gltf(write_gltf("color0_flat", a));
  ASSERT_EQ(flat.meshes[0].mesh.vertices.size(), 6u);
  EXPECT_EQ(flat.meshes[0].mesh.vertices[3].color, colors[0]);  // the second triangle's first corner, vertex 0
}

TEST(Gltf, BadColoursAndMaterialExtensionsAreRefusedNamingTheFileAndWhere) {
  const auto color_error = [](const std::string& name, int component, bool normalized, vec4 first) {
    Asset a;
    a.prims = {quad()};
    a.prims[0].colors = {first, vec4(1), vec4(1), vec4(1)};
    a.prims[0].color_component = component;
    a.prims[0].color_normalized = normalized;
    const fs::path p = write_gltf(name, a);
    return std::make_pair(p, error_of(p));
  };
  {
    const auto [p, e] = color_error("color0_u8_not_normalized", 5121, false, vec4(1));
    EXPECT_TRUE(contains(e, p.string() + ": the COLOR_0 of primitive 0 of mesh 0 'm' (accessor 3) has component type 5121"))
        << e;
  }
  {
    const auto [p, e] = color_error("color0_nan", 5126, true, vec4(1, std::numeric_limits<float>::quiet_NaN(), 0, 1));
    EXPECT_TRUE(contains(e, p.string() + ": primitive 0 of mesh 0 'm': COLOR_0 0 has component 1 nan")) << e;
  }
  {
    const auto [p, e] = color_error("color0_negative", 5126, true, vec4(1, 1, -0.5f, 1));
    EXPECT_TRUE(contains(e, "COLOR_0 0 has component 2 -0.5 (a colour is finite and at least 0)")) << e;
  }
  {  // COLOR_0 as a SCALAR (the accessor of TEXCOORD_0's index type is reused: any wrong type will do).
    Asset a;
    a.prims = {quad()};
    std::string text = replaced(build(a, false).json, "@URI@", "data:application/octet-stream;base64," + base64(build(a, false).bin));
    text = replaced(text, R"("TEXCOORD_0":2)", R"("TEXCOORD_0":2,"COLOR_0":3)");
    const fs::path p = dir() / "color0_scalar.gltf";
    write_text(p, text);
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string() + ": the COLOR_0 of primitive 0 of mesh 0 'm' (accessor 3) has type SCALAR")) << e;
  }
  const auto material_error = [](const std::string& name, const std::string& material) {
    Asset a;
    a.prims = {quad()};
    a.prims[0].material = 0;
    a.materials = "[" + material + "]";
    const fs::path p = write_gltf(name, a);
    return std::make_pair(p, error_of(p));
  };
  for (const char* strength : {"-1", "\"4\"", "1e39"}) {
    const auto [p, e] = material_error(std::string("emissive_strength_") + (strength[0] == '-' ? "negative" : strength[0] == '"' ? "text" : "huge"),
                                       std::string(R"({"name":"lamp","emissiveFactor":[1,1,1],"extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":)") +
                                           strength + "}}}");
    EXPECT_TRUE(contains(e, p.string() + ": material 0 'lamp': KHR_materials_emissive_strength.emissiveStrength")) << e;
  }
}

// ---- cameras ----

Asset with_cameras(const std::string& cameras, const std::string& camera_nodes) {
  Asset a;
  a.prims = {quad()};
  a.nodes = R"([{"mesh":0},)" + camera_nodes + "]";
  a.scenes = R"([{"nodes":[0,1]}])";
  a.extra = R"("cameras":)" + cameras + ",";
  return a;
}

TEST(Gltf, CamerasTheScenePlacesAreReadInWorldSpace) {
  // Camera 1 (orthographic) on node 1, camera 0 on its child, node 2: the walk meets 1 first. Node 1
  // turns 90° about +y (quaternion (0, sin 45°, 0, cos 45°)), so −Z looks along −x; node 2 moves 2 along z.
  const Asset a = with_cameras(
      R"([{"name":"near","type":"perspective","perspective":{"yfov":0.7,"znear":0.1,"zfar":50,"aspectRatio":1.5}},)"
      R"({"name":"plan","type":"orthographic","orthographic":{"xmag":3,"ymag":2,"znear":0,"zfar":20}}])",
      R"({"camera":1,"translation":[5,0,0],"rotation":[0,0.70710678,0,0.70710678],"children":[2]},)"
      R"({"camera":0,"translation":[0,0,2]})");
  const GltfModel m = glass::load_gltf(write_gltf("cameras", a));
  ASSERT_EQ(m.cameras.size(), 2u);
  const glass::GltfCamera& plan = m.cameras[0];
  EXPECT_EQ(plan.index, 1);
  EXPECT_EQ(plan.node, 1);
  EXPECT_EQ(plan.name, "plan");
  EXPECT_TRUE(plan.orthographic);
  EXPECT_EQ(plan.xmag, 3.0f);
  EXPECT_EQ(plan.ymag, 2.0f);
  EXPECT_EQ(plan.zfar, 20.0f);
  EXPECT_NEAR(glm::distance(plan.eye, vec3(5, 0, 0)), 0, 1e-6f);
  EXPECT_NEAR(glm::distance(plan.forward, vec3(-1, 0, 0)), 0, 1e-6f);
  EXPECT_NEAR(glm::distance(plan.up, vec3(0, 1, 0)), 0, 1e-6f);
  const glass::GltfCamera& near = m.cameras[1];
  EXPECT_EQ(near.index, 0);
  EXPECT_FALSE(near.orthographic);
  EXPECT_EQ(near.yfov, 0.7f);
  EXPECT_EQ(near.znear, 0.1f);
  EXPECT_EQ(near.aspect_ratio, 1.5f);
  EXPECT_NEAR(glm::distance(near.eye, vec3(7, 0, 0)), 0, 1e-5f);  // the child's +z is the parent's +x
  // No zfar and no aspectRatio: both absent.
  const GltfModel open = glass::load_gltf(write_gltf(
      "camera_infinite", with_cameras(R"([{"type":"perspective","perspective":{"yfov":1,"znear":0.5}}])", R"({"camera":0})")));
  ASSERT_EQ(open.cameras.size(), 1u);
  EXPECT_FALSE(open.cameras[0].zfar);
  EXPECT_FALSE(open.cameras[0].aspect_ratio);
  // A camera no node places is not listed.
  EXPECT_TRUE(glass::load_gltf(write_gltf("camera_unplaced", with_cameras(R"([{"type":"perspective","perspective":{"yfov":1,"znear":0.5}}])", R"({})")))
                  .cameras.empty());
}

TEST(Gltf, ACameraOutOfGltfsRangesIsRefusedNamingTheFileAndTheCamera) {
  struct Case {
    const char* name;
    const char* camera;
    const char* says;
  };
  for (const Case c : {
           Case{"yfov_zero", R"("perspective":{"yfov":0,"znear":0.1})", "yfov 0 must be more than 0"},
           Case{"yfov_negative", R"("perspective":{"yfov":-1,"znear":0.1})", "yfov -1 must be more than 0"},
           Case{"yfov_huge", R"("perspective":{"yfov":4,"znear":0.1})", "yfov 4 must be more than 0 and less than pi"},
           Case{"znear_negative", R"("perspective":{"yfov":1,"znear":-0.1})", "znear -0.1 must be more than 0"},
           Case{"zfar_before_znear", R"("perspective":{"yfov":1,"znear":2,"zfar":1})", "zfar 1 must be more than znear 2"},
           Case{"aspect_negative", R"("perspective":{"yfov":1,"znear":1,"aspectRatio":-2})", "aspectRatio -2 must be more than 0"},
           Case{"ortho_zero", R"("type":"orthographic","orthographic":{"xmag":0,"ymag":1,"znear":0,"zfar":1})",
                "xmag and ymag must not be 0"},
       }) {
    SCOPED_TRACE(c.name);
    const std::string camera = std::string(R"([{"name":"eye",)") +
                               (std::string(c.camera).find("orthographic") == std::string::npos ? R"("type":"perspective",)" : "") +
                               c.camera + "}]";
    const fs::path p = write_gltf(std::string("camera_") + c.name, with_cameras(camera, R"({"camera":0})"));
    const std::string e = error_of(p);
    EXPECT_TRUE(contains(e, p.string() + ": camera 0 'eye': " + c.says)) << e;
  }
}

}  // namespace
