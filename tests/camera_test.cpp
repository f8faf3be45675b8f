// shading/camera.hpp: normals transform by the inverse transpose, not by the model matrix.
#include <cmath>

#include "test_util.hpp"

namespace {

using glass::mat3, glass::mat4, glass::vec3;

// A 45° tilt about z, then a stretch along y: the plane's normal must tilt further than
// its tangents do, the other way.
mat4 tilted_and_stretched() {
  return glm::scale(mat4(1), vec3(1, 3, 1)) * glm::rotate(mat4(1), glm::radians(45.0f), vec3(0, 0, 1));
}

TEST(NormalMatrix, KeepsNormalsPerpendicularUnderNonUniformScale) {
  const mat4 model = tilted_and_stretched();
  const mat3 m(model), n = glass::normal_matrix(model);
  // The y = 0 plane: tangents x and z, normal y. Tangents transform with the model matrix.
  const vec3 tx = m * vec3(1, 0, 0), tz = m * vec3(0, 0, 1);
  const vec3 good = glm::normalize(n * vec3(0, 1, 0)), bad = glm::normalize(m * vec3(0, 1, 0));
  EXPECT_NEAR(glm::dot(good, glm::normalize(tx)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(good, glm::normalize(tz)), 0.0f, 1e-6f);
  // The model matrix tilts the normal 37° off perpendicular: cos(angle to the tangent) = 0.6.
  EXPECT_GT(std::abs(glm::dot(bad, glm::normalize(tx))), 0.5f) << "mat3(model) * n should leave the surface's normal";
  // And the normal matrix agrees with the cross product of the transformed tangents.
  const vec3 cross = glm::normalize(glm::cross(tz, tx));
  EXPECT_NEAR(glm::distance(good, cross), 0.0f, 1e-6f);
}

TEST(NormalMatrix, IsTheModelMatrixForRotationsAndUniformScale) {
  const mat4 rotation = glm::rotate(mat4(1), 1.1f, glm::normalize(vec3(1, 2, 3)));
  const mat3 n = glass::normal_matrix(rotation), m(rotation);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(n[c][r], m[c][r], 1e-6f);
  // A uniform scale s scales normals by 1/s: the direction is the same.
  const mat4 scaled = glm::scale(rotation, vec3(2.5f));
  const vec3 a = glm::normalize(glass::normal_matrix(scaled) * vec3(0, 1, 0)), b = glm::normalize(m * vec3(0, 1, 0));
  EXPECT_NEAR(glm::distance(a, b), 0.0f, 1e-6f);
  // Translation does not touch normals.
  EXPECT_EQ(glass::normal_matrix(glm::translate(mat4(1), vec3(4, 5, 6))), mat3(1));
}

// The plane tilted and stretched, lit by a directional light from −x, seen head-on by an
// orthographic camera: Phong (no specular) is ambient + diffuse·(n·l) with the true normal.
struct Render {
  glass::RenderTarget target{64, 64};
  vec3 expected_true, expected_model;  // with the true normal, and with mat3(model)·n
};
Render render_tilted_plane(bool use_normal_matrix) {
  const mat4 model = tilted_and_stretched();
  static const glass::Lights lights{.ambient = vec3(0.1f), .points = {},
                                    .directionals = {{.direction = vec3(1, 0, 0), .color = vec3(1)}}};
  const glass::Camera camera{.eye = vec3(-5, 0, 0), .target = vec3(0), .orthographic = true, .ortho_height = 6};
  glass::PhongShader shader{.model = model, .view_projection = camera.view_projection(1.0f),
                            .normals = use_normal_matrix ? glass::normal_matrix(model) : mat3(model),
                            .lights = &lights, .material = {.specular_model = glass::Specular::none},
                            .eye = camera.eye};
  Render r;
  r.target.clear(glm::vec4(-1));
  glass::draw(r.target, glass::make_plane(), shader);
  const vec3 l(-1, 0, 0), diffuse = shader.material.diffuse;
  const vec3 n_true = glm::normalize(glm::cross(mat3(model) * vec3(0, 0, 1), mat3(model) * vec3(1, 0, 0)));
  const vec3 n_model = glm::normalize(mat3(model) * vec3(0, 1, 0));
  r.expected_true = lights.ambient * diffuse + diffuse * std::max(glm::dot(n_true, l), 0.0f);
  r.expected_model = lights.ambient * diffuse + diffuse * std::max(glm::dot(n_model, l), 0.0f);
  return r;
}

// The largest |colour − expected| over covered pixels, and how many are covered.
std::pair<float, int> max_error(const glass::RenderTarget& t, vec3 expected) {
  float worst = 0;
  int covered = 0;
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x < t.width(); ++x) {
      const glm::vec4 c = t.color(x, y);
      if (c.a < 0) continue;
      ++covered;
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(c[k] - expected[k]));
    }
  return {worst, covered};
}

