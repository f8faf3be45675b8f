// rasterizer/geometry/mikktspace: the MikkTSpace-compatible generator (mikktspace.hpp). Hand-computed
// frames, its agreement with the lecture method on smooth meshes, mirrored uv islands, per-corner
// agreement with the reference implementation's output (tables below), every degenerate case,
// and determinism.


#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::Mesh;
using glass::MeshVertex;
using glass::TangentReport;
using glass::vec2;
using glass::vec3;
using glass::vec4;

constexpr double kPi = 3.14159265358979323846;


using glass::testing::well_formed_frames;

void expect_counts(const TangentReport& r, std::size_t degenerate, std::size_t fallback, std::size_t split) {
  EXPECT_EQ(r.degenerate_triangles, degenerate);
  EXPECT_EQ(r.fallback_vertices, fallback);
  EXPECT_EQ(r.split_vertices, split);
}

// Appends a triangle with its own three vertices.
void add_triangle(Mesh& m, const vec3 (&p)[3], const vec2 (&uv)[3], const vec3 (&n)[3]) {
  for (int k = 0; k < 3; ++k) {
    m.indices.push_back(std::uint32_t(m.vertices.size()));
    m.vertices.push_back({p[k], n[k], uv[k], vec4(0)});
  }
}
void add_triangle(Mesh& m, const vec3 (&p)[3], const vec2 (&uv)[3], vec3 n = vec3(0, 0, 1)) {
  add_triangle(m, p, uv, {n, n, n});
}

// The angle between two directions, in double.
double angle_between(vec3 a, vec3 b) {
  const double d = (double(a.x) * b.x + double(a.y) * b.y + double(a.z) * b.z) /
                   (std::sqrt(double(a.x) * a.x + double(a.y) * a.y + double(a.z) * a.z) *
                    std::sqrt(double(b.x) * b.x + double(b.y) * b.y + double(b.z) * b.z));
  return std::acos(std::clamp(d, -1.0, 1.0));
}

// Twice the signed uv area of triangle f (as the mesh is now), whose sign is the handedness.
float uv_area(const Mesh& m, std::size_t f) {
  const vec2 a = m.vertices[m.indices[3 * f]].uv, b = m.vertices[m.indices[3 * f + 1]].uv,
             c = m.vertices[m.indices[3 * f + 2]].uv;
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// One vertex per corner: the same surface, unwelded.
Mesh unwelded(const Mesh& m) {
  Mesh u;
  for (std::uint32_t i : m.indices) {
    u.indices.push_back(std::uint32_t(u.vertices.size()));
    u.vertices.push_back(m.vertices[i]);
  }
  return u;
}

// A fixed linear congruential generator (Numerical Recipes' constants): the same numbers on every
// platform and standard library, unlike <random>'s distributions. next() is in [0, 1).
struct Lcg {
  std::uint32_t state;
  float next() {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24);
  }
  float signed_next() { return 2.0f * next() - 1.0f; }  // [−1, 1)
};

// Random triangles over 12 shared vertices: mixed orientations, non-manifold edges, bowties,
// repeated corners (position-degenerate), normals leaning towards +z.
Mesh soup_mesh() {
  Lcg r{12345u};
  Mesh m;
  for (int i = 0; i < 12; ++i) {
    MeshVertex v{};
    v.position.x = r.signed_next();
    v.position.y = r.signed_next();
    v.position.z = r.signed_next();
    v.normal = glm::normalize(v.position + vec3(0, 0, 2.5f));
    v.uv.x = r.signed_next();
    v.uv.y = r.signed_next();
    m.vertices.push_back(v);
  }
  for (int i = 0; i < 90; ++i) m.indices.push_back(std::uint32_t(r.next() * 12.0f));
  return m;
}

// A coarse torus, positions and uvs jittered, u mirrored about 0.5 (so two islands of opposite
// handedness meet along two rings of vertices).
Mesh jittered_mirrored_torus() {
  Lcg r{777u};
  Mesh m = glass::make_torus(1.0f, 0.35f, 6, 4);
  for (MeshVertex& v : m.vertices) {
    v.position.x += 0.02f * r.signed_next();
    v.position.y += 0.02f * r.signed_next();
    v.position.z += 0.02f * r.signed_next();
    v.uv.x = std::abs(v.uv.x - 0.5f) + 0.01f * r.signed_next();
    v.uv.y += 0.01f * r.signed_next();
  }
  return m;
}

