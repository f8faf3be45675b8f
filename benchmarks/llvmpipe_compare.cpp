// Glass against Mesa's llvmpipe, side by side on the standard scenes (standard_scenes.hpp):
//
//   build/release/benchmarks/llvmpipe_compare [--scene NAME]... [--frames N] [--warmup N]
//                                             [--threads 1,2] [--size WxH] [--out DIR]
//                                             [--color both|rgba32f|srgb8] [--gl-lod implicit|exact]
//
// For each scene and thread count T it times `warmup` unmeasured frames, then `frames` measured
// ones: Glass = clear + draw with DrawOptions::threads = T; llvmpipe = glClear + glDrawElements +
// glFinish with LP_NUM_THREADS = T. Context creation, shader compilation, upload and read-back
// are outside the timing for both. llvmpipe reads LP_NUM_THREADS once, when its screen is
// created (at eglInitialize), so each (scene, T) runs in a forked child that sets it and then
// creates its own EGL display; the child hands its time and image back through shared memory.
// The images are compared as Glass saves them, 8-bit sRGB (PSNR, and the share of pixels whose
// largest channel difference exceeds 1 and 8 levels). It prints; it never fails for speed.
// Each colour format is timed in the same run (--color both, the default), Glass and llvmpipe
// alike, each Glass target against its llvmpipe twin: RGBA32F, linear floats (16 bytes a pixel;
// Glass's default ColorFormat::rgba32f, llvmpipe's GL_RGBA32F renderbuffer), and SRGB8_ALPHA8,
// 8-bit sRGB encoded on write (4 bytes a pixel; Glass's ColorFormat::srgb8_alpha8, llvmpipe's
// GL_SRGB8_ALPHA8 with GL_FRAMEBUFFER_SRGB, its fast path and the one a window gets). A row a
// scene and format: ratio = Glass / its twin; best = Glass's faster format / llvmpipe's faster
// format (each at its best). --color rgba32f or srgb8 times one of them only (--gl-color is the
// same option, its older name). The scalar path is timed at one thread on each format (scalar@1,
// and wide x = scalar@1 / Glass@1). --gl-lod exact makes the textured
// shaders pass Glass's level of detail to textureLod (gl_renderer.hpp's GlLod), to show that the
// remaining difference in those scenes is llvmpipe's approximate log2.
// Exit status 1 only on an error (no EGL / llvmpipe: the message names the missing packages).
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "gl_renderer.hpp"
#include "standard_scenes.hpp"

