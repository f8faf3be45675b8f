// rasterizer/geometry/obj: OBJ/MTL loading through tinyobjloader, with the checks it lacks.
// The OBJ and MTL files are small and hand-written, written by each test into test_output/obj/.
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>

#include <geometry/obj.hpp>

#include "test_util.hpp"

namespace {

namespace fs = std::filesystem;
using glass::vec2;
using glass::vec3;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = glass::testing::output_dir() / "obj" / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string error_of(const fs::path& p) {
  try {
    glass::load_obj(p);
  } catch (const glass::Error& e) {
    return e.what();
  }
  return "(no error)";
}

vec3 face_normal(const glass::Mesh& m, std::size_t t) {
  const vec3 a = m.vertices[m.indices[3 * t]].position, b = m.vertices[m.indices[3 * t + 1]].position,
             c = m.vertices[m.indices[3 * t + 2]].position;
  return glm::cross(b - a, c - a);
}

// Indices in range, finite unit normals, finite positions and uvs.
void expect_well_formed(const glass::Mesh& m) {
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (std::uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
  for (const glass::MeshVertex& v : m.vertices) {
    EXPECT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y) && std::isfinite(v.position.z));
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    EXPECT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y));
  }
}

const char* quad = "# a unit quad in z = 0, counter-clockwise seen from +z\r\n"
                   "v 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\n"
                   "f 1 2 3 4\r\n";

TEST(Obj, AQuadIsTriangulatedIntoTwoCounterClockwiseTriangles) {
  const glass::ObjModel model = glass::load_obj(write("quad.obj", quad));
  ASSERT_EQ(model.meshes.size(), 1u);
  const glass::ObjMesh& part = model.meshes[0];
  EXPECT_EQ(part.material, -1);
  EXPECT_EQ(part.mesh.indices.size(), 6u);
  EXPECT_EQ(part.mesh.vertices.size(), 4u);  // the shared diagonal's corners are shared
  expect_well_formed(part.mesh);
  for (std::size_t t = 0; t < 2; ++t) EXPECT_GT(face_normal(part.mesh, t).z, 0.0f) << t;  // the file's winding kept
  // The first corner met is the first vertex: the order is the file's.
  EXPECT_EQ(part.mesh.vertices[0].position, vec3(0, 0, 0));
}

TEST(Obj, MissingUvsAreZeroAndFlagged) {
  const glass::ObjMesh part = glass::load_obj(write("quad_uv.obj", quad)).meshes[0];
  EXPECT_FALSE(part.has_uvs);
  EXPECT_FALSE(part.has_normals);
  for (const glass::MeshVertex& v : part.mesh.vertices) EXPECT_EQ(v.uv, vec2(0));
  for (const glass::MeshVertex& v : part.mesh.vertices) EXPECT_EQ(v.normal, vec3(0, 0, 1));
}

TEST(Obj, NegativeIndicesCountBackFromTheLastVertex) {
  const glass::Mesh a = glass::load_obj(write("quad_pos.obj", quad)).meshes[0].mesh;
  const glass::Mesh b = glass::load_obj(write("quad_neg.obj",
                                              "v 9 9 9\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                              "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                              "f -4/-4 -3/-3 -2/-2 -1/-1\n"))
                            .meshes[0]
                            .mesh;
  ASSERT_EQ(a.indices.size(), b.indices.size());
  for (std::size_t i = 0; i < a.indices.size(); ++i)
    EXPECT_EQ(a.vertices[a.indices[i]].position, b.vertices[b.indices[i]].position) << i;
  EXPECT_EQ(b.vertices.size(), 4u);  // the unused 9 9 9 is not a vertex
  for (const glass::MeshVertex& v : b.vertices) EXPECT_EQ(v.uv, vec2(v.position));  // vt i matches v i
}

