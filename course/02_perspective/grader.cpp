// The grader of assignment 2: the student's barycentrics, perspective-correct weights and
// interpolation (perspective.hpp) against Glass's interpolation stage
// (rasterizer/pipeline/interpolate.hpp: screen_barycentrics, varying_weights, interpolate_varyings).
// These are float formulas a student may write in another order, so the checks allow the
// rounding that reordering gives (tolerances below), and no more: affine interpolation misses
// by tenths.
#include <cmath>
#include <string>

#include "grader.hpp"
#include "perspective.hpp"

namespace {

constexpr float kWeightTolerance = 1e-6f;  // a weight in [0, 1]: a few float roundings
constexpr float kPictureTolerance = 2e-3f;  // colour: 8 texels a uv unit magnify a 1e-5 uv difference

// A triangle as Glass's setup stage makes it, holding what the checks below set.
glass::Triangle<1> triangle(glm::vec3 inverse_w, glm::vec3 values = glm::vec3(0)) {
  glass::Triangle<1> t{};
  t.q = {inverse_w.x, inverse_w.y, inverse_w.z};
  t.varyings = {{{values.x}, {values.y}, {values.z}}};
  t.varying_deltas = {{{values.y - values.x}, {values.z - values.x}}};
  return t;
}

glm::vec3 random_weights(course::Random& rng) {
  const glm::vec3 r(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1));
  return r / (r.x + r.y + r.z + 1e-30f);
}

