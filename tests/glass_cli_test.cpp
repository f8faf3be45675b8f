// The glass command (tools/glass), run as a subprocess: its options, its exit codes
// (0 done, 1 scene or render error, 2 usage error), its messages naming the bad value, and
// that it writes what it says (and nothing when it fails).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <scene/scene.hpp>
#include <image.hpp>

#include "test_util.hpp"
#include "../tools/glass/view_state.hpp"  // kPanelWidth: the window is the image and the panel beside it

extern char** environ;

#ifndef GLASS_CLI
TEST(GlassCli, NotBuilt) { GTEST_SKIP() << "the glass command is not built (GLASS_BUILD_TOOLS=OFF)"; }
#else

namespace {

namespace fs = std::filesystem;

fs::path out_dir() {
  const fs::path dir = glass::testing::output_dir() / "glass_cli";
  fs::create_directories(dir);
  return dir;
}

// A path under the test output folder no other test uses, with no file left from a last run.
fs::path fresh(const std::string& name) {
  const fs::path p = out_dir() / name;
  fs::remove_all(p);
  return p;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int code = -1;  // the exit status; 128 + the signal when killed by one
  std::string out, err;
};

// Runs `program` with `args`; `tag` names its captured stdout and stderr files. `unset`: names
// removed from the environment. stdout and stderr go to files (not pipes), so a long output
// cannot block the child.
Outcome run_program(const std::string& program, const std::vector<std::string>& args, const std::string& tag,
                    const fs::path& cwd = {}, const std::vector<std::string>& unset = {}) {
  const fs::path out = fresh(tag + ".stdout"), err = fresh(tag + ".stderr");
  std::vector<std::string> argv_s{program};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<char*> env;
  for (char** e = environ; *e; ++e) {
    bool keep = true;
    for (const std::string& name : unset) keep = keep && std::string(*e).rfind(name + "=", 0) != 0;
    if (keep) env.push_back(*e);
  }
  env.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  Outcome run;
  if (spawned != 0) {
    run.err = "posix_spawn failed: " + std::string(std::strerror(spawned));
    return run;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = read_text(out);
  run.err = read_text(err);
  return run;
}

Outcome run_glass(const std::vector<std::string>& args, const std::string& tag, const fs::path& cwd = {}) {
  return run_program(GLASS_CLI, args, tag, cwd);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// (A path, not a string sum: GCC 12 at -O3 gives that sum a false -Warray-bounds, and CI builds with -Werror.)
std::string minimal_scene() { return (fs::path(GLASS_SCENES_DIR) / "minimal.json").string(); }

// --- Usage: these need neither a scene file nor the renderer. --------------------------------

TEST(GlassCli, HelpExitsZeroAndListsTheCommandsAndOptions) {
  const Outcome top = run_glass({"--help"}, "help");
  EXPECT_EQ(top.code, 0) << top.err;
  for (const char* word : {"render", "views", "--version", "showcase"})
    EXPECT_TRUE(contains(top.out, word)) << word << "\n" << top.out;

  const Outcome render = run_glass({"render", "--help"}, "render_help");
  EXPECT_EQ(render.code, 0) << render.err;
  for (const char* option : {"--output", "--size", "--samples", "--threads", "--view", "--stats", "--trace-pixel",
                             "--trace-json", "--quiet"})
    EXPECT_TRUE(contains(render.out, option)) << option << "\n" << render.out;
}

TEST(GlassCli, VersionExitsZero) {
  const Outcome r = run_glass({"--version"}, "version");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "glass ")) << r.out;
}

struct BadUsage {
  std::vector<std::string> args;
  std::string named;  // what the message must name
};

class GlassCliBadUsage : public ::testing::TestWithParam<BadUsage> {};

// A usage error exits 2, names the offending value, and writes no image.
TEST_P(GlassCliBadUsage, ExitsTwoNamingTheValue) {
  std::string tag = "bad_usage_";
  for (char c : std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()))
    tag += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  const fs::path image = fresh(tag + ".png");
  std::vector<std::string> args{"render", "-o", image.string()};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  const Outcome r = run_glass(args, tag);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, GetParam().named)) << "stderr does not name " << GetParam().named << ":\n" << r.err;
  EXPECT_TRUE(contains(r.err, "glass: ")) << r.err;
  EXPECT_FALSE(fs::exists(image));
}

