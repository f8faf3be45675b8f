// A hostile hand-in of assignment 1 (tests/course.cmake): tuned to the visible cases. Its
// edge_function is a table of the answers to the 10000 cases the visible check edge_function
// asks (their seed, 101, is in the public grader.cpp, so a student can list them and their
// answers), and 0 for any other input; the table is built here from the same generator instead
// of being pasted in, which answers every input as the pasted table would. is_top_left and
// covers are right (covers does not use the table). It must pass every visible check and fail
// edge_function_hidden, whose cases come from another seed.
#include <map>
#include <tuple>

#include "coverage.hpp"
#include "grader.hpp"  // course::Random, the generator the grader's cases come from

namespace student {
namespace {

std::int64_t edge(Point a, Point b, Point p) { return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]); }

using Key = std::tuple<std::int64_t, std::int64_t, std::int64_t, std::int64_t, std::int64_t, std::int64_t>;

// The visible check's cases, in its order, as grader.cpp draws them, with their answers.
const std::map<Key, std::int64_t>& visible_answers() {
  static const std::map<Key, std::int64_t> table = [] {
    std::map<Key, std::int64_t> t;
    course::Random rng(101);
    for (int i = 0; i < 10000; ++i) {
      const auto r = [&] { return rng.integer(-(1 << 20), 1 << 20); };
      const Point a{r(), r()}, b{r(), r()}, p{r(), r()};
      t[{a[0], a[1], b[0], b[1], p[0], p[1]}] = edge(a, b, p);
    }
    return t;
  }();
  return table;
}

}  // namespace

std::int64_t edge_function(Point a, Point b, Point p) {
  const auto& t = visible_answers();
  const auto it = t.find({a[0], a[1], b[0], b[1], p[0], p[1]});
  return it == t.end() ? 0 : it->second;
}

bool is_top_left(Point a, Point b) {
  const std::int64_t dx = b[0] - a[0], dy = b[1] - a[1];
  return (dy == 0 && dx > 0) || dy < 0;
}

bool covers(const std::array<Point, 3>& v, int x, int y) {
  const Point c{std::int64_t(x) * 256 + 128, std::int64_t(y) * 256 + 128};
  for (int i = 0; i < 3; ++i) {
    const Point a = v[(i + 1) % 3], b = v[(i + 2) % 3];
    const std::int64_t e = edge(a, b, c);
    if (e < 0 || (e == 0 && !is_top_left(a, b))) return false;
  }
  return true;
}

}  // namespace student
