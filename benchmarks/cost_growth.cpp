// How the cost of a frame grows, triangles and pixels apart (issue 15): the student scene
// (standard_scenes.hpp's SphereStudent: StudentShader, Blinn-Phong + a bilinear texture)
//   1. at 1920x1080 with the sphere tessellated from 6,240 to 6,553,600 triangles: about the
//      same 667,000 fragments each time, so the slope of ms against triangles is the cost of
//      a triangle (vertex stage, assembly, clipping, setup, binning, coverage of its pixels);
//   2. with 99,856 triangles from 640x360 to 3840x2160: the same triangles, 4^k as many
//      fragments, so the slope of ms against fragments is the cost of a fragment.
// Each slope is a least-squares line through the points; printed at each thread count.
//
//   build/release/benchmarks/cost_growth [--frames N] [--threads 1,2] [--quick]
//
// --quick leaves out the 6.5M-triangle sphere (about a second a frame at 1 thread).
// It prints; it never fails for speed.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "standard_scenes.hpp"

namespace {

using glass::bench::StandardScene;

double time_ms(const StandardScene& scene, glass::RenderTarget& target, int threads, int frames,
               glass::DrawStats& stats) {
  glass::DrawOptions options;
  options.threads = threads;
  stats = glass::bench::draw_standard_scene(scene, target, options);  // warm-up: memory kept, pages touched
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    stats = glass::bench::draw_standard_scene(scene, target, options);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return glass::bench::median(ms);
}

// The least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= double(x.size()), my /= double(y.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : 0;
}

struct Point {
  std::string label;
  std::size_t triangles = 0, fragments = 0;
  std::vector<double> ms;  // per thread count
};

}  // namespace

int main(int argc, char** argv) {
  int frames = 5;
  std::vector<int> threads{1, 2};
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
    else if (a == "--threads" && i + 1 < argc) {
      threads.clear();
      std::stringstream list(argv[++i]);
      for (std::string t; std::getline(list, t, ',');) threads.push_back(std::max(1, std::atoi(t.c_str())));
    } else if (a == "--quick") quick = true;
    else {
      std::cerr << "usage: cost_growth [--frames N] [--threads 1,2] [--quick]\n";
      return 1;
    }
  }
  try {
    struct Tessellation {
      int segments, rings;
    };
    std::vector<Tessellation> tessellations{{80, 40}, {316, 159}, {1280, 640}};
    if (!quick) tessellations.push_back({2560, 1281});
    const std::vector<std::pair<int, int>> sizes{{640, 360}, {1280, 720}, {1920, 1080}, {3840, 2160}};

    const auto run = [&](StandardScene& scene, const std::string& label) {
      glass::RenderTarget target(scene.width, scene.height);
      Point p{label, scene.triangles(), 0, {}};
      for (int t : threads) {
        glass::DrawStats stats;
        p.ms.push_back(time_ms(scene, target, t, frames, stats));
        p.fragments = stats.fragments_shaded;
      }
      std::printf("%-22s %10zu %10zu", p.label.c_str(), p.triangles, p.fragments);
      for (double ms : p.ms) std::printf(" %9.2f", ms);
      std::printf("\n");
      std::fflush(stdout);
      return p;
    };
    const auto header = [&](const char* title) {
      std::printf("\n%s\n%-22s %10s %10s", title, "", "triangles", "fragments");
      for (int t : threads) std::printf(" %6s@%-2d", "ms", t);
      std::printf("\n");
    };
    std::printf("The student scene (StudentShader: Blinn-Phong + bilinear texture), %d timed frames, median ms\n",
                frames);

    header("1. triangles grow, 1920x1080");
    std::vector<Point> by_triangles;
    for (const Tessellation& t : tessellations) {
      StandardScene scene = glass::bench::make_standard_scene("SphereStudent");
      scene.mesh = glass::make_uv_sphere(t.segments, t.rings);
      by_triangles.push_back(run(scene, "sphere " + std::to_string(t.segments) + "x" + std::to_string(t.rings)));
    }
    header("2. pixels grow, 99,856 triangles");
    std::vector<Point> by_pixels;
    for (const auto& [w, h] : sizes) {
      StandardScene scene = glass::bench::make_standard_scene("SphereStudent", w, h);
      by_pixels.push_back(run(scene, std::to_string(w) + "x" + std::to_string(h)));
    }

    std::printf("\ncost growth (least-squares slopes):\n");
    for (std::size_t k = 0; k < threads.size(); ++k) {
      std::vector<double> x, y;
      for (const Point& p : by_triangles) x.push_back(double(p.triangles)), y.push_back(p.ms[k]);
      const double per_triangle_ns = slope(x, y) * 1e6;
      x.clear(), y.clear();
      for (const Point& p : by_pixels) x.push_back(double(p.fragments)), y.push_back(p.ms[k]);
      const double per_fragment_ns = slope(x, y) * 1e6;
      std::printf("  %d thread(s): %.1f ns per triangle, %.1f ns per fragment\n", threads[k], per_triangle_ns,
                  per_fragment_ns);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
