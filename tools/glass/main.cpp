// glass: renders a scene file, or the built-in showcase, from the command line.
//
//   glass                                    the showcase, into out/showcase.png
//   glass render scene.json                  the outputs the scene lists (none: out/scene.png)
//   glass render scene.json -o a.png --size 800x600 --samples 4 --view normals
//   glass render scene.json --stats          what the pipeline did, the shader variants, the time
//   glass render scene.json --trace-pixel 320,240 --trace-json trace.json
//   glass render scene.json --eye 0,1,3 --target 0,0,0   another camera position (as glass view prints)
//   glass render model.glb                   a mesh file with its own materials, framed, lit (model_scene)
//   glass views                              the debug views, one a line
//   glass view scene.json                    a window onto it (view.hpp): orbit, views, screenshots
//
// Exit codes: 0 done; 1 the scene or the render failed (a glass::Error, printed as
// "glass: <what>" on stderr); 2 the command line is wrong (the message names the value).
// Nothing is written unless the render succeeds, and then atomically (save_image).
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include <error.hpp>
#include <pipeline/setup.hpp>
#include <scene/render.hpp>
#include <scene/scene_file.hpp>
#include <image.hpp>

#include "overrides.hpp"
#include "progress.hpp"
#include "view.hpp"
#include "write_file.hpp"

#ifndef GLASS_VERSION
#define GLASS_VERSION "unknown"
#endif

namespace glass_cli {

namespace fs = std::filesystem;
using glass::View;

// A whole non-negative decimal integer: no sign, no space, nothing after it.
std::optional<int> parse_int(std::string_view s) {
  if (s.empty() || !std::isdigit(static_cast<unsigned char>(s.front()))) return std::nullopt;
  int value = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (error != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

// "640x480" (separator 'x') or "320,240" (','): two whole integers.
std::optional<glass::ivec2> parse_pair(std::string_view s, char separator) {
  const std::size_t at = s.find(separator);
  if (at == std::string_view::npos) return std::nullopt;
  const std::optional<int> a = parse_int(s.substr(0, at)), b = parse_int(s.substr(at + 1));
  if (!a || !b) return std::nullopt;
  return glass::ivec2(*a, *b);
}

std::string in_quotes(std::string_view s) { return glass::detail::in_quotes(s); }

// CLI11 validators: an empty string accepts the value, anything else is the error message
// (CLI11 prefixes the option's name). Every message names the value.
CLI::Validator size_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const std::optional<glass::ivec2> size = parse_pair(s, 'x');
        if (!size) return in_quotes(s) + " is not WIDTHxHEIGHT (e.g. 640x480)";
        if (size->x < 1 || size->y < 1 || size->x > glass::kMaxViewportSize || size->y > glass::kMaxViewportSize)
          return in_quotes(s) + ": each side must be 1 to " + std::to_string(glass::kMaxViewportSize);
        return {};
      },
      "");
}

CLI::Validator int_check(int lo, int hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        const std::optional<int> n = parse_int(s);
        if (!n || *n < lo || *n > hi)
          return in_quotes(s) + " is not a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
        return {};
      },
      "");
}

CLI::Validator samples_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const std::optional<int> n = parse_int(s);
        if (!n || (*n != 1 && *n != 4 && *n != 16 && *n != 64)) return in_quotes(s) + " is not 1, 4, 16 or 64";
        return {};
      },
      "");
}

CLI::Validator color_format_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (!glass::parse_color_format(s)) return in_quotes(s) + " is not rgba32f or srgb8_alpha8";
        return {};
      },
      "");
}

CLI::Validator pixel_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (!parse_pair(s, ',')) return in_quotes(s) + " is not X,Y (e.g. 320,240)";
        return {};
      },
      "");
}

// "X,Y,Z": three finite floats (strtof: a shortest round-trip decimal gives the float back exactly).
std::optional<glass::vec3> parse_triple(const std::string& s) {
  glass::vec3 v;
  const char* at = s.c_str();
  for (int k = 0; k < 3; ++k) {
    char* end = nullptr;
    v[k] = std::strtof(at, &end);
    if (end == at || !std::isfinite(v[k]) || *end != (k < 2 ? ',' : '\0')) return std::nullopt;
    at = end + 1;
  }
  return v;
}

CLI::Validator triple_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (!parse_triple(s)) return in_quotes(s) + " is not X,Y,Z (three finite numbers, e.g. 0,1.5,3)";
        return {};
      },
      "");
}

CLI::Validator shading_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (!parse_shading(s)) return in_quotes(s) + " is not a shading model (unlit, flat, gouraud, phong, normal_mapped)";
        return {};
      },
      "");
}

CLI::Validator filter_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        for (const std::string_view f : kFilters)
          if (s == f) return {};
        return in_quotes(s) + " is not a filter (nearest, bilinear, trilinear, anisotropic)";
      },
      "");
}

