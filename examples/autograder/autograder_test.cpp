// A course's autograder: the student's shader (student_shader.hpp) renders the assignment's
// scene through glass::render_with, and the image must equal, pixel for pixel, the one
// glass::render draws with Glass's own Phong shader. Exact equality is a fair test because
// Glass computes the same floats everywhere (-ffp-contract=off comes with glass::glass), so a
// shader that evaluates the reference formula gets the reference's bits, and one that does
// not shows up as the pixels where it differs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <glass.hpp>
#include <scene/render.hpp>

#include "assignment_scene.hpp"
#include "student_shader.hpp"

namespace {

std::string rgba(const glm::vec4& c) {
  char s[96];
  std::snprintf(s, sizeof s, "(%.9g, %.9g, %.9g, %.9g)", double(c.r), double(c.g), double(c.b), double(c.a));
  return s;
}

// Every pixel, exactly: the count of those that differ, and the first one (in reading order)
// with both values. On a difference, both images and a mask of the differing pixels are saved
// into the build folder, for the student to look at.
::testing::AssertionResult same_pixels(const glass::Image& reference, const glass::Image& student,
                                       const std::string& name) {
  if (reference.width != student.width || reference.height != student.height)
    return ::testing::AssertionFailure() << "the student's image is " << student.width << "x" << student.height
                                         << ", the reference " << reference.width << "x" << reference.height;
  long long differing = 0;
  int first_x = -1, first_y = -1;
  glass::Image mask(reference.width, reference.height, glm::vec4(0, 0, 0, 1));
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x)
      if (reference.at(x, y) != student.at(x, y)) {
        if (differing++ == 0) first_x = x, first_y = y;
        mask.at(x, y) = glm::vec4(1, 1, 1, 1);
      }
  if (differing == 0) return ::testing::AssertionSuccess() << "all " << reference.width * reference.height << " pixels equal";
  const std::filesystem::path out = AUTOGRADER_OUTPUT_DIR;
  std::filesystem::create_directories(out);
  glass::save_image(out / (name + "_reference.png"), reference);
  glass::save_image(out / (name + "_student.png"), student);
  glass::save_image(out / (name + "_differs.png"), mask, glass::ColorRole::data);
  return ::testing::AssertionFailure() << differing << " of " << reference.width * reference.height
                                       << " pixels differ; the first at pixel (" << first_x << ", " << first_y
                                       << "): reference " << rgba(reference.at(first_x, first_y)) << ", student "
                                       << rgba(student.at(first_x, first_y)) << " (images in " << out.string()
                                       << "/" << name << "_*.png)";
}

TEST(Autograder, StudentPhongEqualsTheReferencePixelForPixel) {
  const glass::Scene scene = assignment::scene();
  const glass::RenderResult reference = glass::render(scene);
  const glass::RenderResult student = glass::render_with(scene, {}, student::make_phong_shader);
  EXPECT_TRUE(same_pixels(reference.image, student.image, "phong"));
  // The same triangles and fragments: the student's vertex stage places the geometry exactly.
  EXPECT_EQ(reference.stats, student.stats);
  EXPECT_GT(student.stats.fragments_shaded, 320u * 240u / 10) << "the objects cover a good part of the frame";
}

// A deliberately wrong hand-in: the interpolated normal used as it is, not renormalised. Its
// length is not 1: the normal matrix scales it by 1/0.8 on the ball (scaled by 0.8), unevenly on
// the squashed torus, and interpolation shortens it between the vertices. The light is wrong.
struct UnnormalisedNormalShader : student::PhongShader {
  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    return glm::vec4(lit(f.varyings.world_position, f.varyings.normal), 1.0f);
  }
};

TEST(Autograder, CatchesAShaderThatDoesNotRenormaliseTheNormal) {
  const glass::Scene scene = assignment::scene();
  const glass::RenderResult reference = glass::render(scene);
  const glass::RenderResult buggy = glass::render_with(scene, {}, [](const glass::ObjectContext& object) {
    return UnnormalisedNormalShader{student::make_phong_shader(object)};
  });
  const ::testing::AssertionResult verdict = same_pixels(reference.image, buggy.image, "unnormalised_normal");
  EXPECT_FALSE(verdict) << "the autograder passed a shader that skips the renormalisation";
  std::printf("the autograder's verdict on the buggy shader: %s\n", verdict.message());
}

}  // namespace