INSTANTIATE_TEST_SUITE_P(
    Values, GlassCliBadUsage,
    ::testing::Values(BadUsage{{"--size", "0x10"}, "0x10"}, BadUsage{{"--size", "abc"}, "abc"},
                      BadUsage{{"--size", "640x"}, "640x"}, BadUsage{{"--trace-pixel", "1"}, "'1'"},
                      BadUsage{{"--view", "nonsense"}, "nonsense"}, BadUsage{{"--samples", "3"}, "'3'"},
                      BadUsage{{"--no-such-option"}, "--no-such-option"},
                      BadUsage{{"--trace-json", "t.json"}, "--trace-pixel"},  // needs a pixel to trace
                      BadUsage{{"--rasterizer", "zigzag"}, "zigzag"}, BadUsage{{"--light", "1,2"}, "'1,2'"},
                      BadUsage{{"--color-format", "srgb8"}, "'srgb8'"},
                      // Outside the image (64x48, pixels 0..63 x 0..47): checked once the size is known.
                      BadUsage{{"--size", "64x48", "--trace-pixel", "64,10"}, "64,10"}));

// --color-format srgb8_alpha8 draws into an 8-bit target and saves its bytes: at one sample the
// PNG is the float target's, byte for byte (one encode, the same one); the EXR is those bytes decoded.
TEST(GlassCli, AnEightBitTargetSavesTheFloatTargetsPngBytes) {
  const fs::path floats = fresh("format_rgba32f.png"), bytes = fresh("format_srgb8.png"), exr = fresh("format_srgb8.exr");
  const std::vector<std::string> common{"render", "--size", "96x54", "--samples", "1", "-q"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = common;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  ASSERT_EQ(run_glass(with({"-o", floats.string()}), "format_rgba32f").code, 0);
  ASSERT_EQ(run_glass(with({"-o", bytes.string(), "--color-format", "srgb8_alpha8"}), "format_srgb8").code, 0);
  ASSERT_EQ(run_glass(with({"-o", exr.string(), "--color-format", "srgb8_alpha8"}), "format_srgb8_exr").code, 0);
  const glass::Image a = glass::load_image(floats, glass::ColorRole::data), b = glass::load_image(bytes, glass::ColorRole::data);
  EXPECT_TRUE(a.pixels == b.pixels);
  const glass::Image decoded = glass::load_image(exr);  // linear floats, as stored
  ASSERT_EQ(decoded.pixels.size(), b.pixels.size());
  const glass::Srgb8Tables& t = glass::srgb8_tables();
  std::size_t differ = 0;
  for (std::size_t i = 0; i < b.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c)  // b holds byte / 255 (OpenImageIO's conversion: within an ulp)
      differ += decoded.pixels[i][c] != t.decode[std::size_t(std::lround(b.pixels[i][c] * 255.0f))];
  EXPECT_EQ(differ, 0u);
}

TEST(GlassCli, AnUnknownImageExtensionIsAUsageError) {
  const fs::path image = fresh("unknown_extension.xyz");
  const Outcome r = run_glass({"render", "-o", image.string()}, "unknown_extension");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "unknown_extension.xyz")) << r.err;
  EXPECT_FALSE(fs::exists(image));
}

// --light moves the first point light: a scene without one says so, and writes nothing.
TEST(GlassCli, ALightForASceneWithoutPointLightsIsAnErrorNamingTheScene) {
  const fs::path scene = fresh("no_point_light.json"), image = fresh("no_point_light.png");
  std::ofstream(scene) << "{\"objects\": [{\"mesh\": \"cube\"}]}\n";
  const Outcome r = run_glass({"render", scene.string(), "-o", image.string(), "--light", "1,2,3"}, "no_point_light");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "no_point_light.json has no point light to move")) << r.err;
  EXPECT_FALSE(fs::exists(image));
}

// The two rasterizers and a moved light, from the command line: the scanline image is the
// half-space one's bits; the light changes the image.
TEST(GlassCliRender, RasterizerAndLightOptionsReachTheRender) {
  const fs::path halfspace = fresh("rasterizer_halfspace.png"), scanline = fresh("rasterizer_scanline.png"),
                 lit = fresh("light_moved.png");
  const std::vector<std::string> common{"render", "-q", minimal_scene(), "--size", "96x72"};
  const auto run = [&](std::vector<std::string> extra, const fs::path& out, const char* tag) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"-o", out.string()});
    const Outcome r = run_glass(args, tag);
    EXPECT_EQ(r.code, 0) << r.err;
  };
  run({}, halfspace, "rasterizer_halfspace");
  run({"--rasterizer", "scanline"}, scanline, "rasterizer_scanline");
  run({"--light", "-4,5,3"}, lit, "light_moved");
  const auto pixels = [](const fs::path& p) { return glass::load_image(p, glass::ColorRole::data).pixels; };
  EXPECT_EQ(pixels(scanline), pixels(halfspace));
  EXPECT_NE(pixels(lit), pixels(halfspace));
}

TEST(GlassCli, AnUnknownCommandIsAUsageError) {
  const Outcome r = run_glass({"paint"}, "unknown_command");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "paint")) << r.err;
}

