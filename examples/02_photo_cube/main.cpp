// Renders lesson 2 into <out>/photo_cube.png, and the atlas it builds into
// <out>/photo_cube_atlas.png:  photo_cube [out-dir]
#include <filesystem>
#include <iostream>

#include "photo_cube.hpp"

int main(int argc, char** argv) try {
  const std::filesystem::path out = argc > 1 ? argv[1] : "out";
  std::filesystem::create_directories(out);
  const glass::Image atlas = photo_cube::make_atlas(photo_cube::load_photos(GLASS_IMAGES_DIR "/textures"));
  glass::save_image(out / "photo_cube_atlas.png", atlas);
  photo_cube::render(glass::Texture(atlas)).save(out / "photo_cube.png");
  std::cout << "wrote " << (out / "photo_cube.png").string() << " and " << (out / "photo_cube_atlas.png").string()
            << "\n";
} catch (const std::exception& e) {
  std::cerr << "photo_cube: " << e.what() << "\n";
  return 1;
}