// The reference's output for soup_mesh() and jittered_mirrored_torus(), per corner (tangent.xyz,
// sign), as written by the reference implementation's setTSpaceBasic: data only, no reference
// code. Made with the npm package mikktspace 1.1.1 (the gltf-rs Rust port of Mikkelsen's
// mikktspace.c, built to WebAssembly), fed these meshes unindexed, normals through unit_normal.
// (1, 0, 0, −1) is the reference's default for a corner it gives no tangent.
const float kSoupReference[][4] = {
    {0.521447659f, 0.787162423f, -0.329344183f, -1.0f}, {0.0488190576f, 0.997993767f, 0.040311262f, -1.0f},
    {0.952178419f, -0.0142553244f, -0.305209756f, -1.0f}, {0.445454031f, -0.885793328f, 0.130157039f, -1.0f},
    {0.95204103f, -0.0275695417f, -0.304725796f, -1.0f}, {0.914517462f, -0.186754137f, -0.358860373f, -1.0f},
    {0.521447659f, 0.787162423f, -0.329344183f, -1.0f}, {0.806880593f, -0.496244043f, 0.320445836f, 1.0f},
    {0.806880593f, -0.496244043f, 0.320445836f, 1.0f}, {0.502430499f, -0.827002347f, 0.252251595f, -1.0f},
    {0.445454031f, -0.885793328f, 0.130157039f, -1.0f}, {0.914517462f, -0.186754137f, -0.358860373f, -1.0f},
    {0.666789651f, 0.744433582f, -0.0347896218f, 1.0f}, {0.528057575f, 0.826085746f, -0.196818575f, 1.0f},
    {0.593139112f, 0.709478855f, 0.380559981f, 1.0f}, {-0.963059366f, 0.047637403f, -0.265042126f, 1.0f},
    {-0.918550372f, 0.150190905f, 0.365660906f, 1.0f}, {-0.988494933f, 0.0661668777f, -0.136014208f, 1.0f},
    {0.806880593f, -0.496244043f, 0.320445836f, 1.0f}, {0.521447659f, 0.787162423f, -0.329344183f, -1.0f},
    {0.806880593f, -0.496244043f, 0.320445836f, 1.0f}, {0.528057516f, 0.826085746f, -0.19681859f, 1.0f},
    {0.593139052f, 0.709478796f, 0.380559981f, 1.0f}, {0.666789651f, 0.744433582f, -0.0347896181f, 1.0f},
    {0.240320712f, 0.943931997f, 0.226358652f, -1.0f}, {0.0488190576f, 0.997993767f, 0.040311262f, -1.0f},
    {0.521447659f, 0.787162423f, -0.329344183f, -1.0f}, {0.806880593f, -0.496244043f, 0.320445836f, 1.0f},
    {0.806880593f, -0.496244043f, 0.320445836f, 1.0f}, {0.445454031f, -0.885793328f, 0.130157039f, -1.0f},
    {0.240320712f, 0.943931997f, 0.226358652f, -1.0f}, {0.240320712f, 0.943931997f, 0.226358652f, -1.0f},
    {0.445454031f, -0.885793328f, 0.130157039f, -1.0f}, {-0.131977186f, 0.92527312f, 0.355600357f, 1.0f},
    {-0.0632974505f, 0.984117985f, -0.16584748f, 1.0f}, {-0.0493530333f, 0.998714387f, -0.011569188f, 1.0f},
    {0.830743611f, -0.556468964f, -0.0144007187f, 1.0f}, {0.806880593f, -0.496244043f, 0.320445836f, 1.0f},
    {0.782044232f, -0.578451455f, -0.231949478f, 1.0f}, {0.878998339f, -0.352837473f, -0.320729971f, -1.0f},
    {0.89877522f, -0.330543041f, 0.288000762f, -1.0f}, {0.922743499f, -0.3854101f, -0.00190577668f, -1.0f},
    {-0.983052015f, -0.153598651f, -0.100081168f, -1.0f}, {-0.913992405f, -0.0854508951f, 0.396630883f, -1.0f},
    {-0.967413962f, -0.195731699f, -0.160621449f, -1.0f}, {0.952178419f, -0.0142553244f, -0.305209756f, -1.0f},
    {0.445454031f, -0.885793328f, 0.130157039f, -1.0f}, {0.952178419f, -0.0142553244f, -0.305209756f, -1.0f},
    {-0.110723153f, 0.979021609f, -0.171046734f, -1.0f}, {-0.154549822f, 0.923406065f, 0.351333857f, -1.0f},
    {-0.0266110338f, 0.988686025f, -0.147619978f, -1.0f}, {-0.988494933f, 0.0661668852f, -0.136014208f, -1.0f},
    {-0.918550372f, 0.150190905f, 0.365660906f, -1.0f}, {-0.963059366f, 0.0476374105f, -0.265042126f, -1.0f},
    {0.730698764f, -0.648572981f, -0.213148981f, -1.0f}, {0.736869156f, -0.589375436f, 0.331150174f, -1.0f},
    {0.721062005f, -0.680850804f, 0.128498256f, -1.0f}, {1.0f, 0.0f, 0.0f, -1.0f},
    {0.240320712f, 0.943931997f, 0.226358652f, -1.0f}, {1.0f, 0.0f, 0.0f, -1.0f},
    {0.195286512f, 0.956726193f, -0.215727106f, 1.0f}, {0.287519693f, 0.953645587f, 0.0888397619f, 1.0f},
    {0.26433453f, 0.878415763f, 0.398136884f, 1.0f}, {-0.976611376f, 0.155217737f, -0.148787186f, 1.0f},
    {-0.979197979f, 0.0204513837f, -0.201873854f, 1.0f}, {-0.999656439f, -0.0108246896f, -0.023873724f, 1.0f},
    {-0.905274749f, 0.245391771f, 0.346786052f, -1.0f}, {-0.950141847f, 0.248030007f, -0.188975111f, -1.0f},
    {-0.972346842f, 0.177466258f, -0.151814044f, -1.0f}, {0.966306984f, 0.0157006588f, 0.256913275f, -1.0f},
    {0.950810611f, -0.0637902394f, -0.303133965f, -1.0f}, {0.947998941f, -0.0733451322f, -0.309707165f, -1.0f},
    {-0.445011228f, -0.88547653f, 0.133777529f, 1.0f}, {-0.7276299f, -0.567428946f, 0.385459274f, 1.0f},
    {-0.379720122f, -0.91896826f, -0.106347643f, 1.0f}, {-0.68499738f, 0.646571875f, -0.33574301f, -1.0f},
    {-0.631109774f, 0.663986802f, 0.401026189f, -1.0f}, {-0.735321701f, 0.651013553f, -0.188370287f, -1.0f},
    {-0.445011228f, -0.88547653f, 0.133777529f, 1.0f}, {-0.445011228f, -0.88547653f, 0.133777529f, 1.0f},
    {0.521447659f, 0.787162423f, -0.329344183f, -1.0f}, {0.521447659f, 0.787162423f, -0.329344183f, -1.0f},
    {0.0488190576f, 0.997993767f, 0.040311262f, -1.0f}, {0.521447659f, 0.787162423f, -0.329344183f, -1.0f},
    {0.888069391f, 0.374749392f, 0.266262352f, 1.0f}, {0.889364839f, 0.438352078f, -0.129913568f, 1.0f},
    {0.876388609f, 0.381488889f, -0.293954521f, 1.0f}, {-0.741303921f, -0.667863727f, 0.066533193f, 1.0f},
    {-0.733453453f, -0.679553032f, 0.0159279257f, 1.0f}, {-0.688427806f, -0.694934189f, -0.207685992f, 1.0f},
};
const float kTorusReference[][4] = {
    {-0.999995053f, -0.00313852169f, 0.0f, -1.0f}, {-0.499990612f, 0.00611059461f, 0.866009295f, -1.0f},
    {-0.493062228f, 0.0f, 0.869993985f, -1.0f}, {-0.999995053f, -0.00313852169f, 0.0f, -1.0f},
    {-0.493062228f, 0.0f, 0.869993985f, -1.0f}, {-0.863348722f, 0.0f, 0.504607677f, -1.0f},
    {-0.499990612f, 0.00611059461f, 0.866009295f, -1.0f}, {0.499997169f, 0.00336554227f, 0.866020501f, -1.0f},
    {0.465315729f, 0.0f, 0.88514477f, -1.0f}, {-0.499990612f, 0.00611059461f, 0.866009295f, -1.0f},
    {0.465315729f, 0.0f, 0.88514477f, -1.0f}, {-0.493062228f, 0.0f, 0.869993985f, -1.0f},
    {0.499997169f, 0.00336554227f, 0.866020501f, -1.0f}, {0.999948263f, 0.0101703033f, 0.0f, -1.0f},
    {0.851006448f, 0.0f, 0.525155246f, -1.0f}, {0.499997169f, 0.00336554227f, 0.866020501f, -1.0f},
    {0.851006448f, 0.0f, 0.525155246f, -1.0f}, {0.465315729f, 0.0f, 0.88514477f, -1.0f},
    {-0.999921858f, 0.0125045199f, 0.0f, 1.0f}, {-0.499936312f, 0.0159678739f, 0.865915f, 1.0f},
    {-0.480436891f, 0.0f, 0.8770293f, 1.0f}, {-0.999921858f, 0.0125045199f, 0.0f, 1.0f},
    {-0.480436891f, 0.0f, 0.8770293f, 1.0f}, {-0.870311797f, 0.0f, 0.49250114f, 1.0f},
    {-0.499936312f, 0.0159678739f, 0.865915f, 1.0f}, {0.499987751f, -0.00699951546f, 0.866004169f, 1.0f},
    {0.511496902f, 0.0f, 0.859285176f, 1.0f}, {-0.499936312f, 0.0159678739f, 0.865915f, 1.0f},
    {0.511496902f, 0.0f, 0.859285176f, 1.0f}, {-0.480436891f, 0.0f, 0.8770293f, 1.0f},
    {0.499987751f, -0.00699951546f, 0.866004169f, 1.0f}, {0.999996126f, -0.00278876442f, 0.0f, 1.0f},
    {0.865821064f, 0.0f, 0.500353754f, 1.0f}, {0.499987751f, -0.00699951546f, 0.866004169f, 1.0f},
    {0.865821064f, 0.0f, 0.500353754f, 1.0f}, {0.511496902f, 0.0f, 0.859285176f, 1.0f},
    {-0.863348722f, 0.0f, 0.504607677f, -1.0f}, {-0.493062228f, 0.0f, 0.869993985f, -1.0f},
    {-0.499943078f, -0.0150879389f, 0.865926862f, -1.0f}, {-0.863348722f, 0.0f, 0.504607677f, -1.0f},
    {-0.499943078f, -0.0150879389f, 0.865926862f, -1.0f}, {-0.999941707f, -0.0107953362f, 0.0f, -1.0f},
    {-0.493062228f, 0.0f, 0.869993985f, -1.0f}, {0.465315729f, 0.0f, 0.88514477f, -1.0f},
    {0.499962747f, -0.0122104827f, 0.865960777f, -1.0f}, {-0.493062228f, 0.0f, 0.869993985f, -1.0f},
    {0.499962747f, -0.0122104827f, 0.865960777f, -1.0f}, {-0.499943078f, -0.0150879389f, 0.865926862f, -1.0f},
    {0.465315729f, 0.0f, 0.88514477f, -1.0f}, {0.851006448f, 0.0f, 0.525155246f, -1.0f},
    {0.999149323f, 0.0412403196f, 0.0f, -1.0f}, {0.465315729f, 0.0f, 0.88514477f, -1.0f},
    {0.999149323f, 0.0412403196f, 0.0f, -1.0f}, {0.499962747f, -0.0122104827f, 0.865960777f, -1.0f},
    {-0.870311797f, 0.0f, 0.49250114f, 1.0f}, {-0.480436891f, 0.0f, 0.8770293f, 1.0f},
    {-0.499980927f, -0.00874506123f, 0.865992308f, 1.0f}, {-0.870311797f, 0.0f, 0.49250114f, 1.0f},
    {-0.499980927f, -0.00874506123f, 0.865992308f, 1.0f}, {-0.999945641f, -0.0104216607f, 0.0f, 1.0f},
    {-0.480436891f, 0.0f, 0.8770293f, 1.0f}, {0.511496902f, 0.0f, 0.859285176f, 1.0f},
    {0.499910921f, 0.0188813582f, 0.865871012f, 1.0f}, {-0.480436891f, 0.0f, 0.8770293f, 1.0f},
    {0.499910921f, 0.0188813582f, 0.865871012f, 1.0f}, {-0.499980927f, -0.00874506123f, 0.865992308f, 1.0f},
    {0.511496902f, 0.0f, 0.859285176f, 1.0f}, {0.865821064f, 0.0f, 0.500353754f, 1.0f},
    {0.99997288f, 0.0073566623f, 0.0f, 1.0f}, {0.511496902f, 0.0f, 0.859285176f, 1.0f},
    {0.99997288f, 0.0073566623f, 0.0f, 1.0f}, {0.499910921f, 0.0188813582f, 0.865871012f, 1.0f},
    {-0.999941707f, -0.0107953362f, 0.0f, -1.0f}, {-0.499943078f, -0.0150879389f, 0.865926862f, -1.0f},
    {-0.514599621f, 0.0f, 0.857430577f, -1.0f}, {-0.999941707f, -0.0107953362f, 0.0f, -1.0f},
    {-0.514599621f, 0.0f, 0.857430577f, -1.0f}, {-0.867314577f, 0.0f, 0.497760326f, -1.0f},
    {-0.499943078f, -0.0150879389f, 0.865926862f, -1.0f}, {0.499962747f, -0.0122104827f, 0.865960777f, -1.0f},
    {0.499087155f, 0.0f, 0.866551816f, -1.0f}, {-0.499943078f, -0.0150879389f, 0.865926862f, -1.0f},
    {0.499087155f, 0.0f, 0.866551816f, -1.0f}, {-0.514599621f, 0.0f, 0.857430577f, -1.0f},
    {0.499962747f, -0.0122104827f, 0.865960777f, -1.0f}, {0.999149323f, 0.0412403196f, 0.0f, -1.0f},
    {0.873669028f, 0.0f, 0.486520678f, -1.0f}, {0.499962747f, -0.0122104827f, 0.865960777f, -1.0f},
    {0.873669028f, 0.0f, 0.486520678f, -1.0f}, {0.499087155f, 0.0f, 0.866551816f, -1.0f},
    {-0.999945641f, -0.0104216607f, 0.0f, 1.0f}, {-0.499980927f, -0.00874506123f, 0.865992308f, 1.0f},
    {-0.493388921f, 0.0f, 0.869808853f, 1.0f}, {-0.999945641f, -0.0104216607f, 0.0f, 1.0f},
    {-0.493388921f, 0.0f, 0.869808853f, 1.0f}, {-0.862575531f, 0.0f, 0.505928218f, 1.0f},
    {-0.499980927f, -0.00874506123f, 0.865992308f, 1.0f}, {0.499910921f, 0.0188813582f, 0.865871012f, 1.0f},
    {0.498787671f, 0.0f, 0.866724193f, 1.0f}, {-0.499980927f, -0.00874506123f, 0.865992308f, 1.0f},
    {0.498787671f, 0.0f, 0.866724193f, 1.0f}, {-0.493388921f, 0.0f, 0.869808853f, 1.0f},
    {0.499910921f, 0.0188813582f, 0.865871012f, 1.0f}, {0.99997288f, 0.0073566623f, 0.0f, 1.0f},
    {0.871054411f, 0.0f, 0.491186529f, 1.0f}, {0.499910921f, 0.0188813582f, 0.865871012f, 1.0f},
    {0.871054411f, 0.0f, 0.491186529f, 1.0f}, {0.498787671f, 0.0f, 0.866724193f, 1.0f},
    {-0.867314577f, 0.0f, 0.497760326f, -1.0f}, {-0.514599621f, 0.0f, 0.857430577f, -1.0f},
    {-0.499990225f, 0.0062520355f, 0.86600852f, -1.0f}, {-0.867314577f, 0.0f, 0.497760326f, -1.0f},
    {-0.499990225f, 0.0062520355f, 0.86600852f, -1.0f}, {-0.999792576f, -0.0203663055f, 0.0f, -1.0f},
    {-0.514599621f, 0.0f, 0.857430577f, -1.0f}, {0.499087155f, 0.0f, 0.866551816f, -1.0f},
    {0.499958128f, 0.0129428832f, 0.865952909f, -1.0f}, {-0.514599621f, 0.0f, 0.857430577f, -1.0f},
    {0.499958128f, 0.0129428832f, 0.865952909f, -1.0f}, {-0.499990225f, 0.0062520355f, 0.86600852f, -1.0f},
    {0.499087155f, 0.0f, 0.866551816f, -1.0f}, {0.873669028f, 0.0f, 0.486520678f, -1.0f},
    {0.99996078f, -0.00885052234f, 0.0f, -1.0f}, {0.499087155f, 0.0f, 0.866551816f, -1.0f},
    {0.99996078f, -0.00885052234f, 0.0f, -1.0f}, {0.499958128f, 0.0129428832f, 0.865952909f, -1.0f},
    {-0.862575531f, 0.0f, 0.505928218f, 1.0f}, {-0.493388921f, 0.0f, 0.869808853f, 1.0f},
    {-0.499973446f, 0.0103013227f, 0.865979433f, 1.0f}, {-0.862575531f, 0.0f, 0.505928218f, 1.0f},
    {-0.499973446f, 0.0103013227f, 0.865979433f, 1.0f}, {-0.999928296f, 0.0119794831f, 0.0f, 1.0f},
    {-0.493388921f, 0.0f, 0.869808853f, 1.0f}, {0.498787671f, 0.0f, 0.866724193f, 1.0f},
    {0.499965966f, -0.0116577502f, 0.865966499f, 1.0f}, {-0.493388921f, 0.0f, 0.869808853f, 1.0f},
    {0.499965966f, -0.0116577502f, 0.865966499f, 1.0f}, {-0.499973446f, 0.0103013227f, 0.865979433f, 1.0f},
    {0.498787671f, 0.0f, 0.866724193f, 1.0f}, {0.871054411f, 0.0f, 0.491186529f, 1.0f},
    {0.99999994f, 0.00039762372f, 0.0f, 1.0f}, {0.498787671f, 0.0f, 0.866724193f, 1.0f},
    {0.99999994f, 0.00039762372f, 0.0f, 1.0f}, {0.499965966f, -0.0116577502f, 0.865966499f, 1.0f},
};