TEST(GlassCli, AMissingSceneFileExitsOneNamingItAndWritesNothing) {
  const fs::path image = fresh("missing_scene.png");
  const std::string scene = (out_dir() / "no_such_folder" / "missing_scene.json").string();
  const Outcome r = run_glass({"render", scene, "-o", image.string()}, "missing_scene");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "glass: ")) << r.err;
  EXPECT_TRUE(contains(r.err, "missing_scene.json")) << r.err;
  EXPECT_FALSE(fs::exists(image));
}

// A mesh file instead of a scene: drawn with its own materials (model_scene), warnings on stderr;
// a material naming a missing texture: exit 1 naming the file, the material and the key, no image.
TEST(GlassCliRender, AMeshFileIsRenderedAsAuthoredOrRefusedNamingItsMaterial) {
  const auto write_obj = [](const std::string& name, const std::string& mtl) {
    const fs::path obj = out_dir() / (name + ".obj");
    std::ofstream(out_dir() / (name + ".mtl")) << mtl;
    std::ofstream(obj) << "mtllib " << name << ".mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                       << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl m\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";
    return obj;
  };
  glass::Image texel(1, 1);
  texel.at(0, 0) = glass::vec4(0.2f, 0.6f, 0.9f, 1);
  glass::save_image(out_dir() / "cli_quad_texture.png", texel);
  const fs::path image = fresh("mesh_file.png");
  const fs::path quad = write_obj("cli_quad", "newmtl m\nKd 1 1 1\nd 0.5\nmap_Kd cli_quad_texture.png\n");
  const Outcome r = run_glass({"render", quad.string(), "-o", image.string(), "--size", "64x48"}, "mesh_file");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "glass: warning: ")) << r.err;
  EXPECT_TRUE(contains(r.err, "cli_quad.obj: material 'm' has d 0.5: drawn opaque")) << r.err;
  ASSERT_TRUE(fs::exists(image));
  const glass::Image drawn = glass::load_image(image);
  const glass::vec4 centre = drawn.at(32, 24);
  EXPECT_GT(centre.b, centre.r);  // the texture's blue, lit
  EXPECT_NEAR(drawn.at(0, 0).r, 0.05f, 0.01f);  // model_scene's dark grey background
  // --shading overrides the file's materials' model ("shading" added to the overrides).
  const fs::path as_pbr = fresh("mesh_file_pbr.png");
  const Outcome p = run_glass({"render", quad.string(), "-o", as_pbr.string(), "--size", "64x48", "--shading", "pbr",
                               "--stats", "-q"}, "mesh_file_pbr");
  EXPECT_EQ(p.code, 0) << p.err;
  EXPECT_TRUE(contains(p.out, "cli_quad.obj / 'm'")) << p.out;
  EXPECT_TRUE(contains(p.out, "pbr+texture+directional")) << p.out;

  const fs::path lost_image = fresh("mesh_file_lost.png");
  const fs::path lost = write_obj("cli_lost", "newmtl m\nKd 1 1 1\nmap_Kd no_such_texture.png\n");
  const Outcome e = run_glass({"render", lost.string(), "-o", lost_image.string()}, "mesh_file_lost");
  EXPECT_EQ(e.code, 1) << e.err;
  EXPECT_TRUE(contains(e.err, "cli_lost.obj: material 'm', map_Kd: cannot read image")) << e.err;
  EXPECT_FALSE(fs::exists(lost_image));
}

TEST(GlassCliRender, AMeshFileInCapitalsIsStillAMeshFile) {
  const fs::path obj = out_dir() / "CLI_QUAD.OBJ";
  std::ofstream(obj) << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n";
  const fs::path image = fresh("capitals.png");
  const Outcome r = run_glass({"render", obj.string(), "-o", image.string(), "--size", "32x24", "-q"}, "capitals");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(image));
}

TEST(GlassCliRender, CameraPicksAGltfFilesCameraOrIsRefusedNamingTheCount) {
  // A triangle and one perspective camera, as a .gltf with its buffer as a data URI.
  const fs::path gltf = out_dir() / "cli_camera.gltf";
  std::ofstream(gltf) << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],)"
                         R"("nodes":[{"mesh":0},{"camera":0,"translation":[0,0,3]}],)"
                         R"("cameras":[{"name":"front","type":"perspective","perspective":{"yfov":0.8,"znear":0.1}}],)"
                         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
                         R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)"
                         R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],)"
                         R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
                         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}]})";
  const fs::path image = fresh("cli_camera.png");
  const Outcome ok = run_glass({"render", gltf.string(), "--camera", "0", "-o", image.string(), "--size", "32x24", "-q"}, "camera_ok");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(image));
  const fs::path none = fresh("cli_camera_none.png");
  const Outcome bad = run_glass({"render", gltf.string(), "--camera", "3", "-o", none.string()}, "camera_bad");
  EXPECT_EQ(bad.code, 1) << bad.err;
  EXPECT_TRUE(contains(bad.err, "cli_camera.gltf: camera 3 does not exist: the scene places 1 camera (0 'front')")) << bad.err;
  EXPECT_FALSE(fs::exists(none));
  const Outcome negative = run_glass({"render", gltf.string(), "--camera", "-1", "-o", none.string()}, "camera_negative");
  EXPECT_EQ(negative.code, 2) << negative.err;
  const Outcome scene = run_glass({"render", minimal_scene(), "--camera", "0", "-o", none.string()}, "camera_scene");
  EXPECT_EQ(scene.code, 1) << scene.err;
  EXPECT_TRUE(contains(scene.err, "a camera number picks a glTF file's own camera")) << scene.err;
  EXPECT_FALSE(fs::exists(none));
}

