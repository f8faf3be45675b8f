#include "mipmap.hpp"

#include <algorithm>
#include <cmath>

namespace glass {

namespace {

// The weights of source texels s in [first, first + count) for destination texel d when
// `from` texels shrink to `to`: the overlap of [s, s+1) with [d·from/to, (d+1)·from/to),
// divided by from/to so they sum to 1. Computed in double from integers: exact for
// the sizes Glass accepts.
struct Footprint {
  int first = 0, count = 0;
  double weight[3] = {0, 0, 0};  // from/to <= 3 when to = floor(from/2) (from = 3, to = 1)
};

Footprint footprint(int d, int from, int to) {
  Footprint f;
  if (from == to) {  // a 1-texel-wide axis stays as it is
    f.first = d, f.count = 1, f.weight[0] = 1;
    return f;
  }
  const double scale = double(from) / double(to);
  const double begin = d * scale, end = (d + 1) * scale;
  f.first = int(std::floor(begin));
  const int last = std::min(from, int(std::ceil(end)));
  f.count = last - f.first;
  for (int k = 0; k < f.count; ++k) {
    const double s = f.first + k;
    f.weight[k] = (std::min(end, s + 1) - std::max(begin, s)) / scale;
  }
  return f;
}

}  // namespace

MipLevel downsample(const MipLevel& src) {
  MipLevel dst;
  dst.width = next_mip_size(src.width);
  dst.height = next_mip_size(src.height);
  dst.texels.resize(std::size_t(dst.width) * std::size_t(dst.height));
  for (int j = 0; j < dst.height; ++j) {
    const Footprint fy = footprint(j, src.height, dst.height);
    for (int i = 0; i < dst.width; ++i) {
      const Footprint fx = footprint(i, src.width, dst.width);
      glm::dvec4 sum(0.0);
      for (int b = 0; b < fy.count; ++b)
        for (int a = 0; a < fx.count; ++a)
          sum += glm::dvec4(src.texel(fx.first + a, fy.first + b)) * (fx.weight[a] * fy.weight[b]);
      dst.texels[std::size_t(j) * std::size_t(dst.width) + std::size_t(i)] = vec4(sum);
    }
  }
  return dst;
}

}  // namespace glass