CLI::Validator rasterizer_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (!parse_rasterizer(s)) return in_quotes(s) + " is not a rasterizer (halfspace, scanline)";
        return {};
      },
      "");
}

CLI::Validator view_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        try {
          glass::parse_view(s);
        } catch (const glass::Error& e) {
          return e.what();  // "unknown view 'x' (views: color, depth, ...)"
        }
        return {};
      },
      "");
}

// save_image's extensions (image.hpp), checked before rendering so a typo costs no render.
CLI::Validator image_path_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::string ext = fs::path(s).extension().string();
        for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
        for (const char* known : {".png", ".jpg", ".jpeg", ".tga", ".bmp", ".exr", ".tif", ".tiff"})
          if (ext == known) return {};
        return in_quotes(s) + ": not an image file name (.png, .jpg, .tga, .bmp: 8-bit sRGB; .exr, .tif: float)";
      },
      "");
}

struct RenderArgs {
  std::string scene;  // empty: the showcase
  std::string output, size, samples, threads, view, trace_pixel, trace_json, eye, target, light, shading, filter, rasterizer,
      color_format, camera;
  bool stats = false, quiet = false;
};

// "640x480, 4 samples"
std::string image_size(const glass::Image& image, int samples) {
  std::string s = std::to_string(image.width) + "x" + std::to_string(image.height);
  if (samples > 1) s += ", " + std::to_string(samples) + " samples";
  return s;
}

// --stats: DrawStats and SimulationCounters as a table, with the names operator<< uses.
// `image`: which image the numbers are of (render_outputs returns one render's).
void print_stats(const glass::RenderResult& r, int samples, const fs::path& image) {
  const auto row = [](const char* name, std::uint64_t value) {
    std::printf("  %-28s %12llu\n", name, static_cast<unsigned long long>(value));
  };
  const glass::DrawStats& s = r.stats;
  std::printf("pipeline (all draws of %s", image.string().c_str());
  if (samples > 1) std::printf(", at %d samples per pixel", samples);
  std::printf(")\n");
  for (const auto& [name, member] : glass::kDrawStatFields) row(name, s.*member);
  std::printf("simulated effects\n");
  for (const auto& [name, member] : glass::kCounterFields) row(name, r.counters.*member);
  std::printf("shader variants\n");
  for (std::size_t i = 0; i < r.variants.size(); ++i) {
    std::string name = r.drawn.empty() ? std::string() : r.drawn[i % r.drawn.size()];
    if (name.empty()) name = "object " + std::to_string(i % std::max<std::size_t>(r.drawn.size(), 1));
    std::printf("  %-28s %s\n", name.c_str(), r.variants[i].c_str());
  }
  std::printf("time (loading included) %19.3f s\n", r.seconds);
}