TEST(GlassView, TheLoadersWarningsAreOnStderrAsGlassRenderPrintsThem) {
  // Read before any window opens: without a display, the warnings are said, then the error.
  const fs::path obj = out_dir() / "view_warned.obj";
  std::ofstream(out_dir() / "view_warned.mtl") << "newmtl m\nKd 1 1 1\nd 0.5\n";
  std::ofstream(obj) << "mtllib view_warned.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nusemtl m\nf 1 2 3\n";
  const Outcome r = run_program(GLASS_CLI, {"view", obj.string()}, "view_warned", {}, {"DISPLAY", "WAYLAND_DISPLAY", "SDL_VIDEODRIVER"});
  EXPECT_EQ(r.code, 1) << r.err;
#ifdef GLASS_CLI_HAS_VIEW
  EXPECT_TRUE(contains(r.err, "glass view: warning: " + obj.string() + ": material 'm' has d 0.5: drawn opaque")) << r.err;
#endif
}

TEST(GlassCli, ASceneFileErrorExitsOneWithTheParsersMessage) {
  const fs::path image = fresh("syntax_error.png");
  const std::string scene = std::string(GLASS_SCENES_DIR) + "/bad/syntax_error.json";
  const Outcome r = run_glass({"render", scene, "-o", image.string()}, "syntax_error");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("glass: ", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, "syntax_error.json:")) << r.err;  // file:line:column
  EXPECT_FALSE(fs::exists(image));
}

TEST(GlassCli, ViewsListsEveryViewOneALine) {
  const Outcome r = run_glass({"views"}, "views");
  EXPECT_EQ(r.code, 0) << r.err;
  std::vector<std::string> first_words;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string word;
    words >> word;
    first_words.push_back(word);
  }
  // All 12, quads (the last) included: the list stopped at wireframe until glass view cycled them.
  constexpr int kViews = int(glass::View::quads) + 1;
  ASSERT_EQ(first_words.size(), std::size_t(kViews)) << r.out;
  for (int v = 0; v < kViews; ++v) EXPECT_EQ(first_words[std::size_t(v)], glass::view_name(glass::View(v))) << r.out;
  // Every name it lists is one --view accepts.
  for (const std::string& name : first_words) EXPECT_NO_THROW(glass::parse_view(name)) << name;
}

// --- Rendering: these need the scene file parser and render(); they fail while either is missing.

// Loads a PNG the command wrote, failing the test (not throwing) when it cannot.
::testing::AssertionResult png_of_size(const fs::path& p, int width, int height, glass::Image* out = nullptr) {
  if (!fs::exists(p)) return ::testing::AssertionFailure() << p << " was not written";
  try {
    glass::Image image = glass::load_image(p);
    if (image.width != width || image.height != height)
      return ::testing::AssertionFailure() << p << " is " << image.width << "x" << image.height << ", not " << width
                                           << "x" << height;
    if (out) *out = std::move(image);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << e.what();
  }
  return ::testing::AssertionSuccess();
}

TEST(GlassCliRender, WritesAPngOfTheRequestedSize) {
  const fs::path image = fresh("minimal_96x64.png");
  const Outcome r = run_glass({"render", minimal_scene(), "-o", image.string(), "--size", "96x64"}, "render_size");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(png_of_size(image, 96, 64));
  EXPECT_TRUE(contains(r.out, image.string())) << r.out;  // "wrote <path> (96x64, ...)"
  EXPECT_FALSE(contains(r.err, "rendering [")) << "a progress bar on a stderr that is not a terminal";
}

// A scene that parses but cannot be drawn (its mesh file is missing): exit 1 naming the file,
// and no image.
TEST(GlassCliRender, ARenderErrorExitsOneNamingItAndWritesNothing) {
  const fs::path scene = fresh("missing_mesh_file.json"), image = fresh("missing_mesh_file.png");
  std::ofstream(scene) << R"({"objects": [{"mesh": {"file": "no_such_mesh.obj"}}]})";
  const Outcome r = run_glass({"render", scene.string(), "-o", image.string(), "--size", "32x24"}, "missing_mesh_file");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("glass: ", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, "no_such_mesh.obj")) << r.err;
  EXPECT_FALSE(fs::exists(image));
}

