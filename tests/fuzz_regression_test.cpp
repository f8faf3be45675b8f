// fuzz/: every seed input (fuzz/corpus/<target>/) and every crash input kept as a regression
// (fuzz/crashes/<target>/) replayed through the same function the libFuzzer target calls
// (fuzz/fuzz_targets.hpp), in the ordinary build and compiler, so a fixed crash stays fixed.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../fuzz/fuzz_targets.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs_of(const std::string& target) {
  std::vector<fs::path> files;
  for (const char* kind : {"corpus", "crashes"}) {
    const fs::path dir = fs::path(GLASS_FUZZ_DIR) / kind / target;
    if (!fs::is_directory(dir)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());  // a fixed order, whatever the file system's
  return files;
}

// Runs `fuzz` on each input; an exception (a FuzzFinding, or anything but the glass::Error
// the function itself accepts) fails the test naming the file. A crash ends the binary, and
// ctest reports that test.
template <class Fuzz>
void replay(const std::string& target, Fuzz fuzz, std::size_t at_least) {
  const std::vector<fs::path> files = inputs_of(target);
  ASSERT_GE(files.size(), at_least) << "the seed corpus fuzz/corpus/" << target << " is missing";
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    try {
      EXPECT_EQ(fuzz(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0) << file;
    } catch (const std::exception& e) {
      ADD_FAILURE() << file.string() << ": " << e.what();
    }
  }
}

// Every OBJ seed and crash input loads or is refused with glass::Error, and what loads is well formed.
TEST(FuzzRegression, ObjInputsLoadWellFormedOrFailWithAnError) { replay("obj", glass::fuzz::fuzz_obj, 10); }

// Every glTF seed and crash input loads or is refused with glass::Error, and what loads is well formed.
TEST(FuzzRegression, GltfInputsLoadWellFormedOrFailWithAnError) { replay("gltf", glass::fuzz::fuzz_gltf, 10); }

// Every rasterizer input draws finite colour and depth only inside viewport ∩ scissor, with stats that add up.
TEST(FuzzRegression, RasterizerInputsDrawFiniteWithinBoundsAndStatsAddUp) {
  replay("rasterizer", glass::fuzz::fuzz_rasterizer, 10);
}

}  // namespace