// --- Hand-computed frames -------------------------------------------------------------------

TEST(MikkTSpace, PlaneTangentsAlongPlusX) {
  Mesh m = glass::make_plane(3, 2, 2.0f);
  const std::size_t count = m.vertices.size();
  expect_counts(glass::generate_tangents_mikktspace(m), 0, 0, 0);
  EXPECT_EQ(m.vertices.size(), count);
  EXPECT_TRUE(well_formed_frames(m));
  for (const MeshVertex& v : m.vertices) {
    EXPECT_LT(glm::length(vec3(v.tangent) - vec3(1, 0, 0)), 1e-6f);  // +u is +x
    EXPECT_EQ(v.tangent.w, 1.0f);                                   // right-handed: B = +v = −z
  }
}

TEST(MikkTSpace, CubeFacesTangentsAlongTheirRight) {
  Mesh m = glass::make_cube();
  expect_counts(glass::generate_tangents_mikktspace(m), 0, 0, 0);
  EXPECT_TRUE(well_formed_frames(m));
  for (std::size_t f = 0; f < 6; ++f) {
    // Vertex 4f has uv (0, 0), vertex 4f + 1 uv (1, 0).
    const vec3 right = glm::normalize(m.vertices[4 * f + 1].position - m.vertices[4 * f].position);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_LT(glm::length(vec3(m.vertices[4 * f + k].tangent) - right), 1e-6f) << f << " " << k;
      EXPECT_EQ(m.vertices[4 * f + k].tangent.w, 1.0f) << f << " " << k;
    }
  }
}