// The floor of lesson 3, a checkerboard to the horizon, drawn by Glass's setup and half-space
// stages with each pixel's texture coordinate from `uv_at(triangle, edge values)`.
template <class UvAt>
glass::Image floor_picture(UvAt&& uv_at) {
  constexpr int kWidth = 320, kHeight = 200;
  glass::MipLevel checker{8, 8, {}};
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i)
      checker.texels.push_back((i / 4 + j / 4) % 2 ? glm::vec4(0.9f, 0.85f, 0.7f, 1) : glm::vec4(0.1f, 0.15f, 0.3f, 1));
  const glass::Camera camera{.eye = {0, 1, 2.5f}, .target = {0, 0.3f, -6}, .fov_y_degrees = 60};
  const glm::mat4 vp = camera.view_projection(float(kWidth) / kHeight);
  const auto vertex = [&](float x, float z) {  // u along x, v along −z, 1 uv unit a square metre
    return glass::ClipVertex<2>{vp * glm::vec4(x, 0, z, 1), {{x + 4, 1.5f - z}}};
  };
  const glass::ClipVertex<2> corners[4] = {vertex(-4, 1.5f), vertex(4, 1.5f), vertex(4, -30), vertex(-4, -30)};
  glass::Image image(kWidth, kHeight, glm::vec4(0.6f, 0.7f, 0.9f, 1));
  const glass::Rect viewport{0, 0, kWidth, kHeight};
  for (const auto& [a, b, c] : {std::array{0, 1, 2}, std::array{0, 2, 3}}) {
    glass::Triangle<2> t;
    if (glass::setup_triangle(corners[a], corners[b], corners[c], corners[a].varyings, viewport, glass::Cull::none, t) !=
        glass::SetupResult::ok)
      throw glass::Error("the grader's floor triangle did not set up");
    glass::rasterize_halfspace(t, viewport, [&](int x, int y, const glass::EdgeValues& e) {
      image.at(x, y) = glass::sample_bilinear(checker, uv_at(t, e), glass::SamplerState{});
    });
  }
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  course::Grader grader("Assignment 2: perspective-correct interpolation", argc, argv);

  grader.seeded_check("screen_barycentrics", 2, "λ_i = E_i / area2 for 10000 random edge values, within 1e-6 of Glass's screen_barycentrics", 201, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(10000, [&](std::size_t) -> std::optional<std::string> {
      const std::int64_t area2 = rng.integer(1, std::int64_t(1) << rng.integer(1, 40));
      const std::int64_t e0 = rng.integer(0, area2), e1 = rng.integer(0, area2 - e0);
      const std::array<std::int64_t, 3> e{e0, e1, area2 - e0 - e1};
      glass::Triangle<1> t{};
      t.area2 = area2, t.inv_area2 = float(1.0 / double(area2));  // as setup_triangle sets them
      const glm::vec3 expected = glass::screen_barycentrics(t, e), got = STUDENT_CALL(student::screen_barycentrics(e, area2));
      if (course::near(got, expected, kWeightTolerance)) return std::nullopt;
      return "student::screen_barycentrics({" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + ", " +
             std::to_string(e[2]) + "}, " + std::to_string(area2) + ") returned " + course::str(got) + "; Glass: " +
             course::str(expected);
    });
  });

  grader.seeded_check("equal_w", 1, "1000 cases with the same w at all three vertices: the weights are λ itself (within 1e-6)", 202, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(1000, [&](std::size_t) -> std::optional<std::string> {
      const glm::vec3 lambda = random_weights(rng), q(1.0f / rng.uniform(0.1f, 100.0f));
      const glm::vec3 got = STUDENT_CALL(student::perspective_weights(lambda, q));
      if (course::near(got, lambda, kWeightTolerance)) return std::nullopt;
      return "student::perspective_weights(" + course::str(lambda) + ", " + course::str(q) + ") returned " +
             course::str(got) + "; Glass: " + course::str(lambda);
    });
  });

  grader.seeded_check("perspective_weights", 3, "μ for 10000 random λ and w in [0.05, 1000], within 1e-6 of Glass's varying_weights", 203, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(10000, [&](std::size_t) -> std::optional<std::string> {
      const glm::vec3 lambda = random_weights(rng);
      const auto w = [&] { return 0.05f * std::exp2(rng.uniform(0, 14.3f)); };  // log-uniform in [0.05, 1000]
      const glm::vec3 q(1 / w(), 1 / w(), 1 / w());
      const glm::vec3 expected = glass::varying_weights(triangle(q), lambda, glass::Interpolation::perspective);
      const glm::vec3 got = STUDENT_CALL(student::perspective_weights(lambda, q));
      if (course::near(got, expected, kWeightTolerance)) return std::nullopt;
      return "student::perspective_weights(" + course::str(lambda) + ", " + course::str(q) + ") returned " +
             course::str(got) + "; Glass: " + course::str(expected);
    });
  });

  grader.seeded_check("interpolate", 1, "10000 random weights and values in [-100, 100], within 1e-5 of Glass's interpolate_varyings (relative to the largest value)", 204, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(10000, [&](std::size_t) -> std::optional<std::string> {
      const glm::vec3 mu = random_weights(rng);
      const glm::vec3 values(rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-100, 100));
      const float expected = glass::interpolate_varyings(triangle(glm::vec3(1), values), mu, glass::Interpolation::perspective)[0];
      const float got = STUDENT_CALL(student::interpolate(mu, values));
      const float scale = std::max({1.0f, std::abs(values.x), std::abs(values.y), std::abs(values.z)});
      if (course::near(got, expected, 1e-5f * scale)) return std::nullopt;
      return "student::interpolate(" + course::str(mu) + ", " + course::str(values) + ") returned " + course::str(got) +
             "; Glass: " + course::str(expected);
    });
  });

  grader.check("floor_picture", 3, "a checkerboard floor to the horizon, 320x200, each pixel's uv from your three functions, within 2e-3 of Glass's picture", [&] {
    const glass::Image expected = floor_picture([](const glass::Triangle<2>& t, const glass::EdgeValues& e) {
      const glm::vec3 mu = glass::varying_weights(t, glass::screen_barycentrics(t, e), glass::Interpolation::perspective);
      const glass::Floats<2> uv = glass::interpolate_varyings(t, mu, glass::Interpolation::perspective);
      return glm::vec2(uv[0], uv[1]);
    });
    const glass::Image got = floor_picture([](const glass::Triangle<2>& t, const glass::EdgeValues& e) {
      const glm::vec3 mu = STUDENT_CALL(student::perspective_weights(student::screen_barycentrics(e, t.area2), {t.q[0], t.q[1], t.q[2]}));
      return glm::vec2(STUDENT_CALL(student::interpolate(mu, {t.varyings[0][0], t.varyings[1][0], t.varyings[2][0]})),
                       STUDENT_CALL(student::interpolate(mu, {t.varyings[0][1], t.varyings[1][1], t.varyings[2][1]})));
    });
    return grader.compare_pictures("floor_picture", expected, got, kPictureTolerance);
  });

  return grader.finish();
}
