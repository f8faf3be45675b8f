// Assignment 1: write these three functions (see handout.md). They compile as they are and
// return a wrong answer; the grader (grade_01_coverage) says what it checks.
#include "coverage.hpp"

namespace student {

std::int64_t edge_function([[maybe_unused]] Point a, [[maybe_unused]] Point b, [[maybe_unused]] Point p) {
  return 0;  // TODO: twice the signed area of (a, b, p)
}

bool is_top_left([[maybe_unused]] Point a, [[maybe_unused]] Point b) {
  return false;  // TODO: the top-left rule
}

bool covers([[maybe_unused]] const std::array<Point, 3>& v, [[maybe_unused]] int x, [[maybe_unused]] int y) {
  return false;  // TODO: the three edge functions at the pixel centre, and the rule for ties
}

}  // namespace student
