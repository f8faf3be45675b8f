// Renders lesson 1 into <out>/hello_texture.png:  hello_texture [out-dir]
#include <filesystem>
#include <iostream>

#include "hello_texture.hpp"

int main(int argc, char** argv) try {
  const std::filesystem::path out = argc > 1 ? argv[1] : "out";
  std::filesystem::create_directories(out);
  const glass::Texture texture = glass::load_texture(GLASS_IMAGES_DIR "/textures/chelsea_256.png");
  glass::DrawStats stats;
  hello_texture::render(texture, 640, 480, &stats).save(out / "hello_texture.png");
  std::cout << "wrote " << (out / "hello_texture.png").string() << "\n" << stats;
} catch (const std::exception& e) {
  std::cerr << "hello_texture: " << e.what() << "\n";
  return 1;
}
