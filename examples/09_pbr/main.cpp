// Renders lesson 9 into <out>/pbr_spheres.png:  pbr_spheres [out-dir]
#include <filesystem>
#include <iostream>

#include "pbr_spheres.hpp"

int main(int argc, char** argv) try {
  const std::filesystem::path out = argc > 1 ? argv[1] : "out";
  std::filesystem::create_directories(out);
  pbr_spheres::render().save(out / "pbr_spheres.png");
  std::cout << "wrote " << (out / "pbr_spheres.png").string() << "\n";
} catch (const std::exception& e) {
  std::cerr << "pbr_spheres: " << e.what() << "\n";
  return 1;
}