int run_render(const RenderArgs& args) {
  glass::ModelSceneOptions model;
  if (!args.camera.empty()) {
    if (args.scene.empty()) throw CLI::ValidationError("--camera", "picks a glTF file's camera: name the file");
    model.camera = *parse_int(args.camera);
  }
  glass::Scene scene = args.scene.empty() ? glass::showcase_scene() : glass::load_scene(args.scene, model);
  if (!args.eye.empty()) scene.camera.eye = *parse_triple(args.eye);
  if (!args.target.empty()) scene.camera.target = *parse_triple(args.target);
  if (!args.light.empty()) move_first_light(scene, *parse_triple(args.light));
  if (!args.shading.empty()) override_shading(scene, glass::Scene(scene), *parse_shading(args.shading));
  if (!args.filter.empty()) override_filter(scene, args.filter);
  const std::string stem = args.scene.empty() ? "showcase" : fs::path(args.scene).stem().string();

  glass::RenderOptions options;
  if (!args.size.empty()) {
    const glass::ivec2 size = *parse_pair(args.size, 'x');
    options.width = size.x;
    options.height = size.y;
  }
  if (!args.samples.empty()) options.samples = *parse_int(args.samples);
  // A trace follows one sample per pixel (render() refuses more): unless --samples says
  // otherwise, trace a one-sample render of a supersampled scene rather than fail.
  if (!args.trace_pixel.empty() && args.samples.empty() && scene.settings.samples != 1) {
    if (!args.quiet)
      std::fprintf(stderr, "glass: tracing with 1 sample per pixel (the scene asks for %d)\n", scene.settings.samples);
    options.samples = 1;
  }
  if (!args.threads.empty()) options.threads = *parse_int(args.threads);
  if (!args.view.empty()) options.view = glass::parse_view(args.view);
  if (!args.rasterizer.empty()) options.rasterizer = *parse_rasterizer(args.rasterizer);
  if (!args.color_format.empty()) options.color_format = glass::parse_color_format(args.color_format);
  const int width = options.width.value_or(scene.settings.width);
  const int height = options.height.value_or(scene.settings.height);
  const int samples = options.samples.value_or(scene.settings.samples);
  if (!args.trace_pixel.empty()) {
    const glass::ivec2 p = *parse_pair(args.trace_pixel, ',');
    if (p.x >= width || p.y >= height)
      throw CLI::ValidationError("--trace-pixel", in_quotes(args.trace_pixel) + " is outside the " +
                                                      std::to_string(width) + "x" + std::to_string(height) + " image");
    options.trace_pixel = p;
  }

  // One image (of --view) when asked for by -o or --view, or when the scene lists none;
  // otherwise every output the scene lists, each in its own view.
  const bool one_image = !args.output.empty() || !args.view.empty() || scene.outputs.empty();
  fs::path path = args.output;
  if (path.empty()) {
    path = "out";
    path /= stem + (options.view == View::color ? "" : std::string("_") + glass::view_name(options.view)) + ".png";
  }

  glass::RenderResult result;
  {
    ProgressBar bar(!args.quiet);
    options.progress = [&bar](double fraction) { bar.update(fraction); };
    if (one_image) {
      result = glass::render(scene, options);
    } else {
      for (const glass::SceneOutput& output : scene.outputs)
        if (output.path.has_parent_path()) fs::create_directories(output.path.parent_path());
      result = glass::render_outputs(scene, options);
    }
    bar.finish();
  }
  if (one_image) {
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    glass::save_result(path, result);  // an 8-bit target's bytes as they are
  }
  if (!args.trace_json.empty()) {
    if (!result.trace) throw glass::Error("render() returned no trace of pixel " + args.trace_pixel);
    write_file_atomically(args.trace_json, result.trace->to_json());
  }

  if (!args.quiet)
    for (const std::string& w : result.warnings) std::fprintf(stderr, "glass: warning: %s\n", w.c_str());
  if (!args.quiet) {
    const std::string size = image_size(result.image, samples);
    if (one_image) {
      const std::string view = options.view == View::color ? "" : std::string(", ") + glass::view_name(options.view);
      std::printf("wrote %s (%s%s, %.2f s)\n", path.string().c_str(), size.c_str(), view.c_str(), result.seconds);
    } else {
      for (const glass::SceneOutput& output : scene.outputs)
        std::printf("wrote %s (%s, %s)\n", output.path.string().c_str(), size.c_str(), glass::view_name(output.view));
    }
    if (!args.trace_json.empty())
      std::printf("wrote %s (the history of pixel %s)\n", args.trace_json.c_str(), args.trace_pixel.c_str());
  }
  if (args.stats) {
    // render_outputs returns the first colour output's render, else the first output's.
    fs::path of = path;
    if (!one_image) {
      of = scene.outputs.front().path;
      for (const glass::SceneOutput& output : scene.outputs)
        if (output.view == View::color) {
          of = output.path;
          break;
        }
    }
    print_stats(result, samples, of);
  }
  if (!args.trace_pixel.empty()) {
    if (!result.trace) throw glass::Error("render() returned no trace of pixel " + args.trace_pixel);
    std::fputs(result.trace->to_text().c_str(), stdout);
  }
  return 0;
}

void list_views() {
  for (int v = 0; v <= int(View::quads); ++v)
    std::printf("  %-14s %s\n", glass::view_name(View(v)), glass::view_description(View(v)));
}

}  // namespace glass_cli

