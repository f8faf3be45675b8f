// The grader of assignment 3: the student's wrapping, nearest and bilinear sampling
// (sampling.hpp) against Glass's sampler (rasterizer/texture/sampler.hpp: wrap_index,
// sample_nearest, sample_bilinear). Texel indices are exact: wrapping and nearest must be
// Glass's for every case. The cases' coordinates are multiples of 1/1024 and the sizes at most
// 16, so u·width and the bilinear weights are exact floats whatever the order of operations;
// only the blend of four colours may round differently (1e-6).
#include <cmath>
#include <string>

#include "grader.hpp"
#include "sampling.hpp"

namespace {

constexpr float kColorTolerance = 1e-6f;
constexpr int kSizes[] = {1, 2, 3, 4, 5, 7, 8, 16};

const char* name(glass::Wrap w) { return w == glass::Wrap::repeat ? "glass::Wrap::repeat" : "glass::Wrap::clamp_to_edge"; }

glass::SamplerState state(glass::Wrap w) {
  glass::SamplerState s;
  s.wrap_u = s.wrap_v = w;
  return s;
}

// A level whose texels say where they are (nearest), or random colours (bilinear).
glass::MipLevel level(int width, int height, course::Random* colours) {
  glass::MipLevel l{width, height, {}};
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      l.texels.push_back(colours ? glm::vec4(colours->uniform(0, 1), colours->uniform(0, 1), colours->uniform(0, 1), 1)
                                 : glm::vec4(float(i), float(j), 0.5f, 1));
  return l;
}

std::string call(const char* function, const glass::MipLevel& l, glm::vec2 uv, glass::Wrap w) {
  return std::string(function) + "(a " + std::to_string(l.width) + "x" + std::to_string(l.height) + " level, " +
         course::str(uv) + ", " + name(w) + ")";
}

// A coordinate in [lo, hi], a multiple of 1/1024.
float coordinate(course::Random& rng, float lo, float hi) {
  return float(rng.integer(std::int64_t(lo * 1024), std::int64_t(hi * 1024))) / 1024.0f;
}

// The four texels bilinear filtering reads at uv (Glass's indices), so that a failing case can be
// built again: the level's other texels do not matter to it.
std::string texels_read(const glass::MipLevel& l, glm::vec2 uv, glass::Wrap w) {
  const float x = uv.x * float(l.width) - 0.5f, y = uv.y * float(l.height) - 0.5f;
  const int i0 = int(std::floor(x)), j0 = int(std::floor(y));
  std::string s = "the texels it reads (random colours):";
  for (const int dj : {0, 1})
    for (const int di : {0, 1}) {
      const int i = glass::wrap_index(i0 + di, l.width, w), j = glass::wrap_index(j0 + dj, l.height, w);
      s += " level.texel(" + std::to_string(i) + ", " + std::to_string(j) + ") = " + course::str(l.texel(i, j)) + ";";
    }
  s.pop_back();
  return s;
}

// A hint when a sample is no blend of texels (every texel's channels are in [0, 1]).
std::string out_of_range(glm::vec4 got) {
  for (int c = 0; c < 4; ++c)
    if (!(got[c] >= 0 && got[c] <= 1))
      return " (outside every texel's range: an index out of [0, size)? C++'s % keeps the sign of a negative i)";
  return "";
}

// Samples of random levels at coordinates `uv_for(level)` gives, the student's bilinear against Glass's.
template <class UvFor>
course::Verdict bilinear_cases(std::uint64_t seed, std::size_t count, UvFor&& uv_for) {
  course::Random rng(seed);
  return course::every_case(count, [&](std::size_t i) -> std::optional<std::string> {
    const glass::MipLevel l = level(kSizes[rng.integer(0, 7)], kSizes[rng.integer(0, 7)], &rng);
    const glass::Wrap w = i % 2 ? glass::Wrap::repeat : glass::Wrap::clamp_to_edge;
    const glm::vec2 uv = uv_for(rng, l);
    const glm::vec4 expected = glass::sample_bilinear(l, uv, state(w)), got = STUDENT_CALL(student::sample_bilinear(l, uv, w));
    if (course::near(got, expected, kColorTolerance)) return std::nullopt;
    return call("student::sample_bilinear", l, uv, w) + " returned " + course::str(got) + "; Glass: " +
           course::str(expected) + out_of_range(got) + "; " + texels_read(l, uv, w);
  });
}

// A 4x4 texture magnified onto a 256x256 square, uv from −0.25 to 1.25: nearest on the left,
// bilinear on the right; repeat in the top half, clamp to edge in the bottom half.
template <bool Student>
struct MagnifyShader {
  struct Varyings {
    glm::vec2 uv;
  };
  const glass::MipLevel* level = nullptr;
  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    return {glm::vec4(in.position, 1.0f), {in.uv * 1.5f - 0.25f}};
  }
  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    const glass::Wrap w = f.pixel.y < 128 ? glass::Wrap::repeat : glass::Wrap::clamp_to_edge;
    const glm::vec2 uv = f.varyings.uv;
    if constexpr (Student)
      return f.pixel.x < 128 ? STUDENT_CALL(student::sample_nearest(*level, uv, w)) : STUDENT_CALL(student::sample_bilinear(*level, uv, w));
    else
      return f.pixel.x < 128 ? glass::sample_nearest(*level, uv, state(w)) : glass::sample_bilinear(*level, uv, state(w));
  }
};

