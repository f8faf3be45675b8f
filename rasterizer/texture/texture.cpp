#include "texture.hpp"

namespace glass {

Texture::Texture(const Image& picture) : width_(picture.width), height_(picture.height) {
  texels_.resize(picture.pixels.size());
  for (int j = 0; j < height_; ++j)
    for (int i = 0; i < width_; ++i) texels_[std::size_t(j) * std::size_t(width_) + std::size_t(i)] = picture.at(i, height_ - 1 - j);
}

Texture load_texture(const std::filesystem::path& path, ColorRole role) { return Texture(load_image(path, role)); }

}  // namespace glass