int main(int argc, char** argv) {
  using namespace glass_cli;
  CLI::App app{"Glass, a see-through software rasterizer: renders a scene file, or the built-in showcase.", "glass"};
  app.set_version_flag("--version", std::string("glass ") + GLASS_VERSION);
  app.require_subcommand(0, 1);
  // "glass: <what>", then where to look: one short message whichever option was wrong.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    std::string message = "glass: ";
    message += e.what();
    message += "\n(glass --help, glass render --help list the options)\n";
    return message;
  });

  RenderArgs args;
  CLI::App* render = app.add_subcommand("render", "Render a scene file (none: the showcase)");
  render->add_option("scene", args.scene,
                     "Scene file (.json; see examples/scenes/README.md), or a mesh file (.obj, .gltf, .glb) to look at "
                     "as its author made it")->type_name("FILE");
  render->add_option("-o,--output", args.output, "Write one image here (.png, .jpg, .tga, .bmp, .exr, .tif)")
      ->type_name("FILE")
      ->check(image_path_check());
  render->add_option("--size", args.size, "Image size, overriding the scene's (e.g. 640x480)")
      ->type_name("WxH")
      ->check(size_check());
  render->add_option("--samples", args.samples, "Samples per pixel: 1, 4, 16 or 64")
      ->type_name("N")
      ->check(samples_check());
  render->add_option("--threads", args.threads, "Threads (0: one per core); the image is the same for any")
      ->type_name("N")
      ->check(int_check(0, 1024));
  render->add_option("--view", args.view, "A debug view instead of the colour image (glass views lists them)")
      ->type_name("NAME")
      ->check(view_check());
  render->add_flag("--stats", args.stats, "Print the pipeline statistics, the shader variants and the time");
  CLI::Option* trace = render->add_option("--trace-pixel", args.trace_pixel, "Print the history of one pixel")
                           ->type_name("X,Y")
                           ->check(pixel_check());
  render->add_option("--trace-json", args.trace_json, "Also write that history as JSON to FILE")
      ->type_name("FILE")
      ->needs(trace);
  render->add_option("--eye", args.eye, "The camera's eye, overriding the scene's (glass view prints it)")
      ->type_name("X,Y,Z")
      ->check(triple_check());
  render->add_option("--target", args.target, "The point the camera looks at, overriding the scene's")
      ->type_name("X,Y,Z")
      ->check(triple_check());
  render->add_option("--camera", args.camera,
                     "A glTF file's camera N (0: the first its scene places, the default when it has one)")
      ->type_name("N")
      ->check(int_check(0, 1 << 20));
  render->add_option("--light", args.light, "The first point light's position, overriding the scene's")
      ->type_name("X,Y,Z")
      ->check(triple_check());
  render->add_option("--shading", args.shading,
                     "Draw every object with this shading model (normal_mapped: those with a map; the rest phong)")
      ->type_name("MODEL")
      ->check(shading_check());
  render->add_option("--filter", args.filter, "Every texture's filter: nearest, bilinear, trilinear, anisotropic (16x)")
      ->type_name("NAME")
      ->check(filter_check());
  render->add_option("--rasterizer", args.rasterizer, "halfspace (the default) or scanline; the image is the same")
      ->type_name("NAME")
      ->check(rasterizer_check());
  render->add_option("--color-format", args.color_format,
                     "The target's colour: rgba32f (linear float, the default) or srgb8_alpha8 (8-bit sRGB, encoded "
                     "once per write), overriding the scene's")
      ->type_name("NAME")
      ->check(color_format_check());
  render->add_flag("-q,--quiet", args.quiet, "No progress bar, no 'wrote' lines, no warnings");
  CLI::App* views = app.add_subcommand("views", "List the debug views (for --view)");
  ViewArgs view_args;
  CLI::App* view = app.add_subcommand("view", "Open a window onto a scene (none: the showcase): orbit, switch, click a pixel for its history");
  view->add_option("scene", view_args.scene, "Scene file (.json), or a mesh file (.obj, .gltf, .glb) to look at")->type_name("FILE");
  std::string view_size;
  view->add_option("--size", view_size, "Window size, overriding the scene's (e.g. 960x540)")
      ->type_name("WxH")
      ->check(size_check());
  view->add_option("--color-format", view_args.color_format, "The target's colour: rgba32f or srgb8_alpha8 (key c)")
      ->type_name("NAME")
      ->check(color_format_check());
  view->add_option("--camera", view_args.camera, "A glTF file's camera N (as glass render --camera)")
      ->type_name("N")
      ->check(int_check(0, 1 << 20));
  view->add_option("--script", view_args.script, "Drive the window from FILE (drag, click, wheel, key, screenshot, grab, trace, copy, quit)")
      ->type_name("FILE");
  // After the subcommands: CLI11 copies a parent's footer into subcommands added later.
  app.footer(
      "With no command, renders the built-in showcase into out/showcase.png.\n"
      "Examples:\n"
      "  glass render examples/scenes/minimal.json -o cube.png --size 800x600 --samples 4\n"
      "  glass render model.glb                (a mesh file, as its author made it)\n"
      "  glass render scene.json --view normals --stats\n"
      "  glass render scene.json --trace-pixel 320,240 --trace-json trace.json\n"
      "glass render --help lists the render options.");
  render->footer(
      "Without -o (and without --view), writes the outputs the scene lists, or out/<scene>.png.\n"
      "--stats and --trace-pixel print to stdout; the progress bar (renders over a second) goes to stderr.");

  try {
    app.parse(argc, argv);
    if (views->parsed()) {
      list_views();
      return 0;
    }
    if (view->parsed()) {
      if (!view_size.empty()) {
        const glass::ivec2 size = *parse_pair(view_size, 'x');  // size_check accepted it
        view_args.width = size.x, view_args.height = size.y;
      }
      if (view_args.camera >= 0 && view_args.scene.empty())
        throw CLI::ValidationError("--camera", "picks a glTF file's camera: name the file");
      return run_view(view_args);
    }
    return run_render(args);  // `glass` alone: `glass render`, the showcase
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help and --version exit 0; every usage error 2
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::cerr << "glass: " << e.what() << "\n";
    return 1;
  }
}
