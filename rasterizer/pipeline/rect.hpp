// Half-open pixel rectangles: [x0, x1) × [y0, y1), as OpenImageIO's ROI.
#pragma once

#include <algorithm>

namespace glass {

struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  friend bool operator==(const Rect&, const Rect&) = default;
};

// Empty when they do not overlap, and then of width and height 0 (never negative, so width()
// cannot overflow for a rectangle from INT_MIN to INT_MAX: tests/settings_table_test.cpp).
inline Rect intersect(const Rect& a, const Rect& b) {
  const int x0 = std::max(a.x0, b.x0), y0 = std::max(a.y0, b.y0);
  return {x0, y0, std::max(x0, std::min(a.x1, b.x1)), std::max(y0, std::min(a.y1, b.y1))};
}

}  // namespace glass
