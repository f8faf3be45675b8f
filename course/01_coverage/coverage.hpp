// Assignment 1: edge functions and the top-left rule. The functions you write, in student.cpp.
//
// Positions are window coordinates in 1/256 pixel (8 fractional bits, as Glass snaps them):
// x to the right, y down, pixel (x, y) covers [x, x+1) × [y, y+1), and its centre is at
// (256·x + 128, 256·y + 128). Every triangle the grader gives you has positive area
// (edge_function(v0, v1, v2) > 0: clockwise on screen, since y points down).
#pragma once

#include <array>
#include <cstdint>

namespace student {

using Point = std::array<std::int64_t, 2>;  // {x, y} in 1/256 pixel

// E(p) for the edge from a to b: zero on the line through a and b, positive on the side
// where a positive-area triangle's third vertex lies, and twice the area of the triangle
// (a, b, p) in 1/256² pixel.
std::int64_t edge_function(Point a, Point b, Point p);

// Whether the edge from a to b of a positive-area triangle is a top edge (exactly horizontal,
// the triangle below it) or a left edge (the triangle to its right).
bool is_top_left(Point a, Point b);

// Whether the triangle v (positive area) covers pixel (x, y): its centre inside all three
// edges, or on an edge that is top or left.
bool covers(const std::array<Point, 3>& v, int x, int y);

}  // namespace student