template <bool Student>
glass::Image magnified(const glass::MipLevel& l) {
  glass::RenderTarget target(256, 256);
  target.clear();
  glass::draw(target, glass::make_quad(), MagnifyShader<Student>{&l}, {.cull = glass::Cull::none, .threads = 1});
  return target.image();
}

}  // namespace

int main(int argc, char** argv) {
  course::Grader grader("Assignment 3: texture sampling, nearest and bilinear, repeat and clamp to edge", argc, argv);

  for (const glass::Wrap w : {glass::Wrap::repeat, glass::Wrap::clamp_to_edge}) {
    const bool repeat = w == glass::Wrap::repeat;
    grader.check(repeat ? "wrap_repeat" : "wrap_clamp", 1,
                 std::string("every index in [-100, 100] for sizes 1 to 17, ") + name(w) + ", against Glass's wrap_index", [w] {
      return course::every_case(201 * 17, [&](std::size_t k) -> std::optional<std::string> {
        const int i = int(k % 201) - 100, size = int(k / 201) + 1;
        const int expected = glass::wrap_index(i, size, w), got = STUDENT_CALL(student::wrap(i, size, w));
        if (got == expected) return std::nullopt;
        return "student::wrap(" + std::to_string(i) + ", " + std::to_string(size) + ", " + name(w) + ") returned " +
               std::to_string(got) + "; Glass: " + std::to_string(expected);
      });
    });
  }

  grader.seeded_check("nearest", 2, "10000 samples of levels whose texels hold their indices, uv in [-3, 3], both wraps: exactly Glass's texel", 301, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(10000, [&](std::size_t i) -> std::optional<std::string> {
      const glass::MipLevel l = level(kSizes[rng.integer(0, 7)], kSizes[rng.integer(0, 7)], nullptr);
      const glass::Wrap w = i % 2 ? glass::Wrap::repeat : glass::Wrap::clamp_to_edge;
      const glm::vec2 uv(coordinate(rng, -3, 3), coordinate(rng, -3, 3));
      const glm::vec4 expected = glass::sample_nearest(l, uv, state(w)), got = STUDENT_CALL(student::sample_nearest(l, uv, w));
      if (got == expected) return std::nullopt;
      return call("student::sample_nearest", l, uv, w) + " returned texel (" + course::str(got.x) + ", " +
             course::str(got.y) + "); Glass: texel (" + std::to_string(int(expected.x)) + ", " +
             std::to_string(int(expected.y)) + ") (these levels' texel (i, j) is glm::vec4(i, j, 0.5, 1))" +
             (got.z != 0.5f || got.w != 1.0f ? std::string("; that is no texel of this level")
              : got.x >= 0 && got.x < float(l.width) && got.y >= 0 && got.y < float(l.height)
                  ? std::string()
                  : std::string("; that is no texel of this level: an index out of [0, size)? C++'s % keeps the sign of a negative i"));
    });
  });

  grader.seeded_check("bilinear_centres", 1, "2000 samples at texel centres, where bilinear gives the texel itself (within 1e-6)", 302, [](std::uint64_t seed) {
    return bilinear_cases(seed, 2000, [](course::Random& rng, const glass::MipLevel& l) {
      return glm::vec2((float(rng.integer(0, l.width - 1)) + 0.5f) / float(l.width),
                       (float(rng.integer(0, l.height - 1)) + 0.5f) / float(l.height));
    });
  });

  grader.seeded_check("bilinear", 2, "10000 samples of random levels, uv in [-3, 3], both wraps (within 1e-6 of Glass)", 303, [](std::uint64_t seed) {
    return bilinear_cases(seed, 10000, [](course::Random& rng, const glass::MipLevel&) {
      return glm::vec2(coordinate(rng, -3, 3), coordinate(rng, -3, 3));
    });
  });

  grader.seeded_check("bilinear_edges", 1, "4000 samples within a texel of the texture's edges, where wrapping picks the neighbours (within 1e-6)", 304, [](std::uint64_t seed) {
    return bilinear_cases(seed, 4000, [](course::Random& rng, const glass::MipLevel& l) {
      const auto near_edge = [&](int size) {
        const float t = 1.0f / float(size);
        return rng.integer(0, 1) ? coordinate(rng, -t, t) : coordinate(rng, 1 - t, 1 + t);
      };
      return glm::vec2(near_edge(l.width), near_edge(l.height));
    });
  });

  grader.check("magnified_picture", 2, "a 4x4 texture magnified onto 256x256 pixels through glass::draw, nearest | bilinear, repeat above clamp (within 1e-6 of Glass's)", [&] {
    course::Random rng(305);
    const glass::MipLevel l = level(4, 4, &rng);
    return grader.compare_pictures("magnified_picture", magnified<false>(l), magnified<true>(l), kColorTolerance);
  });

  return grader.finish();
}
