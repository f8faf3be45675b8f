#include "texture.hpp"

#include "../pipeline/counters.hpp"

#include <algorithm>

namespace glass {

Texture::Texture() : state_(std::make_shared<State>()) { state_->levels.resize(1); }

Texture::Texture(const Image& picture) : Texture() {
  MipLevel& base = state_->levels[0];
  base.width = picture.width, base.height = picture.height;
  base.texels.resize(picture.pixels.size());
  for (int j = 0; j < base.height; ++j)
    for (int i = 0; i < base.width; ++i)
      base.texels[std::size_t(j) * std::size_t(base.width) + std::size_t(i)] = picture.at(i, base.height - 1 - j);
  // Room for the whole chain now, so building it never moves level 0 under a reader.
  state_->levels.reserve(std::size_t(level_count()));
}

const MipLevel& Texture::build_and_get_level(int n) const {
  std::call_once(state_->built, [this] {
    std::vector<MipLevel>& levels = state_->levels;
    for (int k = 1; k < level_count(); ++k) levels.push_back(downsample(levels.back()));
    counters().mip_levels_built += std::uint64_t(level_count() - 1);
    state_->ready = true;
  });
  return state_->levels[std::size_t(std::min(n, level_count() - 1))];
}

bool Texture::mipmaps_built() const { return state_->ready || level_count() == 1; }

Texture load_texture(const std::filesystem::path& path, ColorRole role) { return Texture(load_image(path, role)); }

}  // namespace glass