namespace {

using glass::bench::StandardScene;

struct Options {
  std::vector<std::string> scenes;
  int frames = 10, warmup = 2;
  std::vector<int> threads{1, 2};
  int width = 1920, height = 1080;
  std::string out;
  glass::bench::GlOptions gl;
  std::vector<glass::bench::GlColorBuffer> colors{glass::bench::GlColorBuffer::rgba32f,
                                                  glass::bench::GlColorBuffer::srgb8};
};

const char* color_name(glass::bench::GlColorBuffer c) {
  return c == glass::bench::GlColorBuffer::rgba32f ? "RGBA32F" : "SRGB8_ALPHA8";
}

// Glass's twin of llvmpipe's colour buffer.
glass::ColorFormat glass_format(glass::bench::GlColorBuffer c) {
  return c == glass::bench::GlColorBuffer::rgba32f ? glass::ColorFormat::rgba32f : glass::ColorFormat::srgb8_alpha8;
}

void usage(std::ostream& o) {
  o << "usage: llvmpipe_compare [--scene NAME]... [--frames N] [--warmup N] [--threads 1,2] [--size WxH] [--out DIR]\n"
       "                        [--color both|rgba32f|srgb8] [--gl-lod implicit|exact]\n"
       "  scenes:";
  for (const std::string& n : glass::bench::standard_scene_names()) o << " " << n;
  o << "\n";
}

int to_int(const std::string& s, const char* what) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || v < 0) throw glass::Error(std::string("llvmpipe_compare: ") + what + " '" + s + "' is not a count");
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw glass::Error("llvmpipe_compare: " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--scene") o.scenes.push_back(value());
    else if (a == "--frames") o.frames = std::max(1, to_int(value(), "--frames"));
    else if (a == "--warmup") o.warmup = to_int(value(), "--warmup");
    else if (a == "--out") o.out = value();
    else if (a == "--color" || a == "--gl-color") {
      const std::string v = value();
      if (v == "rgba32f") o.colors = {glass::bench::GlColorBuffer::rgba32f};
      else if (v == "srgb8") o.colors = {glass::bench::GlColorBuffer::srgb8};
      else if (v == "both") o.colors = {glass::bench::GlColorBuffer::rgba32f, glass::bench::GlColorBuffer::srgb8};
      else throw glass::Error("llvmpipe_compare: " + a + " '" + v + "' is not both, rgba32f or srgb8");
    } else if (a == "--gl-lod") {
      const std::string v = value();
      if (v == "implicit") o.gl.lod = glass::bench::GlLod::implicit;
      else if (v == "exact") o.gl.lod = glass::bench::GlLod::exact;
      else throw glass::Error("llvmpipe_compare: --gl-lod '" + v + "' is not implicit or exact");
    }
    else if (a == "--threads") {
      o.threads.clear();
      std::stringstream list(value());
      for (std::string t; std::getline(list, t, ',');) o.threads.push_back(std::max(1, to_int(t, "--threads")));
      if (o.threads.empty()) throw glass::Error("llvmpipe_compare: --threads needs a list such as 1,2");
    } else if (a == "--size") {
      const std::string v = value();
      const std::size_t x = v.find('x');
      if (x == std::string::npos) throw glass::Error("llvmpipe_compare: --size '" + v + "' is not WxH");
      o.width = to_int(v.substr(0, x), "width"), o.height = to_int(v.substr(x + 1), "height");
    } else if (a == "--help" || a == "-h") {
      usage(std::cout);
      std::exit(0);
    } else {
      usage(std::cerr);
      throw glass::Error("llvmpipe_compare: unknown option '" + a + "'");
    }
  }
  const std::vector<std::string> known = glass::bench::standard_scene_names();
  for (const std::string& name : o.scenes)
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      usage(std::cerr);
      throw glass::Error("llvmpipe_compare: unknown scene '" + name + "'");
    }
  if (o.scenes.empty()) o.scenes = known;
  return o;
}

// What a child process hands back, in shared memory: its status, time, renderer and image.
struct ChildResult {
  int ok = 0;
  double ms = 0;
  char renderer[256] = {};
  char error[2048] = {};
  // followed by width · height vec4 texels
};

struct GlRun {
  double ms = 0;
  std::string renderer;
  glass::Image image;
};

// llvmpipe with LP_NUM_THREADS = threads, in a child process (see the top of the file).
GlRun run_llvmpipe(const StandardScene& scene, int threads, glass::bench::GlColorBuffer color, const Options& o) {
  const std::size_t texels = std::size_t(scene.width) * std::size_t(scene.height);
  const std::size_t bytes = sizeof(ChildResult) + texels * sizeof(glass::vec4);
  void* memory = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) throw glass::Error("llvmpipe_compare: mmap of " + std::to_string(bytes) + " bytes failed");
  auto* result = new (memory) ChildResult();
  auto* pixels = reinterpret_cast<glass::vec4*>(static_cast<char*>(memory) + sizeof(ChildResult));
  std::cout.flush();
  const pid_t child = fork();
  if (child < 0) throw glass::Error("llvmpipe_compare: fork failed");
  if (child == 0) {
    try {
      setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
      glass::bench::GlOptions gl_options = o.gl;
      gl_options.color = color;
      glass::bench::GlRenderer gl(scene.width, scene.height, gl_options);
      std::snprintf(result->renderer, sizeof result->renderer, "%s, %s", gl.renderer().c_str(), gl.version().c_str());
      gl.load(scene);
      result->ms = gl.time_ms_per_frame(o.warmup, o.frames);
      const glass::Image image = gl.read_image();
      std::copy(image.pixels.begin(), image.pixels.end(), pixels);
      result->ok = 1;
    } catch (const std::exception& e) {
      std::snprintf(result->error, sizeof result->error, "%s", e.what());
    }
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  GlRun run;
  const bool ok = result->ok && WIFEXITED(status);
  const std::string error = result->error;
  if (ok) {
    run.ms = result->ms, run.renderer = result->renderer;
    run.image = glass::Image(scene.width, scene.height);
    std::copy(pixels, pixels + texels, run.image.pixels.begin());
  }
  munmap(memory, bytes);
  if (!ok)
    throw glass::Error(error.empty() ? "llvmpipe_compare: the OpenGL child process for " + scene.name + " died"
                                     : error);
  return run;
}

