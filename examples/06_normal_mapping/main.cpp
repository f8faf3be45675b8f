// Renders lesson 6 into <out>/: normal_mapping.png (the light moving, six frames),
// normal_mapping_debug.png (the tangent frame as colours) and normal_mapping_frame_<k>.png
// (each frame, larger):  normal_mapping [out-dir]
#include <filesystem>
#include <iostream>

#include "normal_mapping.hpp"

int main(int argc, char** argv) try {
  const std::filesystem::path out = argc > 1 ? argv[1] : "out";
  std::filesystem::create_directories(out);
  const normal_mapping::Surface bricks = normal_mapping::bricks(), moon = normal_mapping::moon();
  const auto write = [&](const glass::RenderTarget& target, const std::string& name) {
    target.save(out / name);
    std::cout << "wrote " << (out / name).string() << "\n";
  };
  write(normal_mapping::render_frames(bricks, moon), "normal_mapping.png");
  write(normal_mapping::render_debug(bricks, moon), "normal_mapping_debug.png");
  for (int k = 0; k < normal_mapping::kFrames; ++k)
    write(normal_mapping::render_frame(bricks, moon, k), "normal_mapping_frame_" + std::to_string(k + 1) + ".png");
} catch (const std::exception& e) {
  std::cerr << "normal_mapping: " << e.what() << "\n";
  return 1;
}