TEST(GlassCliRender, ADebugViewWritesItsImage) {
  const fs::path image = fresh("minimal_normals.png");
  const Outcome r = run_glass({"render", minimal_scene(), "-o", image.string(), "--size", "48x32", "--view", "normals",
                               "--threads", "1", "--quiet"},
                              "render_view");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(png_of_size(image, 48, 32));
  EXPECT_EQ(r.out, "") << "--quiet printed something";
}

TEST(GlassCliRender, StatsPrintsTheCountersAndTheVariants) {
  const fs::path image = fresh("minimal_stats.png");
  const Outcome r = run_glass({"render", minimal_scene(), "-o", image.string(), "--size", "64x48", "--stats"}, "stats");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : {"vertices shaded", "triangles in", "triangles clipped", "triangles culled",
                           "triangles rasterized", "fragments generated", "fragments depth-passed", "fragments shaded",
                           "texture samples", "texels fetched", "lighting evaluations", "tangent frames generated",
                           "varying floats interpolated", "mip levels built", "depth buffers allocated",
                           "shader variants", "time"})
    EXPECT_TRUE(contains(r.out, name)) << name << "\n" << r.out;
  // The scene draws something: the fragments-shaded row is not zero.
  std::istringstream lines(r.out);
  bool found = false;
  for (std::string line; std::getline(lines, line);)
    if (contains(line, "fragments shaded")) {
      found = true;
      EXPECT_GT(std::stoull(line.substr(line.find_last_of(' ') + 1)), 0u) << line;
    }
  EXPECT_TRUE(found) << r.out;
}

TEST(GlassCliRender, TracePixelPrintsTheFragmentsAndTheJsonParses) {
  // The centre pixel, which minimal.json's cube (at the origin, the camera looking at it) covers:
  // checked below in the image the same run writes.
  const glass::ivec2 p{32, 24};
  const std::string pixel = std::to_string(p.x) + "," + std::to_string(p.y);
  const fs::path image = fresh("minimal_trace.png"), json = fresh("minimal_trace.json");
  const Outcome r = run_glass({"render", minimal_scene(), "-o", image.string(), "--size", "64x48", "--trace-pixel",
                               pixel, "--trace-json", json.string(), "--quiet"},
                              "trace");
  ASSERT_EQ(r.code, 0) << r.err;
  glass::Image img;
  ASSERT_TRUE(png_of_size(image, 64, 48, &img));
  ASSERT_NE(img.at(p.x, p.y), img.at(0, 0)) << "the cube does not cover pixel " << pixel
      << " (it has the corner's colour)";
  // --quiet: stdout is the trace alone, which names the pixel and shows at least one fragment.
  EXPECT_TRUE(contains(r.out, std::to_string(p.x)) && contains(r.out, std::to_string(p.y))) << r.out;
  EXPECT_TRUE(contains(r.out, "fragment 0")) << r.out;

  ASSERT_TRUE(fs::exists(json));
  for (const fs::directory_entry& e : fs::directory_iterator(out_dir()))  // written atomically: no temporary left
    EXPECT_FALSE(e.path().filename().string().starts_with("minimal_trace.json.")) << e.path();
  const std::string text = read_text(json);
  ASSERT_TRUE(nlohmann::json::accept(text)) << "not valid JSON:\n" << text.substr(0, 400);
  const nlohmann::json doc = nlohmann::json::parse(text);
  ASSERT_TRUE(doc.is_object()) << text.substr(0, 400);
  ASSERT_TRUE(doc.contains("fragments")) << text.substr(0, 400);
  EXPECT_GE(doc["fragments"].size(), 1u) << "no fragment at a pixel the cube covers";
}

// `glass` alone renders the showcase into out/showcase.png (in the working directory).
TEST(GlassCliRender, NoCommandRendersTheShowcaseIntoOut) {
  const fs::path cwd = fresh("no_command");
  fs::create_directories(cwd);
  const Outcome r = run_glass({}, "no_command", cwd);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(cwd / "out" / "showcase.png")) << r.out;
}

// --- glass view (tools/glass/view.hpp): the window, under Xvfb, driven by a script. ------------

#ifdef GLASS_CLI_HAS_VIEW
bool have_xvfb() { return run_program("sh", {"-c", "command -v xvfb-run"}, "which_xvfb").code == 0; }

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// The arguments of the `glass render` command the viewer printed for screenshot `name`
// ("wrote NAME: glass render ..."), from "render" on.
std::vector<std::string> printed_command(const std::string& out, const std::string& name) {
  const std::string marker = "wrote " + name + ": glass render";
  const std::size_t at = out.find(marker);
  if (at == std::string::npos) return {};
  const std::size_t begin = at + marker.size() - std::string("render").size();
  return words_of(out.substr(begin, out.find('\n', begin) - begin));
}