TEST(Obj, MissingNormalsOfATetrahedronPointAwayFromItsCentre) {
  // A regular tetrahedron about the origin, faces counter-clockwise seen from outside: by
  // symmetry each vertex normal is the vertex's direction.
  const glass::ObjModel model = glass::load_obj(write("tetrahedron.obj",
                                                      "v 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\n"
                                                      "f 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n"));
  const glass::Mesh& m = model.meshes[0].mesh;
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.indices.size(), 12u);
  expect_well_formed(m);
  for (const glass::MeshVertex& v : m.vertices) {
    EXPECT_NEAR(glm::length(v.normal - glm::normalize(v.position)), 0.0f, 1e-6f) << v.position.x;
  }
  for (std::size_t t = 0; t < 4; ++t)  // the winding is outward too
    EXPECT_GT(glm::dot(face_normal(m, t), m.vertices[m.indices[3 * t]].position), 0.0f);
}

TEST(Obj, ComputedNormalsAreWeightedByAngleNotArea) {
  // Two triangles share the origin only: one in z = 0 (normal +z, 90° and area 0.5 there),
  // one in y = 0 (normal +y, atan(4) ≈ 76° and area 2 there).
  const glass::Mesh m = glass::load_obj(write("angle.obj",
                                              "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 4 0 1\n"
                                              "f 1 2 3\nf 1 4 5\n"))
                            .meshes[0]
                            .mesh;
  const vec3 n = m.vertices[0].normal;
  ASSERT_EQ(m.vertices[0].position, vec3(0));
  const double pi = std::numbers::pi;
  const vec3 by_angle = glm::normalize(vec3(0, float(std::atan(4.0)), float(pi / 2)));
  const vec3 by_area = glm::normalize(vec3(0, 2.0f, 0.5f));
  EXPECT_NEAR(glm::length(n - by_angle), 0.0f, 1e-6f);
  EXPECT_GT(glm::length(n - by_area), 0.1f);
}

TEST(Obj, ComputedNormalsAreIndependentOfHowAPolygonIsSplit) {
  // The apex of a square pyramid, its base quad once whole and once as a fan of 4 triangles
  // about its centre: the corners' angles add up the same, so the normals agree.
  const std::string sides = "f 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n";
  const std::string verts = "v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nv 0 1 0\nv 0 0 0\n";
  const glass::Mesh whole = glass::load_obj(write("pyramid_whole.obj", verts + sides + "f 4 3 2 1\n")).meshes[0].mesh;
  const glass::Mesh fan =
      glass::load_obj(write("pyramid_fan.obj", verts + sides + "f 6 4 3\nf 6 3 2\nf 6 2 1\nf 6 1 4\n")).meshes[0].mesh;
  expect_well_formed(whole);
  expect_well_formed(fan);
  for (std::size_t i = 0; i < 5; ++i) {  // the five shared corners come first, in the same order, in both
    ASSERT_EQ(whole.vertices[i].position, fan.vertices[i].position);
    EXPECT_NEAR(glm::length(whole.vertices[i].normal - fan.vertices[i].normal), 0.0f, 1e-6f) << i;
    if (whole.vertices[i].position == vec3(0, 1, 0))  // the apex, by symmetry
      EXPECT_NEAR(glm::length(whole.vertices[i].normal - vec3(0, 1, 0)), 0.0f, 1e-6f);
    else  // a base corner: down and out
      EXPECT_LT(whole.vertices[i].normal.y, 0.0f);
  }
}

