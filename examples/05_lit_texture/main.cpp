// Renders lesson 5 into <out>/lit_texture.png:  lit_texture [out-dir]
#include <filesystem>
#include <iostream>

#include "lit_texture.hpp"

int main(int argc, char** argv) try {
  const std::filesystem::path out = argc > 1 ? argv[1] : "out";
  std::filesystem::create_directories(out);
  const glass::Texture texture = glass::load_texture(GLASS_IMAGES_DIR "/textures/chelsea_256.png");
  lit_texture::render(texture).save(out / "lit_texture.png");
  std::cout << "wrote " << (out / "lit_texture.png").string() << "\n";
} catch (const std::exception& e) {
  std::cerr << "lit_texture: " << e.what() << "\n";
  return 1;
}