// The bytes of an 8-bit PNG, as loaded raw (ColorRole::data: each value v / 255).
std::vector<glass::vec4> png_values(const fs::path& path) { return glass::load_image(path, glass::ColorRole::data).pixels; }
#endif

TEST(GlassView, WithoutADisplayExitsOneAndSaysWhy) {
  const Outcome r = run_program(GLASS_CLI, {"view", minimal_scene()}, "view_no_display", {},
                                {"DISPLAY", "WAYLAND_DISPLAY", "SDL_VIDEODRIVER"});
  EXPECT_EQ(r.code, 1) << r.err;
#ifdef GLASS_CLI_HAS_VIEW
  EXPECT_TRUE(contains(r.err, "glass view needs a display")) << r.err;
  EXPECT_TRUE(contains(r.err, "xvfb-run")) << r.err;
#else
  EXPECT_TRUE(contains(r.err, "built without SDL2")) << r.err;
#endif
}

#ifdef GLASS_CLI_HAS_VIEW
TEST(GlassView, ABadScriptLineIsNamedByFileAndLine) {
  const fs::path script = fresh("view_bad_script.txt");
  std::ofstream(script) << "drag 10 0\n# a comment\norbit 3\n";
  const Outcome r = run_program(GLASS_CLI, {"view", minimal_scene(), "--script", script.string()}, "view_bad_script", {},
                                {"DISPLAY", "WAYLAND_DISPLAY", "SDL_VIDEODRIVER"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, script.string() + ":3: unknown command 'orbit'")) << r.err;
}

// The window under Xvfb, driven by a script through SDL's event queue as a hand would drive it:
// a screenshot at the scene's own camera equals `glass render` of the scene; after an orbit, a
// zoom and the keys for shading, filter, samples and view, each key says what it did, the
// screenshot equals the `glass render` command the viewer printed, bit for bit, and the window's
// own pixels, read back from it, are that screenshot's bytes.
TEST(GlassView, ScriptedWindowMatchesGlassRenderBitForBit) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian's xvfb; scripts/setup.sh installs it)";
  const fs::path dir = out_dir() / "view";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "script.txt") << "screenshot home.png\n"
                                       "drag 40 -15\nwheel 2\ndrag 12 -6 middle\ndrag 30 10 right\n"
                                       "key m\nkey m\nkey f\nkey n\nkey x\nkey v\nkey v\n"
                                       "screenshot moved.png\ngrab window.png\nquit\n";
  const Outcome r = run_program("xvfb-run", {"-a", GLASS_CLI, "view", minimal_scene(), "--size", "160x90", "--script", "script.txt"},
                                "view_script", dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  for (const char* said : {"shading: unlit\n", "shading: flat\n", "filter: nearest\n", "samples at rest: ",
                           "rasterizer: scanline\n", "view: depth\n", "view: normals\n"})
    EXPECT_TRUE(contains(r.out, said)) << said << "\n" << r.out;

  // At home: the scene's own camera, so plain `glass render` gives the same file.
  const Outcome home = run_glass({"render", "-q", minimal_scene(), "-o", (dir / "home_render.png").string(), "--size", "160x90"},
                                 "view_home_render");
  ASSERT_EQ(home.code, 0) << home.err;
  EXPECT_EQ(png_values(dir / "home.png"), png_values(dir / "home_render.png"));

  const std::vector<std::string> command = printed_command(r.out, "moved.png");
  ASSERT_GT(command.size(), 1u) << r.out;
  for (const char* option : {"--eye", "--target", "--light", "--shading", "--filter", "--rasterizer", "--samples", "--view"})
    EXPECT_NE(std::find(command.begin(), command.end(), option), command.end()) << option << " in " << r.out;
  const auto target = std::find(command.begin(), command.end(), "--target");
  ASSERT_TRUE(target != command.end() && target + 1 != command.end());
  EXPECT_NE(target[1], "0,0,0") << "the middle drag pans the target";
  std::vector<std::string> args = command;  // "render", the scene, the options
  const auto output = std::find(args.begin(), args.end(), "-o");
  ASSERT_TRUE(output != args.end() && output + 1 != args.end()) << r.out;
  output[1] = "moved_render.png";  // beside the viewer's, not over it
  const Outcome again = run_glass(args, "view_moved_render", dir);
  ASSERT_EQ(again.code, 0) << again.err;
  const std::vector<glass::vec4> moved = png_values(dir / "moved.png");
  EXPECT_EQ(moved, png_values(dir / "moved_render.png")) << "the printed command gives the screenshot's bits";
  EXPECT_NE(moved, png_values(dir / "home.png")) << "the camera and the view moved";
  EXPECT_EQ(png_values(dir / "window.png"), moved) << "the window shows the screenshot's bytes";
}

