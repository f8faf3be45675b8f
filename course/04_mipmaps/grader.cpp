// The grader of assignment 4: the student's level of detail and trilinear filtering
// (mipmaps.hpp) against Glass's sampler (rasterizer/texture/sampler.hpp: texture_lod,
// texture_lod(sampler, uv, lod) with MipFilter::linear, texture_grad). Logarithms and lengths
// round differently in different orders (and Glass's log2 is its own, glass_math.hpp), so the
// level of detail is checked within 1e-5 and colours within 1e-5; ln for log2 misses by 30 %.
#include <cmath>
#include <string>

#include "grader.hpp"
#include "mipmaps.hpp"

namespace {

constexpr float kLodTolerance = 1e-5f, kColorTolerance = 1e-5f, kPictureTolerance = 1e-4f;

// A checkerboard with 8-texel squares in two colours, and a red dot a square, so that every
// mipmap level looks different.
glass::Texture checker(int width, int height) {
  glass::Image picture(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool light = (x / 8 + y / 8) % 2, dot = x % 8 == 3 && y % 8 == 3;
      picture.at(x, y) = dot ? glm::vec4(0.9f, 0.1f, 0.1f, 1) : light ? glm::vec4(0.9f, 0.9f, 0.8f, 1) : glm::vec4(0.1f, 0.2f, 0.4f, 1);
    }
  return glass::Texture(picture);
}

glass::Sampler2D trilinear_sampler(const glass::Texture& t) {
  glass::SamplerState s;
  s.min_filter = s.mag_filter = glass::Filter::linear;
  s.mip_filter = glass::MipFilter::linear;
  return {&t, s};
}

std::string size(const glass::Texture& t) { return std::to_string(t.width()) + ", " + std::to_string(t.height()); }

struct Textures {
  glass::Texture square = checker(64, 64), wide = checker(128, 32), tall = checker(16, 256);
  const glass::Texture& pick(course::Random& rng) const {
    const int k = int(rng.integer(0, 2));
    return k == 0 ? square : k == 1 ? wide : tall;
  }
};

course::Verdict lod_cases(std::uint64_t seed, std::size_t count, const Textures& textures,
                          const std::function<std::pair<glm::vec2, glm::vec2>(course::Random&, const glass::Texture&)>& derivatives) {
  course::Random rng(seed);
  return course::every_case(count, [&](std::size_t) -> std::optional<std::string> {
    const glass::Texture& t = textures.pick(rng);
    const auto [dx, dy] = derivatives(rng, t);
    const float expected = glass::texture_lod(t, glass::SamplerState{}, dx, dy);
    const float got = STUDENT_CALL(student::level_of_detail(dx, dy, t.width(), t.height()));
    if (course::near(got, expected, kLodTolerance)) return std::nullopt;
    return "student::level_of_detail(" + course::str(dx) + ", " + course::str(dy) + ", " + size(t) + ") returned " +
           course::str(got) + "; Glass: " + course::str(expected);
  });
}

course::Verdict trilinear_cases(std::uint64_t seed, std::size_t count, const Textures& textures,
                                const std::function<float(course::Random&, const glass::Texture&)>& lod_for) {
  course::Random rng(seed);
  return course::every_case(count, [&](std::size_t) -> std::optional<std::string> {
    const glass::Texture& t = textures.pick(rng);
    const glm::vec2 uv(rng.uniform(0, 1), rng.uniform(0, 1));
    const float lod = lod_for(rng, t);
    const glm::vec4 expected = glass::texture_lod(trilinear_sampler(t), uv, lod), got = STUDENT_CALL(student::trilinear(t, uv, lod));
    if (course::near(got, expected, kColorTolerance)) return std::nullopt;
    return "student::trilinear(a " + std::to_string(t.width()) + "x" + std::to_string(t.height()) +
           " checkerboard (8-texel squares), " + course::str(uv) + ", " + course::str(lod) + ") returned " +
           course::str(got) + "; Glass: " + course::str(expected);
  });
}

// Lesson 3's floor: a checkerboard to the horizon through glass::draw, each pixel's level of
// detail from the exact derivatives of uv (Fragment::dFdx, dFdy).
template <bool Student>
struct FloorShader {
  struct Varyings {
    glm::vec2 uv;
  };
  glm::mat4 view_projection{1};
  const glass::Texture* texture = nullptr;
  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    return {view_projection * glm::vec4(in.position, 1.0f), {in.uv * 10.0f}};
  }
  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    const glm::vec2 dx = f.dFdx().uv, dy = f.dFdy().uv;
    if constexpr (Student)
      return STUDENT_CALL(student::trilinear(*texture, f.varyings.uv,
                                student::level_of_detail(dx, dy, texture->width(), texture->height())));
    else
      return glass::texture_grad(trilinear_sampler(*texture), f.varyings.uv, dx, dy);
  }
};

