// Renders lesson 7 into <out>/lod_normal_map.png and the baked map into
// <out>/lod_normal_map_baked.png:  lod_normal_map [out-dir] [resolution]
// (resolution: the high-poly mesh's cells per cube-face side, 12·n² triangles; 577 ≈ 4M).
// Prints each phase's time and the peak memory (getrusage's ru_maxrss).
#include <sys/resource.h>

#include <charconv>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "lod_normal_map.hpp"

int main(int argc, char** argv) try {
  using namespace lod_normal_map;
  const std::filesystem::path out = argc > 1 ? argv[1] : "out";
  Options options;
  if (argc > 2) {  // the whole argument must be a number: "12abc" is an error, not 12
    const char* end = argv[2] + std::strlen(argv[2]);
    const auto [rest, error] = std::from_chars(argv[2], end, options.resolution);
    if (error != std::errc() || rest != end || rest == argv[2])
      throw glass::Error(std::string("the resolution must be a whole number, got '") + argv[2] + "'");
  }
  std::filesystem::create_directories(out);

  const Assets a = make_assets(options);
  const glass::SimplifyReport& s = a.simplify_report;
  const glass::BakeReport& b = a.bake_report;
  std::cout << "high poly: " << with_commas(a.high.indices.size() / 3) << " triangles, "
            << with_commas(a.high.vertices.size()) << " vertices, built in " << fixed(a.build_ms, 0) << " ms\n"
            << "simplify: " << with_commas(s.triangles_before) << " -> " << with_commas(s.triangles_after)
            << " triangles (target " << options.low_triangles << "), " << s.vertices_after
            << " vertices, error " << fixed(s.relative_error, 5) << " of the extent (" << fixed(s.absolute_error, 5)
            << "), " << s.flipped_before_repair << " flipped triangles, " << s.flips_repaired << " mended by edge swaps, "
            << s.flipped_after << " left, in " << fixed(a.simplify_ms, 0) << " ms\n"
            << "tangents: " << fixed(a.tangents_ms, 1) << " ms\n"
            << "bake " << options.map_size << "x" << options.map_size << ": " << b.texels_covered << " texels covered, "
            << b.hits << " hits, " << b.misses << " misses, " << b.texels_padded << " padded, max |s| "
            << fixed(b.max_hit_distance, 4) << " of " << fixed(b.max_distance, 4) << ", " << b.bvh_nodes
            << " BVH nodes, in " << fixed(a.bake_ms, 0) << " ms\n";

  const auto t0 = Clock::now();
  const Sheet sheet = render_sheet(a, options.panel, options.show_times);
  const double sheet_ms = ms_since(t0);
  for (std::size_t k = 0; k < 3; ++k)
    std::cout << kTitles[k] << ": " << with_commas(sheet.triangles[k]) << " triangles, draw "
              << fixed(sheet.draw_ms[k], 1) << " ms, RMSE vs high poly " << fixed(sheet.error[k], 5) << "\n";
  std::cout << "render sheet (3 panels, labels): " << fixed(sheet_ms, 0) << " ms\n";
  sheet.image.save(out / "lod_normal_map.png");
  glass::save_image(out / "lod_normal_map_baked.png", a.normal_map, glass::ColorRole::data);

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::cout << "peak memory (ru_maxrss): " << fixed(double(usage.ru_maxrss) / 1024.0, 1) << " MiB\n"
            << "wrote " << (out / "lod_normal_map.png").string() << " and "
            << (out / "lod_normal_map_baked.png").string() << "\n";
} catch (const std::exception& e) {
  std::cerr << "lod_normal_map: " << e.what() << "\n";
  return 1;
}