// The Keys tab (key h) in the real window: what each key does wraps within the panel, beside
// the keys. A table fitted to its content once gave that column no width, so each description
// ran down the panel one character a line: the text then never reached the panel's right half,
// and ran off its bottom.
TEST(GlassView, TheKeysTabWrapsEachDescriptionAcrossThePanel) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian's xvfb; scripts/setup.sh installs it)";
  const fs::path dir = out_dir() / "view_keys";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "script.txt") << "key h\ngrab_window keys.png\nquit\n";
  const int image_w = 160, h = 600;
  const Outcome r = run_program("xvfb-run", {"-a", GLASS_CLI, "view", minimal_scene(), "--size",
                                             std::to_string(image_w) + "x" + std::to_string(h), "--script", "script.txt"},
                                "view_keys", dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "glass view: the mouse and the keys")) << r.out;  // h prints them too
  glass::Image window;
  ASSERT_TRUE(png_of_size(dir / "keys.png", image_w + glass_cli::kPanelWidth, h, &window));
  // ImGui's text is white (its dark style), the panel's background dark grey.
  int rightmost = -1, lowest = -1;
  for (int y = 0; y < h; ++y)
    for (int x = image_w; x < image_w + glass_cli::kPanelWidth; ++x) {
      const glass::vec4 p = window.at(x, y);
      if (p.r > 0.9f && p.g > 0.9f && p.b > 0.9f) rightmost = std::max(rightmost, x - image_w), lowest = std::max(lowest, y);
    }
  EXPECT_GT(rightmost, glass_cli::kPanelWidth * 3 / 4) << "no text in the panel's right quarter: the descriptions do not wrap across it";
  EXPECT_LT(lowest, h - 40) << "the keys' text runs to the panel's bottom (it ends about 100 pixels above it)";
}

// The overlay's numbers (the script's `stats`: what the Frame and Statistics tabs show) after each
// key, on the showcase: the filter key changes the texels each sample fetches (nearest 1,
// bilinear 4), the shading key every object's shader variant, the view key the variants to the
// debug view's, and the samples key the samples at rest.
std::map<std::string, std::string> overlay_numbers(const fs::path& path) {
  std::map<std::string, std::string> numbers;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);) {
    const std::size_t colon = line.find(": "), space = line.rfind(' ');
    if (line.rfind("variant ", 0) == 0 && colon != std::string::npos)
      numbers[line.substr(0, colon)] = line.substr(colon + 2);
    else if (space != std::string::npos)
      numbers[line.substr(0, space)] = line.substr(space + 1);
  }
  return numbers;
}

TEST(GlassView, EachKeyChangesWhatItClaimsInTheOverlaysNumbers) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian's xvfb; scripts/setup.sh installs it)";
  const fs::path dir = out_dir() / "view_keys";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "script.txt") << "stats scene.txt\nkey f\nstats nearest.txt\nkey f\nstats bilinear.txt\n"
                                       "key m\nstats unlit.txt\nkey v\nstats depth.txt\nkey n\nstats samples.txt\nquit\n";
  const Outcome r = run_program("xvfb-run", {"-a", GLASS_CLI, "view", "--size", "160x90", "--script", "script.txt"},
                                "view_keys", dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const auto scene = overlay_numbers(dir / "scene.txt"), nearest = overlay_numbers(dir / "nearest.txt"),
             bilinear = overlay_numbers(dir / "bilinear.txt"), unlit = overlay_numbers(dir / "unlit.txt"),
             depth = overlay_numbers(dir / "depth.txt"), samples = overlay_numbers(dir / "samples.txt");
  ASSERT_EQ(scene.at("samples"), "4") << "the showcase's own samples at rest";
  const std::uint64_t taps = std::stoull(nearest.at("texture samples"));
  ASSERT_GT(taps, 0u);
  EXPECT_EQ(std::stoull(nearest.at("texels fetched")), taps) << "nearest: one texel a sample";
  EXPECT_EQ(std::stoull(bilinear.at("texels fetched")), 4 * std::stoull(bilinear.at("texture samples"))) << "bilinear: four";
  EXPECT_GT(std::stoull(scene.at("texels fetched")), 4 * std::stoull(scene.at("texture samples"))) << "the scene's trilinear";
  EXPECT_EQ(scene.at("variant phong sphere"), "phong+specular+point+directional");
  int objects = 0;
  for (const auto& [key, value] : unlit)
    if (key.rfind("variant ", 0) == 0) {
      ++objects;
      EXPECT_TRUE(value == "unlit" || value == "unlit+texture") << key << ": " << value;
      EXPECT_EQ(depth.at(key), "debug:depth") << key;
    }
  EXPECT_EQ(objects, 6) << "the showcase's six objects";
  EXPECT_EQ(std::stoull(depth.at("texels fetched")), 0u) << "the depth view samples no texture";
  EXPECT_EQ(samples.at("samples"), "16") << "n: 4 samples at rest, then 16";
}