// Angle weighting, by hand. Vertex O = (0,0,0), normal +z, in two triangles sharing the edge O–A:
// (O, A, B) with angle 90° at O and (O, C, A) with angle 30° at O; O and A share their uvs, B and C
// are mapped so the two triangles' +u differ. MikkTSpace's tangent at O is
// normalize(π/2 · T1/|T1| + π/6 · T2/|T2|) (T from triangle_tangents, already in the plane ⟂ +z);
// an unweighted mean of the unit tangents, or the lecture's sum of unnormalised T, differs by
// more than 0.1 rad here, so the test tells them apart.
TEST(MikkTSpace, AngleWeightedByHand) {
  const vec3 o(0, 0, 0), a(1, 0, 0), b(0, 1, 0), c(float(std::cos(kPi / 6)), float(-std::sin(kPi / 6)), 0);
  const vec2 uo(0, 0), ua(1, 0.5f), ub(-0.5f, 1), uc(1.2f, 0.4f);  // uv areas 1.25 and 0.2, both > 0
  Mesh m;
  for (const auto& [p, uv] : {std::pair{o, uo}, {a, ua}, {b, ub}, {c, uc}})
    m.vertices.push_back({p, {0, 0, 1}, uv, vec4(0)});
  m.indices = {0, 1, 2, 0, 3, 1};
  const glass::TriangleTangents t1 = glass::triangle_tangents(o, a, b, uo, ua, ub);
  const glass::TriangleTangents t2 = glass::triangle_tangents(o, c, a, uo, uc, ua);
  const vec3 u1 = glm::normalize(t1.tangent), u2 = glm::normalize(t2.tangent);
  const vec3 weighted = glm::normalize(float(kPi / 2) * u1 + float(kPi / 6) * u2);
  ASSERT_GT(angle_between(weighted, u1 + u2), 0.1);                  // not the plain mean
  ASSERT_GT(angle_between(weighted, t1.tangent + t2.tangent), 0.1);  // not the lecture's sum
  expect_counts(glass::generate_tangents_mikktspace(m), 0, 0, 0);
  EXPECT_TRUE(well_formed_frames(m));
  EXPECT_LT(angle_between(vec3(m.vertices[0].tangent), weighted), 1e-6);
  EXPECT_EQ(m.vertices[0].tangent.w, 1.0f);
  // B and C are in one triangle each: their own tangents, exactly as the triangle gives them.
  EXPECT_LT(angle_between(vec3(m.vertices[2].tangent), u1), 1e-6);
  EXPECT_LT(angle_between(vec3(m.vertices[3].tangent), u2), 1e-6);
}

