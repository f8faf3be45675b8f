// Renders lesson 3 into <out>/texture_filtering.png:  texture_filtering [out-dir]
#include <filesystem>
#include <iostream>

#include "texture_filtering.hpp"

int main(int argc, char** argv) try {
  const std::filesystem::path out = argc > 1 ? argv[1] : "out";
  std::filesystem::create_directories(out);
  glass::save_image(out / "texture_filtering.png", texture_filtering::render_sheet(texture_filtering::make_checkerboard()));
  std::cout << "wrote " << (out / "texture_filtering.png").string() << "\n";
} catch (const std::exception& e) {
  std::cerr << "texture_filtering: " << e.what() << "\n";
  return 1;
}