TEST(NormalMatrix, PhongOnAStretchedTiltedPlaneGivesTheAnalyticColour) {
  const Render r = render_tilted_plane(true);
  // The two normals light the plane very differently (0.949 vs 0.316 of the diffuse).
  ASSERT_GT(std::abs(r.expected_true.r - r.expected_model.r), 0.4f);
  const auto [error, covered] = max_error(r.target, r.expected_true);
  EXPECT_GT(covered, 64 * 64 / 5);
  EXPECT_LT(error, 1e-6f);
}

TEST(NormalMatrix, WithTheModelMatrixForNormalsTheColourIsWrong) {
  // The same render with normals = mat3(model): every pixel is off by the difference above.
  const Render r = render_tilted_plane(false);
  const auto [error, covered] = max_error(r.target, r.expected_true);
  EXPECT_GT(covered, 64 * 64 / 5);
  EXPECT_GT(error, 0.4f);
  EXPECT_LT(max_error(r.target, r.expected_model).first, 1e-6f);  // it is what mat3(model) predicts
}

}  // namespace

namespace {

// Window depth z/w of a point on the view axis at distance d in front of the camera.
float depth_at(const glass::Camera& c, float d) {
  const glass::vec4 p = c.projection(1.0f) * glass::vec4(0, 0, -d, 1);
  return p.z / p.w;
}

TEST(Camera, ReversedDepthPutsTheNearPlaneAtOneAndTheFarPlaneAtZero) {
  for (const bool ortho : {false, true}) {
    SCOPED_TRACE(ortho ? "orthographic" : "perspective");
    glass::Camera standard{.orthographic = ortho, .near = 0.5f, .far = 50.0f}, reversed = standard;
    reversed.reversed_depth = true;
    EXPECT_NEAR(depth_at(standard, 0.5f), 0.0f, 1e-6f);
    EXPECT_NEAR(depth_at(standard, 50.0f), 1.0f, 1e-6f);
    EXPECT_NEAR(depth_at(reversed, 0.5f), 1.0f, 1e-6f);
    EXPECT_NEAR(depth_at(reversed, 50.0f), 0.0f, 1e-6f);
    // In between, reversed is one minus standard (up to float rounding), and x, y are the same.
    EXPECT_NEAR(depth_at(reversed, 7.0f), 1.0f - depth_at(standard, 7.0f), 1e-5f);
    const glass::vec4 a = standard.projection(1.5f) * glass::vec4(1, 2, -7, 1),
                      b = reversed.projection(1.5f) * glass::vec4(1, 2, -7, 1);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.w, b.w);
  }
}

// The reason for it: two surfaces 1 cm apart at 400 units, near 0.01, get the same float depth
// under the standard mapping and different depths under the reversed one.
TEST(Camera, ReversedDepthSeparatesDistantSurfacesThatStandardDepthMerges) {
  glass::Camera standard{.near = 0.01f, .far = 1000.0f}, reversed = standard;
  reversed.reversed_depth = true;
  EXPECT_EQ(depth_at(standard, 400.0f), depth_at(standard, 400.01f));
  EXPECT_GT(depth_at(reversed, 400.0f), depth_at(reversed, 400.01f));
}

}  // namespace
