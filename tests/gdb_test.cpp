// Stepping through a pixel in gdb (docs/debugging.md): GLASS_BREAK_AT=X,Y stops lesson 1, compiled -O0 -g
// as gdb_subject (tests/gdb.cmake), just before its fragment shader runs for pixel (X, Y); gdb,
// in batch mode with tools/gdb/glass_printers.py, prints that fragment's pixel and varying. The
// varying must be the one the same scene's fragment at that pixel gets when drawn here, in
// process: exactly, since Glass's floats are the same in every build (-ffp-contract=off).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#include "01_hello_texture/hello_texture.hpp"
#include "test_util.hpp"

// Values with a known printed form, read by gdb from this binary's data (constant-initialised,
// so no process needs to run): the pretty-printers' format, checked exactly.
constinit glm::vec3 glass_gdb_probe_vec3{0.5f, 0.25f, 1.0f};
constinit glm::ivec2 glass_gdb_probe_ivec2{160, 120};
constinit glm::mat3 glass_gdb_probe_mat3{glm::vec3(1, 2, 3), glm::vec3(4, 5, 6), glm::vec3(7, 8, 9)};
constinit glass::Rect glass_gdb_probe_rect{0, 0, 640, 480};
constinit glass::DrawStats glass_gdb_probe_stats{.triangles_in = 12, .triangles_rasterized = 6, .fragments_shaded = 1000};

namespace {

struct Ran {
  int status = -1;  // the shell's exit status
  std::string output;  // stdout and stderr together
};

Ran run(const std::string& command) {
  Ran r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  r.status = pclose(pipe);
  return r;
}

bool have_gdb() { return std::system("gdb --version >/dev/null 2>&1") == 0; }

// gdb, batch mode, no ~/.gdbinit, no debuginfod downloads, Glass's printers loaded; bounded in
// time. Shared libraries' symbols are not read (Glass is linked statically, so the pipeline's
// frames are the program's own): reading OpenImageIO's hundred or so takes gdb 5 s here.
std::string gdb_command(const std::string& commands) {
  return "timeout 120 gdb -batch -nx -iex 'set debuginfod enabled off' -iex 'set auto-solib-add off' "
         "-ex 'source " GLASS_GDB_PRINTERS "' " +
         commands;
}

// The values of every `print` whose result starts with `prefix`, in order:
// "$3 = vec2(0.5, 1)" with prefix "vec2(" gives "0.5, 1".
std::vector<std::string> printed(const std::string& output, const std::string& prefix) {
  std::vector<std::string> found;
  std::size_t begin = 0;
  while (begin < output.size()) {
    std::size_t end = output.find('\n', begin);
    if (end == std::string::npos) end = output.size();
    const std::string line = output.substr(begin, end - begin);
    const std::size_t eq = line.find(" = ");
    if (line.starts_with("$") && eq != std::string::npos && line.compare(eq + 3, prefix.size(), prefix) == 0 &&
        line.ends_with(")"))
      found.push_back(line.substr(eq + 3 + prefix.size(), line.size() - (eq + 3 + prefix.size()) - 1));
    begin = end + 1;
  }
  return found;
}

// Records the varyings of every fragment shaded at one pixel: lesson 1's shader otherwise.
struct RecordingShader {
  using Varyings = hello_texture::HelloTextureShader::Varyings;
  hello_texture::HelloTextureShader shader;
  glm::ivec2 pixel;
  std::vector<Varyings>* seen;

  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const { return shader.vertex(in); }
  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    if (f.pixel == pixel) seen->push_back(f.varyings);
    return shader.fragment(f);
  }
};