// --- Against the lecture method and the reference ------------------------------------------

// The two methods differ in their weights (angles against the lecture's unnormalised sums) and in
// the final Gram-Schmidt, so they agree closely only where neighbouring triangles' tangents nearly
// agree. Measured (Release, g++ 12): torus 2.04e-3 rad; sphere 0.0318 rad at the pole rings, where
// the triangles' chords spread most, and 0.0080 rad elsewhere (|y| < 0.9).
TEST(MikkTSpace, AgreesWithTheLectureMethodOnSmoothMeshes) {
  struct Case {
    const char* name;
    Mesh mesh;
    double max_angle, max_angle_off_poles;
  };
  for (const Case& c : {Case{"torus", glass::make_torus(), 3e-3, 3e-3},
                        Case{"sphere", glass::make_uv_sphere(32, 16), 0.04, 0.01}}) {
    SCOPED_TRACE(c.name);
    Mesh mikk = c.mesh, lecture = c.mesh;
    const TangentReport r = glass::generate_tangents_mikktspace(mikk);
    const TangentReport l = glass::generate_tangents(lecture);
    EXPECT_EQ(r.split_vertices, 0u);
    EXPECT_EQ(r.degenerate_triangles, 0u);
    EXPECT_EQ(r.fallback_vertices, l.fallback_vertices);  // the sphere's two unused pole vertices
    ASSERT_EQ(mikk.vertices.size(), lecture.vertices.size());
    EXPECT_TRUE(well_formed_frames(mikk));
    double worst = 0, worst_off_poles = 0;
    for (std::size_t v = 0; v < mikk.vertices.size(); ++v) {
      const double angle = angle_between(vec3(mikk.vertices[v].tangent), vec3(lecture.vertices[v].tangent));
      worst = std::max(worst, angle);
      if (std::abs(mikk.vertices[v].position.y) < 0.9f) worst_off_poles = std::max(worst_off_poles, angle);
      EXPECT_EQ(mikk.vertices[v].tangent.w, lecture.vertices[v].tangent.w) << v;
    }
    EXPECT_LT(worst, c.max_angle);
    EXPECT_LT(worst_off_poles, c.max_angle_off_poles);
    RecordProperty(std::string(c.name) + "_max_angle_vs_lecture", std::to_string(worst));
  }
}

// Per corner, against the reference's own output: angle within 1e-5 rad (measured: 3.5e-7 on the
// soup, 8.2e-8 on the torus; float rounding and Glass's final re-projection) and the same sign.
// Corners where the reference writes its default (1, 0, 0, −1), i.e. it has no tangent for them,
// are where Glass deliberately differs (mikktspace.hpp): there Glass must still be well formed.
void expect_matches_reference(Mesh m, const float (*reference)[4], std::size_t corners, std::size_t defaults,
                              const TangentReport& expected) {
  ASSERT_EQ(m.indices.size(), corners);
  const TangentReport r = glass::generate_tangents_mikktspace(m);
  expect_counts(r, expected.degenerate_triangles, expected.fallback_vertices, expected.split_vertices);
  EXPECT_TRUE(well_formed_frames(m));
  std::size_t skipped = 0;
  double worst = 0;
  for (std::size_t c = 0; c < corners; ++c) {
    const vec4 ref(reference[c][0], reference[c][1], reference[c][2], reference[c][3]);
    if (ref == vec4(1, 0, 0, -1)) {
      ++skipped;
      continue;
    }
    const vec4 t = m.vertices[m.indices[c]].tangent;
    const double angle = angle_between(vec3(t), vec3(ref));
    worst = std::max(worst, angle);
    EXPECT_LT(angle, 1e-5) << "corner " << c;
    EXPECT_EQ(t.w, ref.w) << "corner " << c;
  }
  EXPECT_EQ(skipped, defaults);
  ::testing::Test::RecordProperty("max_angle_vs_reference", std::to_string(worst));
}

TEST(MikkTSpace, MatchesTheReferenceOnASoupOfTriangles) {
  // 30 triangles: 8 with a repeated corner (degenerate); the reference gives 2 corners no tangent.
  // Nearly every corner is its own group (the soup is barely connected), hence 50 splits.
  expect_matches_reference(soup_mesh(), kSoupReference, std::size(kSoupReference), 2, TangentReport{8, 1, 50});
}

TEST(MikkTSpace, MatchesTheReferenceOnAJitteredMirroredTorus) {
  expect_matches_reference(jittered_mirrored_torus(), kTorusReference, std::size(kTorusReference), 0,
                           TangentReport{0, 0, 5});
}

// MikkTSpace welds corners with equal position, normal and uv itself: the same sphere given one
// vertex per corner gets the same tangent at every corner, bit for bit.
TEST(MikkTSpace, WeldsEqualCorners) {
  Mesh indexed = glass::make_uv_sphere(16, 8), soup = unwelded(indexed);
  glass::generate_tangents_mikktspace(indexed);
  expect_counts(glass::generate_tangents_mikktspace(soup), 0, 0, 0);
  ASSERT_EQ(indexed.indices.size(), soup.indices.size());
  for (std::size_t c = 0; c < indexed.indices.size(); ++c) {
    const vec4 a = indexed.vertices[indexed.indices[c]].tangent, b = soup.vertices[soup.indices[c]].tangent;
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "corner " << c;
  }
}

