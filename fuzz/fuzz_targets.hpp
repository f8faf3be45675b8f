// The fuzz targets as plain functions: one input (bytes) in, return normally or report a finding.
//
// The libFuzzer entry points (*_fuzzer.cpp, clang only) call these, and so does
// tests/fuzz_regression_test.cpp (any compiler, no libFuzzer), which replays every file of
// fuzz/corpus/<target>/ and fuzz/crashes/<target>/ in the ordinary test run.
//
// Each function returns 0 when the input was handled: loaded, drawn, or refused with a
// glass::Error (bad input is allowed to be refused; that is the loaders' contract). Anything
// else is a finding: a crash or sanitizer report, an exception other than glass::Error, or a
// broken promise of the API, which is reported by throwing FuzzFinding (under libFuzzer that
// ends in std::terminate, an abort libFuzzer records as a crash with the message printed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace glass::fuzz {

// A promise of Glass's API that an input broke (not a glass::Error: those are allowed).
class FuzzFinding : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// load_obj on the input. The bytes before the first NUL are the OBJ file, those after it
// the MTL file "m.mtl" next to it (absent when there is no NUL), so `mtllib m.mtl` in the
// OBJ part lets the fuzzer reach materials too. A loaded model must be well formed:
// indices in range, finite positions and uvs, unit normals, materials in range.
int fuzz_obj(const std::uint8_t* data, std::size_t size);

// load_gltf on the input as one file (.glb when it starts with "glTF", .gltf otherwise;
// load_gltf itself tells them by the magic). A loaded model must be well formed as above,
// with tangents zero or unit with w = ±1.
int fuzz_gltf(const std::uint8_t* data, std::size_t size);

// One draw of random clip-space triangles into a small target: the bytes choose the target
// (at most 64 × 64, with or without depth), the DrawOptions (cull, depth test, compare, write,
// interpolation, viewport, scissor), the shader's fragment mode (colour, discard, exact or
// quad derivatives) and the vertices as raw floats (NaN, infinities, denormals and huge
// values included); see rasterizer_target.cpp for the layout. After the draw: every colour
// and depth is finite, depth in [0, 1], no pixel outside viewport ∩ scissor ∩ target changed,
// and the DrawStats add up (stats.hpp).
int fuzz_rasterizer(const std::uint8_t* data, std::size_t size);

}  // namespace glass::fuzz