TEST(Obj, ACubeWithFaceNormalsSplitsItsCornersInto24Vertices) {
  const glass::ObjModel model = glass::load_obj(write("cube.obj",
                                                      "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
                                                      "v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                                                      "vn 0 0 -2\nvn 0 0 1\nvn -1 0 0\nvn 1 0 0\nvn 0 -1 0\nvn 0 1 0\n"
                                                      "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\n"
                                                      "f 1//3 5//3 8//3 4//3\nf 2//4 3//4 7//4 6//4\n"
                                                      "f 1//5 2//5 6//5 5//5\nf 4//6 8//6 7//6 3//6\n"));
  const glass::ObjMesh& part = model.meshes[0];
  EXPECT_EQ(part.mesh.vertices.size(), 24u);
  EXPECT_EQ(part.mesh.indices.size(), 36u);
  EXPECT_TRUE(part.has_normals);
  EXPECT_FALSE(part.has_uvs);
  expect_well_formed(part.mesh);  // "vn 0 0 -2" is normalised
  for (std::size_t t = 0; t < 12; ++t) {
    const vec3 n = part.mesh.vertices[part.mesh.indices[3 * t]].normal;
    EXPECT_GT(glm::dot(face_normal(part.mesh, t), n), 0.0f) << t;
  }
}

TEST(Obj, MaterialsKeepTheirNumbersAndResolveMapsRelativeToTheMtl) {
  write("materials/lib/look.mtl",
        "newmtl red\nKd 0.8 0.1 0.05\nKs 0.5 0.5 0.5\nNs 64\nmap_Kd tex/red.png\nnorm tex/red_normal.png\n"
        "map_Bump -bm 0.5 red_height.png\n"
        "newmtl blue\nKd 0 0 1\nbump blue_height.png\n");
  const fs::path obj = write("materials/model.obj",
                             "mtllib lib/look.mtl\n"
                             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                             "f 1/1 2/2 3/3\n"
                             "usemtl blue\nf 1/1 3/3 4/4\n"
                             "usemtl red\nf 1/1 2/2 4/4\nf 2/2 3/3 4/4\n");
  const glass::ObjModel model = glass::load_obj(obj);
  ASSERT_EQ(model.materials.size(), 2u);
  const glass::ObjMaterial& red = model.materials[0];
  const fs::path lib = obj.parent_path() / "lib";
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(red.diffuse, vec3(0.8f, 0.1f, 0.05f));  // as written: no sRGB decoding
  EXPECT_EQ(red.specular, vec3(0.5f));
  EXPECT_EQ(red.shininess, 64.0f);
  EXPECT_EQ(red.diffuse_map, lib / "tex/red.png");
  EXPECT_EQ(red.normal_map, lib / "tex/red_normal.png");
  EXPECT_EQ(red.bump_map, lib / "red_height.png");  // the -bm option is not part of the name
  const glass::ObjMaterial& blue = model.materials[1];
  EXPECT_EQ(blue.bump_map, lib / "blue_height.png");
  EXPECT_TRUE(blue.diffuse_map.empty());
  EXPECT_EQ(blue.specular, vec3(0));
  // One mesh per material used, ascending: none (−1), red (0), blue (1).
  ASSERT_EQ(model.meshes.size(), 3u);
  EXPECT_EQ(model.meshes[0].material, -1);
  EXPECT_EQ(model.meshes[1].material, 0);
  EXPECT_EQ(model.meshes[2].material, 1);
  EXPECT_EQ(model.meshes[0].mesh.indices.size(), 3u);
  EXPECT_EQ(model.meshes[1].mesh.indices.size(), 6u);
  EXPECT_EQ(model.meshes[2].mesh.indices.size(), 3u);
  EXPECT_EQ(model.meshes[1].mesh.vertices.size(), 4u);
  for (const glass::ObjMesh& part : model.meshes) {
    EXPECT_TRUE(part.has_uvs);
    expect_well_formed(part.mesh);
  }
}

TEST(Obj, DegenerateFacesGiveNoNanNormals) {
  // A sliver with all three corners on a line, and a proper triangle sharing none of them.
  const glass::Mesh m = glass::load_obj(write("degenerate.obj",
                                              "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 0 5\nv 1 0 5\nv 0 1 5\n"
                                              "f 1 2 3\nf 4 5 6\n"))
                            .meshes[0]
                            .mesh;
  expect_well_formed(m);
  EXPECT_EQ(m.vertices[0].normal, vec3(0, 0, 1));
  EXPECT_EQ(m.vertices[3].normal, vec3(0, 0, 1));
}