// Lesson 1's draw (hello_texture::draw_scene, examples/01_hello_texture/hello_texture.hpp: the
// same camera, model and culling at 640x480), its shader wrapped to record `pixel`'s varyings.
std::vector<RecordingShader::Varyings> varyings_at(glm::ivec2 pixel) {
  const glass::Texture texture = glass::load_texture(GLASS_IMAGES_DIR "/textures/chelsea_256.png");
  glass::RenderTarget target(640, 480);
  target.clear(glm::vec4(0.02f, 0.02f, 0.03f, 1.0f));
  const glm::mat4 projection = glm::perspective(glm::radians(45.0f), 640.0f / 480.0f, 0.1f, 100.0f);
  const glm::mat4 view = glm::lookAt(glm::vec3(2.6f, 2.0f, 3.4f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
  const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(-10.0f), glm::vec3(0, 1, 0));
  std::vector<RecordingShader::Varyings> seen;
  const RecordingShader shader{{projection * view * model, {&texture, {}}}, pixel, &seen};
  glass::draw(target, glass::make_cube(), shader, {.cull = glass::Cull::back});
  // The recording draws exactly lesson 1's image: the same scene as the program gdb runs.
  EXPECT_EQ(std::memcmp(target.image().pixels.data(), hello_texture::render(texture).image().pixels.data(),
                        target.image().pixels.size() * sizeof(target.image().pixels[0])),
            0)
      << "the recording draw is not lesson 1's scene any more: update varyings_at()";
  return seen;
}

TEST(Gdb, PrettyPrintersFormatGlmAndGlassTypes) {
  if (!have_gdb()) GTEST_SKIP() << "gdb is not installed (Debian: apt-get install gdb)";
  const Ran r = run(gdb_command("-ex 'print glass_gdb_probe_vec3' -ex 'print glass_gdb_probe_ivec2' "
                                "-ex 'print glass_gdb_probe_mat3' -ex 'print glass_gdb_probe_rect' "
                                "-ex 'print glass_gdb_probe_stats' /proc/" +
                                std::to_string(getpid()) + "/exe"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("= vec3(0.5, 0.25, 1)\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("= ivec2(160, 120)\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("= mat3(vec3(1, 2, 3), vec3(4, 5, 6), vec3(7, 8, 9))\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("= Rect [0, 640) x [0, 480)\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("= DrawStats: 12 triangles in, 6 rasterized, 1000 fragments shaded = {"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("triangles_culled = 0"), std::string::npos) << r.output;
}

// docs/debugging.md's recipe: GLASS_BREAK_AT stops the program (SIGTRAP) just before the shader call;
// glass-fragment selects the caller's frame, glass-shader runs on into HelloTextureShader::fragment
// for that same pixel, where the shader's argument `f` is printed.
// Under clang's AddressSanitizer (scripts/asan.sh's build) gdb's breakpoint on
// HelloTextureShader::fragment lands before the instrumented prologue has stored the
// arguments: `this` and `f` read as garbage there (seen: f = <error reading variable>). The recipe is for the ordinary builds;
// this test runs in the Release suite (step 1), where it is what a user does.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLASS_GDB_UNDER_CLANG_ASAN 1
#endif
#endif

TEST(Gdb, StopsInTheFragmentShaderOfTheChosenPixelAndPrintsItsVarying) {
  if (!have_gdb()) GTEST_SKIP() << "gdb is not installed (Debian: apt-get install gdb)";
#ifdef GLASS_GDB_UNDER_CLANG_ASAN
  GTEST_SKIP() << "under clang's AddressSanitizer the shader's arguments are not in place where gdb stops";
#endif
  const glm::ivec2 pixel{301, 187};  // on the cube's front face
  const std::vector<RecordingShader::Varyings> expected = varyings_at(pixel);
  ASSERT_EQ(expected.size(), 1u) << "the front face alone covers the pixel (back faces are culled)";

  const std::filesystem::path out = glass::testing::output_dir() / "gdb_test";
  const Ran r = run("GLASS_THREADS=1 GLASS_BREAK_AT=" + std::to_string(pixel.x) + "," + std::to_string(pixel.y) + " " +
                    gdb_command("-ex run -ex glass-fragment -ex 'print fragment.pixel' -ex glass-shader "
                                "-ex 'print f.pixel' -ex 'print f.varyings.texture_coord' -ex 'print f.varyings' "
                                "-ex kill --args " GDB_SUBJECT " '" +
                                out.string() + "'"));
  ASSERT_NE(r.output.find("received signal SIGTRAP"), std::string::npos) << "GLASS_BREAK_AT did not stop it:\n"
                                                                          << r.output;
  EXPECT_NE(r.output.find("in glass::process_fragment<hello_texture::HelloTextureShader>"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("hit Temporary breakpoint 1, hello_texture::HelloTextureShader::fragment"), std::string::npos)
      << r.output;
  const std::string at = std::to_string(pixel.x) + ", " + std::to_string(pixel.y);
  EXPECT_EQ(printed(r.output, "ivec2("), (std::vector<std::string>{at, at})) << "fragment.pixel, then f.pixel:\n"
                                                                             << r.output;

  // gdb prints a float with 9 significant digits, which reads back as exactly that float.
  const std::vector<std::string> uvs = printed(r.output, "vec2(");
  ASSERT_EQ(uvs.size(), 1u) << r.output;
  const std::string& uv = uvs[0];
  const std::size_t comma = uv.find(", ");
  ASSERT_NE(comma, std::string::npos) << r.output;
  EXPECT_EQ(std::strtof(uv.substr(0, comma).c_str(), nullptr), expected[0].texture_coord.x) << r.output;
  EXPECT_EQ(std::strtof(uv.substr(comma + 2).c_str(), nullptr), expected[0].texture_coord.y) << r.output;
  EXPECT_NE(r.output.find(" = {texture_coord = vec2(" + uv + ")}\n"), std::string::npos) << r.output;
}

TEST(Gdb, AMalformedBreakAtWarnsOnceAndRunsOn) {
  const std::filesystem::path out = glass::testing::output_dir() / "gdb_test_malformed";
  const Ran r = run("GLASS_BREAK_AT='160, 120' " GDB_SUBJECT " '" + out.string() + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string warning = "glass: warning: GLASS_BREAK_AT='160, 120' is not X,Y";
  const std::size_t at = r.output.find(warning);
  EXPECT_NE(at, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(warning, at + 1), std::string::npos) << "warned more than once:\n" << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "hello_texture.png"));
}

}  // namespace