// The reference's subgroups. A closed fan of six right-handed triangles around V = vertex 0 whose
// uvs wind twice around V's (each triangle's uvs turn through 90° to 135°, its positions through
// about 60°): the second half (vertices 4 to 6) is the first half (1 to 3) with positions negated
// and the same uvs, so triangle i + 3's +u is exactly opposite triangle i's. All six are one
// group, whose plain sum is zero; but each triangle's subgroup leaves out the triangles whose
// projected os is exactly opposite its own (cosine −1 in float; here triangle 0's os is exactly
// (1, 0, 0)), so each corner at V gets a tangent of its own. Values checked against the
// reference's output, which agrees at all 18 corners.
TEST(MikkTSpace, SubgroupsLeaveOutExactOpposites) {
  Mesh m;
  const vec3 p[3] = {{1, 0, 0}, {0.5f, 1, 0}, {-0.5f, 1, 0}};
  const vec2 uv[3] = {{1, 0}, {-1, 1}, {-1, -1}};
  m.vertices.push_back({{0, 0, 0}, {0, 0, 1}, {0, 0}, vec4(0)});
  for (float sign : {1.0f, -1.0f})
    for (int i = 0; i < 3; ++i) m.vertices.push_back({sign * p[i], {0, 0, 1}, uv[i], vec4(0)});
  for (std::uint32_t i = 0; i < 6; ++i) m.indices.insert(m.indices.end(), {0u, 1 + i, 1 + (i + 1) % 6});
  expect_counts(glass::generate_tangents_mikktspace(m), 0, 0, 3);
  EXPECT_TRUE(well_formed_frames(m));
  const vec4 at_v[6] = {{1, 0, 0, 1}, {0, -1, 0, 1}, {-1, 0, 0, 1}, {-1, 0, 0, 1}, {0, 1, 0, 1}, {1, 0, 0, 1}};
  for (std::size_t f = 0; f < 6; ++f)
    EXPECT_LT(glm::length(m.vertices[m.indices[3 * f]].tangent - at_v[f]), 1e-6f) << "triangle " << f;
}

// --- Mirrored uv islands --------------------------------------------------------------------

// Two unit quads in z = 0 sharing the edge x = 1: the left one u = x, the right one u = 2 − x
// (mirrored), v = y on both; the edge's two vertices (uv (1, 0) and (1, 1)) shared.
//   3 ---- 2 ---- 5      triangles (0 1 2) (0 2 3) left, (1 4 5) (1 5 2) right
//   |      |      |      vertex 1: first used by the left triangle 0, so the right corners move;
//   0 ---- 1 ---- 4      vertex 2: first used by the left triangle 0 too, so again the right moves
Mesh mirrored_quads() {
  Mesh m;
  const vec3 p[6] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  const vec2 uv[6] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {0, 1}};
  for (int i = 0; i < 6; ++i) m.vertices.push_back({p[i], {0, 0, 1}, uv[i], vec4(0)});
  m.indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
  return m;
}

TEST(MikkTSpace, MirroredQuadsSplitTheSharedEdge) {
  Mesh m = mirrored_quads();
  expect_counts(glass::generate_tangents_mikktspace(m), 0, 0, 2);
  ASSERT_EQ(m.vertices.size(), 8u);
  EXPECT_TRUE(well_formed_frames(m));
  // Copies in vertex order: 6 copies vertex 1, 7 copies vertex 2; the first corner's result stays.
  EXPECT_EQ(m.vertices[6].position, vec3(1, 0, 0));
  EXPECT_EQ(m.vertices[7].position, vec3(1, 1, 0));
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 6, 4, 5, 6, 5, 7}));
  for (std::size_t c = 0; c < m.indices.size(); ++c) {
    const vec4 t = m.vertices[m.indices[c]].tangent, expected = c < 6 ? vec4(1, 0, 0, 1) : vec4(-1, 0, 0, -1);
    EXPECT_LT(glm::length(t - expected), 1e-6f) << "corner " << c;
    EXPECT_EQ(t.w, expected.w) << "corner " << c;
    // Both sides agree on B (+v = +y): the mirror is in u only.
    EXPECT_LT(glm::length(glass::bitangent(m.vertices[m.indices[c]].normal, t) - vec3(0, 1, 0)), 1e-6f);
  }
}

// A plane mirrored at x = 0 (u = |x|) and a torus mirrored at u = 0.5 (u = |u − 0.5|): every
// corner's sign is its triangle's handedness (the sign of its uv area), and exactly the vertices
// on the mirror line are split, once each (the plane: 5 rows; the torus: its 24 sides + 1).
TEST(MikkTSpace, MirroredMeshesSplitByHandedness) {
  Mesh plane = glass::make_plane(6, 4, 1.0f);
  for (MeshVertex& v : plane.vertices) v.uv.x = std::abs(v.position.x);
  Mesh torus = glass::make_torus();
  for (MeshVertex& v : torus.vertices) v.uv.x = std::abs(v.uv.x - 0.5f);
  for (auto& [name, m, splits] : {std::tuple{"plane", plane, 5u}, std::tuple{"torus", torus, 25u}}) {
    SCOPED_TRACE(name);
    const std::size_t count = m.vertices.size();
    Mesh mesh = m;
    expect_counts(glass::generate_tangents_mikktspace(mesh), 0, 0, splits);
    EXPECT_EQ(mesh.vertices.size(), count + splits);
    EXPECT_TRUE(well_formed_frames(mesh));
    for (std::size_t f = 0; f < mesh.indices.size() / 3; ++f)
      for (std::size_t k = 0; k < 3; ++k)
        EXPECT_EQ(mesh.vertices[mesh.indices[3 * f + k]].tangent.w, uv_area(mesh, f) > 0 ? 1.0f : -1.0f)
            << f << " " << k;
  }
  // On the plane each side's tangent is its own +u: +x where x > 0, −x where x < 0.
  Mesh m = plane;
  glass::generate_tangents_mikktspace(m);
  for (std::size_t f = 0; f < m.indices.size() / 3; ++f) {
    const float x = m.vertices[m.indices[3 * f]].position.x + m.vertices[m.indices[3 * f + 1]].position.x +
                    m.vertices[m.indices[3 * f + 2]].position.x;
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_LT(glm::length(vec3(m.vertices[m.indices[3 * f + k]].tangent) - vec3(x > 0 ? 1 : -1, 0, 0)), 1e-6f);
  }
}

// --- Degenerate cases -----------------------------------------------------------------------