TEST(ObjErrors, AMissingFileIsNamed) {
  const fs::path p = glass::testing::output_dir() / "obj" / "no_such_file.obj";
  EXPECT_NE(error_of(p).find(p.string()), std::string::npos) << error_of(p);
}

TEST(ObjErrors, AnIndexOutOfRangeNamesFileAndLine) {
  const fs::path p = write("out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\nv 1 1 1\n");
  EXPECT_NE(error_of(p).find(p.string() + ":4:"), std::string::npos) << error_of(p);
  EXPECT_NE(error_of(p).find("index 4"), std::string::npos) << error_of(p);
  const fs::path neg = write("out_of_range_neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  EXPECT_NE(error_of(neg).find(neg.string() + ":4:"), std::string::npos) << error_of(neg);
  const fs::path vn = write("out_of_range_vn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n");
  EXPECT_NE(error_of(vn).find(vn.string() + ":5: normal index 2"), std::string::npos) << error_of(vn);
  const fs::path zero = write("zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_NE(error_of(zero).find(zero.string() + ":4:"), std::string::npos) << error_of(zero);
}

TEST(ObjErrors, MalformedLinesNameFileAndLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"bad_number.obj", tri + "v 1 two 3\nf 1 2 3\n"},
           {"short_vertex.obj", tri + "v 1 2\nf 1 2 3\n"},
           {"short_face.obj", tri + "f 1 2\nf 1 2 3\n"},
           {"bad_corner.obj", tri + "f 1/ 2 3\n"},
           {"nan_position.obj", tri + "v nan 0 0\nf 1 2 3\n"},
           {"inf_position.obj", tri + "v 0 inf 0\nf 1 2 3\n"},
       }) {
    const fs::path p = write(name, text);
    EXPECT_NE(error_of(p).find(p.string() + ":4:"), std::string::npos) << name << ": " << error_of(p);
  }
}

// A normal of zero length is no normal (real files have them: assimp's spider.obj): the corners
// that use it get the computed normal, with a warning at its line; the others keep theirs.
TEST(Obj, AZeroLengthNormalIsReplacedByTheComputedOneWithAWarning) {
  const fs::path p = write("zero_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 0 0 -1\nf 1//1 2//1 3//2\n");
  const glass::ObjModel m = glass::load_obj(p);
  ASSERT_EQ(m.meshes.size(), 1u);
  const glass::Mesh& mesh = m.meshes[0].mesh;
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.vertices[0].normal, glm::vec3(0, 0, 1));  // the face's, computed
  EXPECT_EQ(mesh.vertices[1].normal, glm::vec3(0, 0, 1));
  EXPECT_EQ(mesh.vertices[2].normal, glm::vec3(0, 0, -1));  // the file's
  EXPECT_FALSE(m.meshes[0].has_normals);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0], p.string() + ":4: a normal of zero length; the corners that use it get the computed normal");
}

// tinyobjloader parses numbers itself: a mantissa of 400 digits overflows its double before the
// exponent brings it back, so "1000…0e-400" (exactly 1) becomes infinity there, and a normal
// (inf, 0, 0) normalised NaN (found by the obj fuzzer in CI). Such values are refused at their line.
TEST(ObjErrors, NumbersTinyobjloaderReadsAsInfinityAreRefusedAtTheirLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n", one = "1" + std::string(400, '0') + "e-400";
  for (const auto& [name, text, what] : std::vector<std::array<std::string, 3>>{
           {"long_normal.obj", tri + "vn " + one + " 0 0\nf 1//1 2//1 3//1\n", "normal (inf, 0, 0)"},
           {"long_position.obj", tri + "v 0 " + one + " 0\nf 1 2 3\n", "position (0, inf, 0)"},
           {"long_uv.obj", tri + "vt 0 " + one + "\nf 1/1 2/1 3/1\n", "texture coordinate (0, inf)"},
       }) {
    const fs::path p = write(name, text);
    EXPECT_NE(error_of(p).find(p.string() + ":4: tinyobjloader reads " + what + ": not finite"), std::string::npos)
        << name << ": " << error_of(p);
  }
}

