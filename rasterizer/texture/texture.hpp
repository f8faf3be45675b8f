// A texture: texels in linear RGBA float, addressed the way GL addresses them.
//
// Texture coordinates: u runs left to right, v bottom to top: v = 0 is the bottom row
// of the picture as a viewer shows it (GL's convention). Loading converts: texel row 0
// is the bottom row of the file's picture. Texel (i, j) has its centre at
// ((i + 0.5) / width, (j + 0.5) / height) in (u, v).
#pragma once

#include <filesystem>
#include <vector>

#include "image.hpp"

namespace glass {

class Texture {
 public:
  Texture() = default;
  explicit Texture(const Image& picture);  // rows top to bottom, as loaded or rendered

  int width() const { return width_; }
  int height() const { return height_; }
  // Texel (i, j), j counted from the bottom (v = 0). Preconditions: in range.
  const vec4& texel(int i, int j) const { return texels_[std::size_t(j) * std::size_t(width_) + std::size_t(i)]; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<vec4> texels_;
};

// load_image, then the v convention above. Throws glass::Error naming the file.
Texture load_texture(const std::filesystem::path& path, ColorRole role = ColorRole::color);

}  // namespace glass
