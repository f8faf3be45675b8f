// The grader of assignment 1: the student's edge functions and coverage (coverage.hpp) against
// Glass's setup stage (rasterizer/pipeline/setup.hpp: make_edge, is_top_left, covers_centre).
// Coverage is exact integer arithmetic, so every check is exact: the student's answer must be
// Glass's for every generated case.
#include <algorithm>
#include <string>
#include <vector>

#include "coverage.hpp"
#include "grader.hpp"

namespace {

using student::Point;
using Triangle = std::array<Point, 3>;
constexpr std::int64_t kPixel = glass::kSubpixelScale;  // 256

std::string str(Point p) {
  char s[64];  // (snprintf: GCC 12's -Wrestrict misfires on "{" + std::to_string(...))
  std::snprintf(s, sizeof s, "{%lld, %lld}", (long long)p[0], (long long)p[1]);
  return s;
}
std::string str(const Triangle& t) { return "{{" + str(t[0]) + ", " + str(t[1]) + ", " + str(t[2]) + "}}"; }

std::int64_t area2(const Triangle& t) { return glass::make_edge(t[0], t[1]).at(t[2][0], t[2][1]); }

// The triangle with positive area (b and c swapped if need be), or nullopt for none.
std::optional<Triangle> positive(Triangle t) {
  if (area2(t) < 0) std::swap(t[1], t[2]);
  if (area2(t) == 0) return std::nullopt;
  return t;
}

Point centre(int x, int y) { return {x * kPixel + kPixel / 2, y * kPixel + kPixel / 2}; }

// Whether pixel (x, y)'s centre lies exactly on one of t's edges.
bool on_an_edge(const Triangle& t, int x, int y) {
  const Point c = centre(x, y);
  const auto e = glass::make_edges(t);
  return e[0].at(c[0], c[1]) == 0 || e[1].at(c[0], c[1]) == 0 || e[2].at(c[0], c[1]) == 0;
}

// The pixels of t's bounding box (and one around it) that `which` selects, the student's
// coverage against Glass's: the first that differs, written as the call.
template <class Which>
std::optional<std::string> same_coverage(const Triangle& t, Which&& which) {
  const auto edges = glass::make_edges(t);
  const auto lo = [&](int k) { return int(glass::floor_div(std::min({t[0][k], t[1][k], t[2][k]}), kPixel)) - 1; };
  const auto hi = [&](int k) { return int(glass::floor_div(std::max({t[0][k], t[1][k], t[2][k]}), kPixel)) + 1; };
  for (int y = lo(1); y <= hi(1); ++y)
    for (int x = lo(0); x <= hi(0); ++x) {
      if (!which(x, y)) continue;
      const bool expected = glass::covers_centre(edges, x, y), got = STUDENT_CALL(student::covers(t, x, y));
      if (got != expected) {
        const Point c = centre(x, y);
        return "student::covers(" + str(t) + ", " + std::to_string(x) + ", " + std::to_string(y) + ") returned " +
               course::str(got) + "; Glass: " + course::str(expected) + " (the centre " + str(c) +
               "; edge values " + std::to_string(edges[0].at(c[0], c[1])) + ", " +
               std::to_string(edges[1].at(c[0], c[1])) + ", " + std::to_string(edges[2].at(c[0], c[1])) + ")";
      }
    }
  return std::nullopt;
}

// A random triangle with positive area: vertices anywhere within `size` pixels, at any
// subpixel position, or (on_lattice) at pixel centres and half-pixel steps, where edges run
// through pixel centres and ties are common.
Triangle random_triangle(course::Random& rng, int size, bool on_lattice) {
  for (;;) {
    Triangle t;
    for (Point& p : t)
      for (std::int64_t& c : p)
        c = on_lattice ? rng.integer(0, 2 * size) * (kPixel / 2) : rng.integer(0, size * kPixel);
    if (const auto ok = positive(t)) return *ok;
  }
}

// Which triangles cover each pixel, as a picture scaled up `zoom` times with a pixel's margin:
// the covering triangle's colour (a palette by its index), black for none, red for two or more.
template <class Covers>
glass::Image coverage_picture(const std::vector<Triangle>& triangles, int width, int height, int zoom, Covers&& covers) {
  const int w = width + 2, h = height + 2;  // pixel (x, y) of the picture is pixel (x − 1, y − 1)
  std::vector<int> count(std::size_t(w * h), 0), owner(std::size_t(w * h), -1);
  for (std::size_t k = 0; k < triangles.size(); ++k)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (covers(triangles[k], x - 1, y - 1)) ++count[std::size_t(y * w + x)], owner[std::size_t(y * w + x)] = int(k);
  glass::Image image(w * zoom, h * zoom);
  for (int y = 0; y < h * zoom; ++y)
    for (int x = 0; x < w * zoom; ++x) {
      const std::size_t i = std::size_t((y / zoom) * w + x / zoom);
      const int k = owner[i];
      const glm::vec4 palette(0.25f + 0.5f * float(k * 37 % 11) / 10, 0.25f + 0.5f * float(k * 53 % 7) / 6,
                              0.3f + 0.5f * float(k * 29 % 5) / 4, 1);
      glm::vec4 c = count[i] == 0 ? glm::vec4(0, 0, 0, 1) : count[i] == 1 ? palette : glm::vec4(1, 0, 0, 1);
      if (x % zoom == 0 || y % zoom == 0) c = glm::vec4(glm::vec3(c) * 0.7f + 0.03f, 1);  // the pixel grid
      image.at(x, y) = c;
    }
  return image;
}

// A 24x16-pixel rectangle tiled by triangles: a grid of jittered vertices (some on pixel
// centres, so shared edges run through them), two triangles a cell, and a fan of six about a
// pixel centre. Every pixel inside is covered once; none twice.
std::vector<Triangle> tiling(course::Random& rng) {
  constexpr int kCols = 6, kRows = 4, kCell = 4;  // pixels a cell
  std::vector<Point> grid;
  for (int j = 0; j <= kRows; ++j)
    for (int i = 0; i <= kCols; ++i) {
      Point p{i * kCell * kPixel, j * kCell * kPixel};
      if (i > 0 && i < kCols && j > 0 && j < kRows) {
        if (rng.integer(0, 1)) p = {p[0] + kPixel / 2, p[1] + kPixel / 2};  // a pixel centre
        else p = {p[0] + rng.integer(-kPixel, kPixel), p[1] + rng.integer(-kPixel, kPixel)};
      }
      grid.push_back(p);
    }
  std::vector<Triangle> out;
  const auto at = [&](int i, int j) { return grid[std::size_t(j * (kCols + 1) + i)]; };
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kCols; ++i) {
      if (i == 2 && j == 1) continue;  // this cell and the next: the fan below
      if (i == 3 && j == 1) continue;
      const bool flip = (i + j) % 2;
      const Triangle a = flip ? Triangle{at(i, j), at(i + 1, j), at(i, j + 1)} : Triangle{at(i, j), at(i + 1, j), at(i + 1, j + 1)};
      const Triangle b = flip ? Triangle{at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)} : Triangle{at(i, j), at(i + 1, j + 1), at(i, j + 1)};
      for (const Triangle& t : {a, b})
        if (const auto ok = positive(t)) out.push_back(*ok);
    }
  // The fan: the two cells' outline (6 points) about a pixel centre near their shared edge's middle.
  const Point c = {3 * kCell * kPixel + kPixel / 2, int(1.5 * kCell) * kPixel + kPixel / 2};
  const Point ring[6] = {at(2, 1), at(3, 1), at(4, 1), at(4, 2), at(3, 2), at(2, 2)};
  for (int k = 0; k < 6; ++k)
    if (const auto ok = positive({c, ring[k], ring[(k + 1) % 6]})) out.push_back(*ok);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  course::Grader grader("Assignment 1: edge functions and the top-left rule", argc, argv);

  grader.seeded_check("edge_function", 2, "E(p) for 10000 random edges and points, against Glass's make_edge(a, b).at(p)", 101, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(10000, [&](std::size_t) -> std::optional<std::string> {
      const auto r = [&] { return rng.integer(-(1 << 20), 1 << 20); };
      const Point a{r(), r()}, b{r(), r()}, p{r(), r()};
      const std::int64_t expected = glass::make_edge(a, b).at(p[0], p[1]), got = STUDENT_CALL(student::edge_function(a, b, p));
      if (got == expected) return std::nullopt;
      return "student::edge_function(" + str(a) + ", " + str(b) + ", " + str(p) + ") returned " + std::to_string(got) +
             "; Glass: " + std::to_string(expected);
    });
  });

  grader.seeded_check("is_top_left", 2, "every edge direction (dx, dy) in [-8, 8]² at 50 random places, against Glass's is_top_left", 102, [](std::uint64_t seed) {
    course::Random rng(seed);
    std::vector<std::array<int, 3>> cases;  // dx, dy, place
    for (int dy = -8; dy <= 8; ++dy)
      for (int dx = -8; dx <= 8; ++dx)
        if (dx != 0 || dy != 0)
          for (int k = 0; k < 50; ++k) cases.push_back({dx, dy, k});
    return course::every_case(cases.size(), [&](std::size_t i) -> std::optional<std::string> {
      const Point a{rng.integer(-4096, 4096), rng.integer(-4096, 4096)};
      const Point b{a[0] + cases[i][0] * 37, a[1] + cases[i][1] * 37};
      const bool expected = glass::is_top_left(b[0] - a[0], b[1] - a[1]), got = STUDENT_CALL(student::is_top_left(a, b));
      if (got == expected) return std::nullopt;
      return "student::is_top_left(" + str(a) + ", " + str(b) + ") returned " + course::str(got) + "; Glass: " +
             course::str(expected);
    });
  });

  grader.seeded_check("interior", 2, "2000 random triangles, every pixel whose centre is on no edge (no ties)", 103, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(2000, [&](std::size_t) {
      const Triangle t = random_triangle(rng, 24, false);
      return same_coverage(t, [&](int x, int y) { return !on_an_edge(t, x, y); });
    });
  });

  grader.seeded_check("ties", 2, "2000 triangles with vertices on pixel centres and half pixels, every pixel whose centre is on an edge", 104, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(2000, [&](std::size_t) {
      const Triangle t = random_triangle(rng, 12, true);
      return same_coverage(t, [&](int x, int y) { return on_an_edge(t, x, y); });
    });
  });

  grader.seeded_check("slivers", 1, "1000 long thin triangles (under a pixel wide), every pixel", 105, [](std::uint64_t seed) {
    course::Random rng(seed);
    return course::every_case(1000, [&](std::size_t) -> std::optional<std::string> {
      for (;;) {
        const std::int64_t x0 = rng.integer(0, 4) * (kPixel / 2), y0 = rng.integer(0, 8) * (kPixel / 2);
        const std::int64_t len = rng.integer(8, 40) * kPixel, rise = rng.integer(-4, 4) * (kPixel / 2);
        const std::int64_t width = rng.integer(1, kPixel);  // 1/256 to 1 pixel across
        const Triangle thin = {Point{x0, y0}, Point{x0 + len, y0 + rise}, Point{x0 + len, y0 + rise + width}};
        if (const auto t = positive(rng.integer(0, 1) ? thin : Triangle{thin[1], thin[0], thin[2]}))
          return same_coverage(*t, [](int, int) { return true; });
      }
    });
  });

  grader.check("shared_edges", 3, "a 24x16-pixel rectangle tiled by 50 triangles (a jittered grid and a fan): every pixel covered by as many triangles as Glass covers it with, once inside", [&] {
    course::Random rng(106);
    const std::vector<Triangle> triangles = tiling(rng);
    const glass::Image expected = coverage_picture(triangles, 24, 16, 16, [](const Triangle& t, int x, int y) {
      return glass::covers_centre(glass::make_edges(t), x, y);
    });
    const glass::Image got = coverage_picture(triangles, 24, 16, 16, [](const Triangle& t, int x, int y) {
      return STUDENT_CALL(student::covers(t, x, y));
    });
    course::Verdict v = grader.compare_pictures("shared_edges", expected, got, 0);
    if (!v.passed) {  // name the first pixel and triangle, as a call
      for (const Triangle& t : triangles)
        if (const auto wrong = same_coverage(t, [](int, int) { return true; })) {
          v.message += "; e.g. " + *wrong;
          break;
        }
    }
    return v;
  }, {.partial_floor = 0.9});  // 90 % of the picture right gives nothing, all of it 3 points

  return grader.finish();
}