const vec3 right_triangle[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
const vec2 good_uv[3] = {{0, 0}, {1, 0}, {0, 1}};

void expect_fallback(const Mesh& m, std::size_t first, std::size_t count) {
  for (std::size_t i = first; i < first + count; ++i)
    EXPECT_EQ(m.vertices[i].tangent, vec4(glass::orthonormal_tangent_from_normal(m.vertices[i].normal), 1)) << i;
}

TEST(MikkTSpaceDegenerate, ZeroUvArea) {
  Mesh m;
  add_triangle(m, right_triangle, {{0, 0}, {0.5f, 0.5f}, {1, 1}});              // collinear uvs
  add_triangle(m, right_triangle, {{0.3f, 0.3f}, {0.3f, 0.3f}, {0.3f, 0.3f}});  // coincident uvs
  expect_counts(glass::generate_tangents_mikktspace(m), 2, 6, 0);
  EXPECT_TRUE(well_formed_frames(m));
  expect_fallback(m, 0, 6);
}

TEST(MikkTSpaceDegenerate, RepeatedPositions) {
  Mesh m;
  add_triangle(m, {{0, 0, 0}, {0, 0, 0}, {0, 1, 0}}, good_uv);  // two corners at one position
  m.vertices.push_back({{5, 5, 5}, {0, 1, 0}, {0, 0}, vec4(0)});  // and a vertex no triangle uses
  m.indices.insert(m.indices.end(), {3, 3, 3});                   // a triangle of one vertex
  expect_counts(glass::generate_tangents_mikktspace(m), 2, 4, 0);
  EXPECT_TRUE(well_formed_frames(m));
  expect_fallback(m, 0, 4);
}

// A degenerate triangle takes its tangents from its neighbours: make_quad's tangent is +x.
TEST(MikkTSpaceDegenerate, DegenerateNextToGoodTakesTheNeighboursTangent) {
  Mesh m = glass::make_quad();
  const std::size_t count = m.vertices.size();
  m.indices.insert(m.indices.end(), {0, 1, 1, 2, 2, 2});
  expect_counts(glass::generate_tangents_mikktspace(m), 2, 0, 0);
  EXPECT_EQ(m.vertices.size(), count);
  EXPECT_TRUE(well_formed_frames(m));
  for (const MeshVertex& v : m.vertices) {
    EXPECT_LT(glm::length(vec3(v.tangent) - vec3(1, 0, 0)), 1e-6f);
    EXPECT_EQ(v.tangent.w, 1.0f);
  }
}

// Zero uv area sharing edges with good triangles: make_plane(6, 6) with the three middle columns
// of uvs collapsed to u = 0.5, so the two middle columns of cells (24 triangles) have no uv area.
// Every vertex that has a good triangle keeps +x; the middle column (x = 0, 7 vertices) touches
// only zero-area triangles and falls back (+y normal: Duff's frame).
TEST(MikkTSpaceDegenerate, ZeroUvAreaNextToGood) {
  Mesh m = glass::make_plane(6, 6, 1.0f);
  for (MeshVertex& v : m.vertices)
    if (v.uv.x > 0.3f && v.uv.x < 0.7f) v.uv.x = 0.5f;
  expect_counts(glass::generate_tangents_mikktspace(m), 24, 7, 0);
  EXPECT_TRUE(well_formed_frames(m));
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const MeshVertex& v = m.vertices[i];
    if (std::abs(v.position.x) < 1e-6f)
      expect_fallback(m, i, 1);
    else
      EXPECT_LT(glm::length(v.tangent - vec4(1, 0, 0, 1)), 1e-6f) << i;
  }
}

// The reference's one order dependence: a triangle with no uv area takes the orientation of the
// first group to reach it. A fan around V = vertex 0 (normal +z): A = (V, 1, 2) right-handed,
// Z = (V, 2, 3) with no uv area, M = (V, 3, 4) mirrored; A–Z and Z–M share edges. A's group (made
// first) reaches Z and gives it w = +1, so M's group (w = −1) stops at Z. So Z's corner at V stays
// with A's on vertex 0 and M's corner moves to the copy (checked against the reference's output:
// there Z's corner at vertex 3, which no group reaches, gets the reference's default (1, 0, 0, −1);
// Glass copies M's result, the first grouped corner at that vertex).
TEST(MikkTSpaceDegenerate, ZeroUvAreaTakesTheFirstGroupsOrientation) {
  Mesh m;
  const vec3 p[5] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  const vec2 uv[5] = {{0, 0}, {1, 0}, {0, 1}, {0, -1}, {-1, 0}};  // Z's uvs (0,0), (0,1), (0,−1): collinear
  for (int i = 0; i < 5; ++i) m.vertices.push_back({p[i], {0, 0, 1}, uv[i], vec4(0)});
  m.indices = {0, 1, 2, 0, 2, 3, 0, 3, 4};
  expect_counts(glass::generate_tangents_mikktspace(m), 1, 0, 1);
  EXPECT_TRUE(well_formed_frames(m));
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 5, 3, 4}));
  for (std::uint32_t i : {0u, 1u, 2u}) EXPECT_LT(glm::length(m.vertices[i].tangent - vec4(1, 0, 0, 1)), 1e-6f) << i;
  // M: u = y, v = x (mirrored), so T = +y, w = −1.
  for (std::uint32_t i : {3u, 4u, 5u}) EXPECT_LT(glm::length(m.vertices[i].tangent - vec4(0, 1, 0, -1)), 1e-6f) << i;
}

// A triangle with no uv area that shares only a vertex (no edge) with good triangles: no group
// reaches it, so at the shared vertex it copies the first grouped corner there (the reference would
// write (1, 0, 0, −1)), and the vertex is not split; its own two vertices fall back.
TEST(MikkTSpaceDegenerate, ZeroUvAreaSharingOnlyAVertex) {
  Mesh m = glass::make_quad();
  const std::uint32_t base = std::uint32_t(m.vertices.size());
  m.vertices.push_back({{-2, -1, 0}, {0, 0, 1}, m.vertices[0].uv, vec4(0)});
  m.vertices.push_back({{-2, -2, 0}, {0, 0, 1}, m.vertices[0].uv, vec4(0)});
  m.indices.insert(m.indices.end(), {0, base + 1, base});
  expect_counts(glass::generate_tangents_mikktspace(m), 1, 2, 0);
  EXPECT_TRUE(well_formed_frames(m));
  for (std::uint32_t i = 0; i < base; ++i) EXPECT_LT(glm::length(m.vertices[i].tangent - vec4(1, 0, 0, 1)), 1e-6f) << i;
  expect_fallback(m, base, 2);
}

TEST(MikkTSpaceDegenerate, TangentAlongTheNormal) {
  Mesh m;
  add_triangle(m, right_triangle, good_uv, vec3(1, 0, 0));  // +u = +x, and so are the normals
  expect_counts(glass::generate_tangents_mikktspace(m), 0, 3, 0);
  EXPECT_TRUE(well_formed_frames(m));
  expect_fallback(m, 0, 3);
}

// Vertex 0 (normal +z) in two groups: triangle A, upright in the x–z plane with +u along +z (along
// the normal, so its projected tangent is zero: the reference would write a zero vector), and
// triangle B in z = 0 with +u along +y, sharing only vertex 0. A's corners fall back (Duff's frame
// of +z, (1, 0, 0)); they do not borrow B's tangent, which may belong to the other handedness.
TEST(MikkTSpaceDegenerate, ZeroGroupSumFallsBackWithoutBorrowing) {
  Mesh m;
  const vec3 n(0, 0, 1);
  m.vertices = {{{0, 0, 0}, n, {0, 0}, vec4(0)},  {{1, 0, 0}, n, {0, 1}, vec4(0)}, {{0, 0, 1}, n, {1, 0}, vec4(0)},
                {{0, 1, 0}, n, {1, 0}, vec4(0)}, {{-1, 0, 0}, n, {0, 1}, vec4(0)}};
  m.indices = {0, 1, 2, 0, 3, 4};
  expect_counts(glass::generate_tangents_mikktspace(m), 0, 3, 1);
  EXPECT_TRUE(well_formed_frames(m));
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 5, 3, 4}));
  expect_fallback(m, 0, 3);
  for (std::uint32_t i : {3u, 4u, 5u}) EXPECT_LT(glm::length(m.vertices[i].tangent - vec4(0, 1, 0, 1)), 1e-6f) << i;
}