template <bool Student>
glass::Image floor_picture(const glass::Texture& texture) {
  glass::RenderTarget target(320, 200);
  target.clear(glm::vec4(0.6f, 0.7f, 0.9f, 1));
  const glass::Camera camera{.eye = {0, 1, 3}, .target = {0, 0.3f, -6}, .fov_y_degrees = 60};
  glass::draw(target, glass::make_plane(1, 1, 20), FloorShader<Student>{camera.view_projection(320.0f / 200), &texture},
              {.cull = glass::Cull::none, .threads = 1});
  return target.image();
}

}  // namespace

int main(int argc, char** argv) {
  course::Grader grader("Assignment 4: mipmaps, the level of detail and trilinear filtering", argc, argv);
  const Textures textures;

  grader.seeded_check("lod_powers_of_two", 2, "footprints of 2^k texels, k in [-4, 8], along either axis: λ = k (within 1e-5 of Glass's texture_lod)", 401, [&](std::uint64_t seed) {
    return lod_cases(seed, 2000, textures, [](course::Random& rng, const glass::Texture& t) {
      const float rho = std::exp2(float(rng.integer(-4, 8)));
      const glm::vec2 along_u(rho / float(t.width()), 0), along_v(0, rho / float(t.height()));
      const glm::vec2 shorter = (rng.uniform(0, 0.9f)) * (rng.integer(0, 1) ? along_u : along_v);
      return rng.integer(0, 1) ? std::pair{along_u, shorter} : std::pair{shorter, along_v};
    });
  });

  grader.seeded_check("lod_random", 2, "10000 random derivatives, footprints from 1/16 to 4096 texels, anisotropic ones too (within 1e-5 of Glass's texture_lod)", 402, [&](std::uint64_t seed) {
    return lod_cases(seed, 10000, textures, [](course::Random& rng, const glass::Texture&) {
      const auto d = [&] {
        const float length = std::exp2(rng.uniform(-12, 4));
        const float angle = rng.uniform(0, 6.2831853f);
        return glm::vec2(length * std::cos(angle), length * std::sin(angle));
      };
      return std::pair{d(), d()};
    });
  });

  grader.seeded_check("trilinear", 2, "10000 samples between two levels, λ in (0, last level) (within 1e-5 of Glass's texture_lod(sampler, uv, λ))", 403, [&](std::uint64_t seed) {
    return trilinear_cases(seed, 10000, textures, [](course::Random& rng, const glass::Texture& t) {
      return rng.uniform(0.001f, float(t.level_count() - 1) - 0.001f);
    });
  });

  grader.seeded_check("trilinear_ends", 1, "2000 samples magnified (λ <= 0) or past the last level (within 1e-5 of Glass's)", 404, [&](std::uint64_t seed) {
    return trilinear_cases(seed, 2000, textures, [](course::Random& rng, const glass::Texture& t) {
      const float last = float(t.level_count() - 1);
      return rng.integer(0, 1) ? rng.uniform(-4, 0) : rng.uniform(last, last + 4);
    });
  });

  grader.check("floor_picture", 3, "a checkerboard floor to the horizon, 320x200, through glass::draw with your level of detail and trilinear filter (within 1e-4 of Glass's texture_grad)", [&] {
    return grader.compare_pictures("floor_picture", floor_picture<false>(textures.square), floor_picture<true>(textures.square),
                                   kPictureTolerance);
  });

  return grader.finish();
}