// Median ms per frame of clear + draw, as GlRenderer::time_ms_per_frame.
double time_glass(const StandardScene& scene, glass::RenderTarget& target, int threads, const Options& o,
                  glass::ShadingPath shading = glass::ShadingPath::wide) {
  glass::DrawOptions options;
  options.threads = threads;
  options.shading = shading;
  for (int i = 0; i < o.warmup; ++i) glass::bench::draw_standard_scene(scene, target, options);
  std::vector<double> ms;
  for (int i = 0; i < o.frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    glass::bench::draw_standard_scene(scene, target, options);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return glass::bench::median(ms);
}

std::string fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    if (!o.out.empty()) std::filesystem::create_directories(o.out);
    std::cout << "Glass vs llvmpipe, " << o.width << "x" << o.height << ", " << o.warmup << " warm-up + " << o.frames
              << " timed frames per scene and thread count;\n"
                 "ms per frame (median over the timed frames)\n";

    // The header, once the first child has said which renderer it got.
    bool header_printed = false;
    const std::size_t name_width = 22;
    for (const std::string& name : o.scenes) {
      const StandardScene scene = glass::bench::make_standard_scene(name, o.width, o.height);
      std::vector<std::vector<GlRun>> gl(o.colors.size());  // [colour buffer][thread count]
      // Forked while Glass's thread pool (tiles.cpp) may exist: its workers wait on a condition
      // variable, holding no lock, and the child calls nothing of Glass's but the scene's data.
      for (std::size_t c = 0; c < o.colors.size(); ++c)
        for (int t : o.threads) gl[c].push_back(run_llvmpipe(scene, t, o.colors[c], o));
      if (!header_printed) {
        std::cout << "OpenGL: " << gl[0][0].renderer << ", colour buffer";
        for (std::size_t c = 0; c < o.colors.size(); ++c) std::cout << (c ? " and " : " ") << color_name(o.colors[c]);
        std::cout << ", texture LOD "
                  << (o.gl.lod == glass::bench::GlLod::implicit ? "llvmpipe's (texture())" : "Glass's (textureLod())")
                  << "\n";
        if (gl[0][0].renderer.find("llvmpipe") == std::string::npos)
          std::cout << "warning: the renderer is not llvmpipe; set GALLIUM_DRIVER=llvmpipe\n";
        std::string h = "scene" + std::string(name_width - 5, ' ') + pad("format", 13) + pad("triangles", 10);
        for (int t : o.threads) h += pad("Glass@" + std::to_string(t), 9);
        for (int t : o.threads) h += pad("lp@" + std::to_string(t), 9);
        for (int t : o.threads) h += pad("ratio@" + std::to_string(t), 9);
        if (o.colors.size() > 1)
          for (int t : o.threads) h += pad("best@" + std::to_string(t), 9);
        h += pad("scalar@1", 9) + pad("wide x", 7);
        h += pad("PSNR dB", 9) + pad(">1 lvl", 9) + pad(">8 lvl", 9);
        std::cout << h << "\n" << std::string(h.size(), '-') << "\n";
        header_printed = true;
      }

      // Glass on each format, as llvmpipe: glass_ms[format][thread count].
      std::vector<std::vector<double>> glass_ms(o.colors.size());
      std::vector<glass::Image> glass_images(o.colors.size());
      std::vector<double> scalar_ms(o.colors.size());
      std::vector<bool> deterministic(o.colors.size(), true);
      for (std::size_t c = 0; c < o.colors.size(); ++c) {
        glass::RenderTarget target(scene.width, scene.height, {.color_format = glass_format(o.colors[c])});
        for (std::size_t k = 0; k < o.threads.size(); ++k) {
          glass_ms[c].push_back(time_glass(scene, target, o.threads[k], o));
          if (k == 0) glass_images[c] = target.read_image();
          else deterministic[c] = deterministic[c] && target.read_image().pixels == glass_images[c].pixels;
        }
        // The scalar path at one thread, and how many times faster the wide path is there.
        scalar_ms[c] = time_glass(scene, target, 1, o, glass::ShadingPath::scalar);
        deterministic[c] = deterministic[c] && target.read_image().pixels == glass_images[c].pixels;
      }
      const auto one = std::find(o.threads.begin(), o.threads.end(), 1);
      for (std::size_t c = 0; c < o.colors.size(); ++c) {
        const glass::bench::Agreement a = glass::bench::compare_images(glass_images[c], gl[c][0].image);
        std::string row = (c == 0 ? name : std::string()) ;
        row += std::string(name_width > row.size() ? name_width - row.size() : 1, ' ') +
               pad(glass::color_format_name(glass_format(o.colors[c])), 13) + pad(std::to_string(scene.triangles()), 10);
        for (double ms : glass_ms[c]) row += pad(fixed(ms, 2), 9);
        for (const GlRun& g : gl[c]) row += pad(fixed(g.ms, 2), 9);
        for (std::size_t k = 0; k < o.threads.size(); ++k) row += pad(fixed(glass_ms[c][k] / gl[c][k].ms, 2), 9);
        if (o.colors.size() > 1)
          for (std::size_t k = 0; k < o.threads.size(); ++k) {
            double glass_best = glass_ms[0][k], gl_best = gl[0][k].ms;
            for (std::size_t f = 0; f < o.colors.size(); ++f)
              glass_best = std::min(glass_best, glass_ms[f][k]), gl_best = std::min(gl_best, gl[f][k].ms);
            row += pad(c == 0 ? fixed(glass_best / gl_best, 2) : "", 9);
          }
        row += pad(fixed(scalar_ms[c], 2), 9) +
               pad(one == o.threads.end() ? "-" : fixed(scalar_ms[c] / glass_ms[c][std::size_t(one - o.threads.begin())], 2), 7);
        row += pad(std::isinf(a.psnr_db) ? "inf" : fixed(a.psnr_db, 1), 9);
        row += pad(fixed(100 * a.share_over_1, 2) + "%", 9) + pad(fixed(100 * a.share_over_8, 2) + "%", 9);
        if (!deterministic[c]) row += "  (Glass's image differs between thread counts or paths!)";
        std::cout << row << std::endl;

        if (!o.out.empty()) {
          const std::filesystem::path dir(o.out);
          const std::string f = glass::color_format_name(glass_format(o.colors[c]));
          glass::save_image(dir / (name + "_" + f + "_glass.png"), glass_images[c]);
          glass::save_image(dir / (name + "_" + f + "_llvmpipe.png"), gl[c][0].image);
          glass::save_image(dir / (name + "_" + f + "_diff.png"),
                            glass::bench::difference_image(glass_images[c], gl[c][0].image));
        }
      }
    }
    std::cout << "format: Glass's RenderTarget ColorFormat and llvmpipe's twin colour buffer (rgba32f: GL_RGBA32F;\n"
                 "srgb8_alpha8: GL_SRGB8_ALPHA8). Glass@T = the wide path (DrawOptions::shading = wide; the scalar path\n"
                 "for a shader without a wide fragment()); lp@T = llvmpipe at LP_NUM_THREADS = T; scalar@1 = Glass's\n"
                 "scalar path at one thread; wide x = scalar@1 / Glass@1. ratio = Glass ms / llvmpipe ms, the same\n"
                 "format and thread count (below 1: Glass is faster); best = Glass's faster format / llvmpipe's faster\n"
                 "format. Agreement over 8-bit sRGB RGB of the first thread count's images, format against format;\n"
                 ">N lvl = share of pixels whose largest channel difference exceeds N levels.\n";
    rusage self{}, children{};
    getrusage(RUSAGE_SELF, &self);
    getrusage(RUSAGE_CHILDREN, &children);
    std::cout << "peak resident memory: Glass (this process, all scenes) " << self.ru_maxrss / 1024
              << " MiB; the largest llvmpipe child " << children.ru_maxrss / 1024 << " MiB\n";
    if (!o.out.empty())
      std::cout << "images: " << o.out << "/<scene>_<format>_{glass,llvmpipe,diff}.png (diff = 4 x |difference|)\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
