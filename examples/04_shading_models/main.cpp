// Renders lesson 4 into <out>/shading_models.png:  shading_models [out-dir]
#include <filesystem>
#include <iostream>

#include "shading_models.hpp"

int main(int argc, char** argv) try {
  const std::filesystem::path out = argc > 1 ? argv[1] : "out";
  std::filesystem::create_directories(out);
  shading_models::render().save(out / "shading_models.png");
  std::cout << "wrote " << (out / "shading_models.png").string() << "\n";
} catch (const std::exception& e) {
  std::cerr << "shading_models: " << e.what() << "\n";
  return 1;
}