// `v x y z r g b`: each vertex's colour (MeshVertex::color, alpha 1); a position without one is
// white, and a file without any has every vertex white (so render() draws it as before).
TEST(Obj, VertexColoursAreReadAndAPositionWithoutOneIsWhite) {
  const glass::ObjModel m = glass::load_obj(write("colours.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 0.5 0\nv 0 1 0\nf 1 2 3\n"));
  ASSERT_EQ(m.meshes.size(), 1u);
  const std::vector<glass::MeshVertex>& v = m.meshes[0].mesh.vertices;
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].color, glass::vec4(1, 0, 0, 1));
  EXPECT_EQ(v[1].color, glass::vec4(0, 0.5f, 0, 1));
  EXPECT_EQ(v[2].color, glass::vec4(1));
  const glass::ObjModel plain = glass::load_obj(write("no_colours.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  for (const glass::MeshVertex& w : plain.meshes[0].mesh.vertices) EXPECT_EQ(w.color, glass::vec4(1));
}

TEST(ObjErrors, ANegativeOrInfiniteVertexColourIsRefusedAtItsLine) {
  const fs::path negative = write("negative_colour.obj", "v 0 0 0\nv 1 0 0 0.5 -0.25 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(error_of(negative).find(negative.string() + ":2: vertex colour component 1 is -0.25 (a colour is finite and at least 0)"),
            std::string::npos)
      << error_of(negative);
  const std::string one = "1" + std::string(400, '0') + "e-400";  // infinity to tinyobjloader's parser
  const fs::path infinite = write("infinite_colour.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0 " + one + " 0 0\nf 1 2 3\n");
  EXPECT_NE(error_of(infinite).find(infinite.string() + ":3: tinyobjloader reads vertex colour (inf, 0, 0): not finite"),
            std::string::npos)
      << error_of(infinite);
}

TEST(ObjErrors, AFileWithoutFacesIsAnError) {
  // Decided: Glass draws triangles, and an OBJ with none is almost always truncated or wrong.
  const fs::path empty = write("empty.obj", "");
  EXPECT_NE(error_of(empty).find(empty.string() + ": no faces"), std::string::npos) << error_of(empty);
  const fs::path points = write("points_only.obj", "# vertices only\nv 0 0 0\nv 1 0 0\n");
  EXPECT_NE(error_of(points).find("no faces"), std::string::npos) << error_of(points);
}

TEST(ObjErrors, AMissingMtlFileIsAnErrorAtItsLine) {
  // Decided: an error, not tinyobjloader's silent default material.
  const fs::path p = write("missing_mtl.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nmtllib nowhere.mtl\nusemtl x\nf 1 2 3\n");
  EXPECT_NE(error_of(p).find(p.string() + ":4: cannot open MTL file 'nowhere.mtl'"), std::string::npos)
      << error_of(p);
}

TEST(ObjErrors, AnUnknownMaterialIsAnErrorAtItsLine) {
  write("known.mtl", "newmtl known\nKd 1 1 1\n");
  const fs::path p = write("unknown_material.obj", "mtllib known.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl other\nf 1 2 3\n");
  EXPECT_NE(error_of(p).find(p.string() + ":5: usemtl 'other'"), std::string::npos) << error_of(p);
}

TEST(ObjWarnings, LinesAndPointsAreSkippedWithAWarning) {
  const glass::ObjModel model =
      glass::load_obj(write("with_lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nf 1 2 3\n"));
  EXPECT_EQ(model.meshes[0].mesh.indices.size(), 3u);
  ASSERT_FALSE(model.warnings.empty());
  EXPECT_NE(model.warnings[0].find("with_lines.obj:4:"), std::string::npos) << model.warnings[0];
}

}  // namespace