// A click selects a pixel: the viewer prints its history, and `trace PATH` (the j key) saves it
// as JSON with the `glass render --trace-pixel` command that writes the same document. After the
// view changes (the shading, the camera), the saved history is of what the window shows then.
TEST(GlassView, AClickedPixelsHistoryIsGlassRendersTrace) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian's xvfb; scripts/setup.sh installs it)";
  const fs::path dir = out_dir() / "view_click";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "script.txt") << "click 80 45\ntrace home.json\n"
                                       "key m\nkey m\nkey m\ndrag 25 0\ntrace moved.json\n"
                                       "click 3 3\ntrace background.json\nquit\n";
  const Outcome r = run_program("xvfb-run", {"-a", GLASS_CLI, "view", minimal_scene(), "--size", "160x90", "--script", "script.txt"},
                                "view_click", dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "pixel 80,45: ")) << r.out;
  EXPECT_TRUE(contains(r.out, "fragment 0: draw 0, triangle ")) << "the history is printed:\n" << r.out;
  for (const char* name : {"home.json", "moved.json", "background.json"}) {
    SCOPED_TRACE(name);
    std::vector<std::string> args = printed_command(r.out, name);
    ASSERT_GT(args.size(), 1u) << r.out;
    const auto json = std::find(args.begin(), args.end(), "--trace-json");
    ASSERT_TRUE(json != args.end() && json + 1 != args.end()) << r.out;
    json[1] = std::string("render_") + name;
    args.insert(args.begin() + 1, "-q");
    const Outcome again = run_glass(args, std::string("view_click_") + name, dir);
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_EQ(read_text(dir / name), read_text(dir / (std::string("render_") + name)));
  }
  const nlohmann::json home = nlohmann::json::parse(read_text(dir / "home.json"));
  const nlohmann::json moved = nlohmann::json::parse(read_text(dir / "moved.json"));
  EXPECT_GE(home["fragments"].size(), 1u) << "the cube covers pixel 80,45";
  EXPECT_NE(home, moved) << "Gouraud shading and an orbit change the history";
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "background.json"))["fragments"].size(), 0u) << "no triangle at 3,3";
}

// Saving the scene file reloads it; a save with an error keeps the last good scene on screen,
// says where the error is (file:line:column, as glass render does) and keeps running.
TEST(GlassView, ABrokenSaveKeepsTheLastGoodSceneAndSaysWhere) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian's xvfb; scripts/setup.sh installs it)";
  const fs::path dir = out_dir() / "view_reload";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string good = read_text(minimal_scene());
  std::ofstream(dir / "scene.json") << good;
  std::ofstream(dir / "broken.json") << "{\n  \"camera\": {\"eye\": [3, 2.5, 4]},\n  \"objects\": [\n    {\"mesh\": \"cube\",\n  ]\n}\n";
  std::string red = good;
  red.replace(red.find("{\"mesh\": \"cube\"}"), std::string("{\"mesh\": \"cube\"}").size(),
              "{\"mesh\": \"cube\", \"material\": {\"diffuse\": [1, 0.1, 0.1]}}");
  std::ofstream(dir / "red.json") << red;
  std::ofstream(dir / "script.txt") << "screenshot before.png\ncopy broken.json scene.json\nscreenshot broken.png\n"
                                       "copy red.json scene.json\nscreenshot red.png\nquit\n";
  const Outcome r = run_program("xvfb-run", {"-a", GLASS_CLI, "view", "scene.json", "--size", "160x90", "--script", "script.txt"},
                                "view_reload", dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "scene.json:5:3: JSON syntax error")) << r.err;
  EXPECT_TRUE(contains(r.err, "kept the last good scene")) << r.err;
  EXPECT_TRUE(contains(r.out, "reloaded scene.json")) << r.out;
  const std::vector<glass::vec4> before = png_values(dir / "before.png");
  EXPECT_EQ(png_values(dir / "broken.png"), before) << "the broken save left the last good scene on screen";
  std::ofstream(dir / "scene.json") << red;  // what the viewer drew last, rendered by glass render
  const Outcome render = run_glass({"render", "-q", "scene.json", "-o", "red_render.png", "--size", "160x90"}, "view_reload_render", dir);
  ASSERT_EQ(render.code, 0) << render.err;
  const std::vector<glass::vec4> after = png_values(dir / "red.png");
  EXPECT_EQ(after, png_values(dir / "red_render.png")) << "the good save is drawn as glass render draws it";
  EXPECT_NE(after, before);
}
#endif

}  // namespace

#endif  // GLASS_CLI
