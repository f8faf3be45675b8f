// The grader of assignment 5: the student's light weighting and specular lobes (lighting.hpp)
// against Glass's shading (rasterizer/shading/shaders/lit_texture.hpp, the lecture's shader;
// rasterizer/shading/reflectance.hpp: phong_specular, blinn_phong_specular). A power of a
// number near 1 magnifies its last bit's rounding by the exponent, and Glass's pow is its own
// (glass_math.hpp), so the lobes are checked within 1e-4, the weighting within 1e-5.
#include <cmath>
#include <string>

#include "grader.hpp"
#include "lighting.hpp"

namespace {

constexpr float kWeightTolerance = 1e-5f, kSpecularTolerance = 1e-4f;

// The lecture's light weighting as glass::LitTextureShader::fragment computes it (a zero normal or
// a light at the point adds no diffuse light).
glm::vec3 glass_light_weighting(glm::vec3 normal, glm::vec3 position, glm::vec3 ambient, glm::vec3 light_position,
                                glm::vec3 light_color) {
  const glm::vec3 to_light = light_position - position;
  float diffuse = 0.0f;
  if (glm::dot(normal, normal) > 0 && glm::dot(to_light, to_light) > 0)
    diffuse = std::max(glm::dot(glm::normalize(normal), glm::normalize(to_light)), 0.0f);
  return ambient + light_color * diffuse;
}

template <class Check>
course::Verdict weighting_cases(std::uint64_t seed, std::size_t count, bool dark_side, Check&& expected_for) {
  course::Random rng(seed);
  return course::every_case(count, [&](std::size_t) -> std::optional<std::string> {
    const glm::vec3 position(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    const glm::vec3 light = position + rng.unit_vector() * rng.uniform(0.5f, 10);
    glm::vec3 normal = rng.unit_vector() * rng.uniform(0.5f, 2);  // interpolated normals are not unit
    if (dark_side && glm::dot(normal, light - position) > 0) normal = -normal;
    const glm::vec3 ambient(rng.uniform(0, 0.3f)), color(rng.uniform(0.2f, 1), rng.uniform(0.2f, 1), rng.uniform(0.2f, 1));
    const glm::vec3 expected = expected_for(normal, position, ambient, light, color);
    const glm::vec3 got = STUDENT_CALL(student::light_weighting(normal, position, ambient, light, color));
    if (course::near(got, expected, kWeightTolerance)) return std::nullopt;
    return "student::light_weighting(" + course::str(normal) + ", " + course::str(position) + ", " + course::str(ambient) +
           ", " + course::str(light) + ", " + course::str(color) + ") returned " + course::str(got) + "; Glass: " +
           course::str(expected);
  });
}

template <class Glass, class Student>
course::Verdict lobe_cases(std::uint64_t seed, const char* name, Glass&& glass_lobe, Student&& student_lobe) {
  course::Random rng(seed);
  return course::every_case(10000, [&](std::size_t) -> std::optional<std::string> {
    const glm::vec3 n = rng.unit_vector(), l = rng.unit_vector(), v = rng.unit_vector();
    const float s = std::exp2(rng.uniform(0, 7));  // 1 to 128
    const float expected = glass_lobe(n, l, v, s), got = STUDENT_CALL(student_lobe(n, l, v, s));
    if (course::near(got, expected, kSpecularTolerance)) return std::nullopt;
    return std::string("student::") + name + "(" + course::str(n) + ", " + course::str(l) + ", " + course::str(v) + ", " +
           course::str(s) + ") returned " + course::str(got) + "; Glass: " + course::str(expected);
  });
}

// A 64x64 texture for the cube: a checkerboard of two warm colours with a blue frame.
glass::Texture crate() {
  glass::Image picture(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      picture.at(x, y) = (x < 4 || y < 4 || x >= 60 || y >= 60) ? glm::vec4(0.1f, 0.2f, 0.6f, 1)
                         : ((x / 8 + y / 8) % 2)                ? glm::vec4(0.8f, 0.5f, 0.2f, 1)
                                                                : glm::vec4(0.9f, 0.8f, 0.6f, 1);
  return glass::Texture(picture);
}

// Lesson 5's shader with the student's weighting: the texel times light_weighting(...).
struct StudentLitTextureShader {
  using Varyings = glass::LitTextureShader::Varyings;
  glass::LitTextureShader glass_shader;  // the uniforms and the vertex stage
  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const { return glass_shader.vertex(in); }
  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    const glass::LitTextureShader& s = glass_shader;
    const glm::vec4 texel = glass::texture2D(s.sampler, f.varyings.texture_coord);
    const glm::vec3 w = STUDENT_CALL(student::light_weighting(f.varyings.transformed_normal, f.varyings.position, s.ambient_color,
                                                 s.point_lighting_location, s.point_lighting_color));
    return glm::vec4(glm::vec3(texel) * w, texel.a);
  }
};

// The normal matrix scaled, as a scaled model matrix's is: the normals reach the fragment stage
// 1.5 long, so a weighting that does not normalise them is seen in the picture (a cube's faces
// are flat, and their interpolated normals would otherwise be unit already).
constexpr float kNormalScale = 1.5f;

// Lesson 5's cube: turned to show three faces, the light up and to the left of the camera.
template <bool Student>
glass::Image lit_cube(const glass::Texture& texture) {
  glass::RenderTarget target(320, 240);
  target.clear(glm::vec4(0.02f, 0.02f, 0.03f, 1));
  const glass::Camera camera{.eye = {2.6f, 2.0f, 3.4f}, .target = glm::vec3(0), .fov_y_degrees = 45};
  const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(-10.0f), glm::vec3(0, 1, 0));
  const glass::LitTextureShader shader{.model = model, .view_projection = camera.view_projection(320.0f / 240),
                                       .normals = glass::normal_matrix(model) * kNormalScale, .ambient_color = glm::vec3(0.2f),
                                       .point_lighting_location = {-0.6f, 1.4f, 2.4f},
                                       .point_lighting_color = glm::vec3(0.8f), .sampler = {&texture, {}}};
  const glass::DrawOptions options{.cull = glass::Cull::back, .threads = 1};
  if constexpr (Student) glass::draw(target, glass::make_cube(), StudentLitTextureShader{shader}, options);
  else glass::draw(target, glass::make_cube(), shader, options);
  return target.image();
}

// Two spheres, Phong's lobe on the left and Blinn-Phong's on the right, shininess 24, a white
// point light: diffuse · max(n·l, 0) + specular · lobe, per fragment.
template <bool Student>
struct SpecularShader {
  struct Varyings {
    glm::vec3 position, normal;
  };
  glm::mat4 model{1}, view_projection{1};
  glm::vec3 eye{0}, light{0};
  bool blinn = false;
  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    const glm::vec4 p = model * glm::vec4(in.position, 1);
    return {view_projection * p, {glm::vec3(p), in.normal}};
  }
  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    const glm::vec3 n = glm::normalize(f.varyings.normal), l = glm::normalize(light - f.varyings.position);
    const glm::vec3 v = glm::normalize(eye - f.varyings.position);
    float lobe;
    if constexpr (Student) lobe = blinn ? STUDENT_CALL(student::blinn_phong_specular(n, l, v, 24)) : STUDENT_CALL(student::phong_specular(n, l, v, 24));
    else lobe = blinn ? glass::blinn_phong_specular(n, l, v, 24) : glass::phong_specular(n, l, v, 24);
    return glm::vec4(glm::vec3(0.6f, 0.1f, 0.1f) * std::max(glm::dot(n, l), 0.0f) + glm::vec3(0.5f) * lobe, 1);
  }
};