TEST(MikkTSpaceDegenerate, ZeroAndNanNormals) {
  Mesh m;
  add_triangle(m, right_triangle, good_uv, vec3(0));                                     // all three zero
  add_triangle(m, right_triangle, good_uv, {vec3(0, 0, 1), vec3(NAN, 0, 0), vec3(0, 0, 1)});  // one NaN
  expect_counts(glass::generate_tangents_mikktspace(m), 0, 4, 0);
  EXPECT_TRUE(well_formed_frames(m));
  for (std::size_t i : {0u, 1u, 2u, 4u}) EXPECT_EQ(m.vertices[i].tangent, vec4(1, 0, 0, 1)) << i;  // from (0, 0, 1)
  for (std::size_t i : {3u, 5u}) EXPECT_LT(glm::length(m.vertices[i].tangent - vec4(1, 0, 0, 1)), 1e-6f) << i;  // real
}

TEST(MikkTSpaceDegenerate, NonFinitePositionsAndUvs) {
  Mesh m;
  add_triangle(m, {{0, 0, 0}, {NAN, 0, 0}, {0, 1, 0}}, good_uv);
  add_triangle(m, {{0, 0, 0}, {INFINITY, 0, 0}, {0, 1, 0}}, good_uv);
  add_triangle(m, right_triangle, {{0, 0}, {NAN, 0}, {0, 1}});
  add_triangle(m, {{0, 0, 0}, {3e38f, 3e38f, 0}, {-3e38f, 3e38f, 0}}, good_uv);  // |os| overflows
  const TangentReport r = glass::generate_tangents_mikktspace(m);
  EXPECT_EQ(r.degenerate_triangles, 4u);
  EXPECT_EQ(r.split_vertices, 0u);
  EXPECT_TRUE(well_formed_frames(m));
}

// Vertex 0 shared by two right-handed triangles whose +u point opposite ways (one rotated 180° in
// uv), meeting at that vertex only: two groups, so vertex 0 is split, each keeping its own +u.
TEST(MikkTSpaceDegenerate, OppositeTangentsAtOneVertexSplit) {
  Mesh m;
  for (const vec3 q : {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), vec3(-1, 0, 0), vec3(0, -1, 0)})
    m.vertices.push_back({q, {0, 0, 1}, vec2(0), vec4(0)});
  m.vertices[1].uv = {1, 0};
  m.vertices[2].uv = {0, 1};
  m.vertices[3].uv = {1, 0};
  m.vertices[4].uv = {0, 1};
  m.indices = {0, 1, 2, 0, 3, 4};
  expect_counts(glass::generate_tangents_mikktspace(m), 0, 0, 1);
  EXPECT_TRUE(well_formed_frames(m));
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 5, 3, 4}));
  EXPECT_LT(glm::length(m.vertices[0].tangent - vec4(1, 0, 0, 1)), 1e-6f);
  EXPECT_LT(glm::length(m.vertices[5].tangent - vec4(-1, 0, 0, 1)), 1e-6f);
}

TEST(MikkTSpace, BadIndicesThrowNamingTheValues) {
  Mesh m = glass::make_quad();
  m.indices.push_back(0);
  try {
    glass::generate_tangents_mikktspace(m);
    FAIL() << "no throw";
  } catch (const glass::Error& e) {
    EXPECT_NE(std::string(e.what()).find("7"), std::string::npos) << e.what();
  }
  m = glass::make_quad();
  m.indices[4] = 9;
  try {
    glass::generate_tangents_mikktspace(m);
    FAIL() << "no throw";
  } catch (const glass::Error& e) {
    EXPECT_NE(std::string(e.what()).find("index 4 is 9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("4 vertices"), std::string::npos) << e.what();
  }
}

TEST(MikkTSpace, DispatchedByTangentMethod) {
  Mesh a = jittered_mirrored_torus(), b = a;
  glass::generate_tangents(a, glass::TangentMethod::mikktspace);
  glass::generate_tangents_mikktspace(b);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(MeshVertex)), 0);
  EXPECT_EQ(a.indices, b.indices);
}

// --- Determinism ----------------------------------------------------------------------------

// Same mesh, same bits: vertices (tangents and the appended copies) and indices, over runs and
// over copies of the mesh at other addresses.
TEST(MikkTSpace, DeterministicBitForBit) {
  for (Mesh (*make)() : {+[] { return glass::make_uv_sphere(32, 16); }, +[] { return glass::make_torus(); },
                         +[] { return soup_mesh(); }, +[] { return jittered_mirrored_torus(); },
                         +[] { return mirrored_quads(); }}) {
    std::vector<Mesh> runs;
    for (int i = 0; i < 3; ++i) {
      runs.push_back(make());
      glass::generate_tangents_mikktspace(runs.back());
    }
    for (int i = 1; i < 3; ++i) {
      ASSERT_EQ(runs[i].vertices.size(), runs[0].vertices.size());
      const std::size_t bytes = runs[0].vertices.size() * sizeof(MeshVertex);
      EXPECT_EQ(std::memcmp(runs[i].vertices.data(), runs[0].vertices.data(), bytes), 0);
      EXPECT_EQ(runs[i].indices, runs[0].indices);
    }
  }
}

// Running it again on its own output changes nothing: after the splits every vertex's corners
// agree, and welding sees the same groups (the copies weld with their originals).
TEST(MikkTSpace, IdempotentOnItsOutput) {
  for (Mesh (*make)() : {+[] { return soup_mesh(); }, +[] { return jittered_mirrored_torus(); }}) {
    Mesh once = make();
    glass::generate_tangents_mikktspace(once);
    Mesh twice = once;
    const TangentReport r = glass::generate_tangents_mikktspace(twice);
    EXPECT_EQ(r.split_vertices, 0u);
    ASSERT_EQ(twice.vertices.size(), once.vertices.size());
    EXPECT_EQ(std::memcmp(twice.vertices.data(), once.vertices.data(), once.vertices.size() * sizeof(MeshVertex)), 0);
    EXPECT_EQ(twice.indices, once.indices);
  }
}

}  // namespace