template <bool Student>
glass::Image spheres() {
  glass::RenderTarget target(320, 160);
  target.clear(glm::vec4(0.05f, 0.05f, 0.08f, 1));
  const glass::Camera camera{.eye = {0, 0, 5}, .target = glm::vec3(0), .fov_y_degrees = 40};
  const glass::Mesh sphere = glass::make_uv_sphere(48, 24);
  for (const bool blinn : {false, true}) {
    const SpecularShader<Student> shader{.model = glm::translate(glm::mat4(1), glm::vec3(blinn ? 1.15f : -1.15f, 0, 0)),
                                         .view_projection = camera.view_projection(2.0f),
                                         .eye = camera.eye, .light = {-2, 3, 4}, .blinn = blinn};
    glass::draw(target, sphere, shader, {.cull = glass::Cull::back, .threads = 1});
  }
  return target.image();
}

}  // namespace

int main(int argc, char** argv) {
  course::Grader grader("Assignment 5: the lecture's lit texture, then Phong and Blinn-Phong", argc, argv);

  grader.seeded_check("light_weighting", 2, "10000 random normals (not unit length), points, lights and colours (within 1e-5 of Glass's LitTextureShader)", 501, [](std::uint64_t seed) {
    return weighting_cases(seed, 10000, false, glass_light_weighting);
  });

  grader.seeded_check("dark_side", 1, "2000 cases with the light behind the surface: the ambient light alone (within 1e-5)", 502, [](std::uint64_t seed) {
    return weighting_cases(seed, 2000, true, [](glm::vec3, glm::vec3, glm::vec3 ambient, glm::vec3, glm::vec3) { return ambient; });
  });

  grader.check("lit_cube_picture", 2, "lesson 5's textured cube, 320x240, through glass::draw with your light weighting (within 1e-5 of Glass's LitTextureShader)", [&] {
    const glass::Texture texture = crate();
    return grader.compare_pictures("lit_cube_picture", lit_cube<false>(texture), lit_cube<true>(texture), kWeightTolerance);
  });

  grader.seeded_check("phong", 2, "10000 random unit n, l, v and shininess 1 to 128 (within 1e-4 of Glass's phong_specular)", 504, [](std::uint64_t seed) {
    return lobe_cases(seed, "phong_specular", [](glm::vec3 n, glm::vec3 l, glm::vec3 v, float s) { return glass::phong_specular(n, l, v, s); },
                      student::phong_specular);
  });

  grader.seeded_check("blinn_phong", 2, "10000 random unit n, l, v and shininess 1 to 128 (within 1e-4 of Glass's blinn_phong_specular)", 505, [](std::uint64_t seed) {
    return lobe_cases(seed, "blinn_phong_specular",
                      [](glm::vec3 n, glm::vec3 l, glm::vec3 v, float s) { return glass::blinn_phong_specular(n, l, v, s); },
                      student::blinn_phong_specular);
  });

  grader.check("spheres_picture", 2, "a Phong sphere beside a Blinn-Phong one, 320x160, through glass::draw with your lobes (within 1e-4 of Glass's)", [&] {
    return grader.compare_pictures("spheres_picture", spheres<false>(), spheres<true>(), kSpecularTolerance);
  });

  return grader.finish();
}
