# 3.22 (Ubuntu 22.04's) is the oldest CMake this file asks: nothing in it, cmake/ or course/ is
# newer, and 3.23 to 3.25's policies (CMP0129 to CMP0140) touch nothing it does. Up to 3.25 each
# policy is NEW, as it was when 3.25 was the minimum. (CMakePresets.json asks 3.25: the presets.)
cmake_minimum_required(VERSION 3.22...3.25)
project(glass VERSION 0.1.0 DESCRIPTION "A see-through software rasterizer" LANGUAGES CXX)

option(GLASS_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(GLASS_BUILD_TESTS "Build the tests" ON)
option(GLASS_BUILD_EXAMPLES "Build the examples" ON)
option(GLASS_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(GLASS_BUILD_TOOLS "Build the glass command (tools/glass)" ON)
option(GLASS_BUILD_COURSE "Build the course kit's graders (course/)" ON)
option(GLASS_BUILD_FUZZERS "Build the libFuzzer targets (clang only; see fuzz/)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Dependencies: Debian packages only (scripts/setup.sh installs them).
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)  # Debian's libtinyobjloader-dev: single precision (its header; see below)
find_package(TinyGLTF REQUIRED)       # Debian's libtinygltf-dev (2.7)
# meshoptimizer (0.18, simplification): Debian's libmeshoptimizer-dev, or, with
# GLASS_MESHOPTIMIZER_SOURCE naming its source tree (Debian's source package, which
# scripts/debian_source.sh fetches with apt-get source), its files compiled into the library under
# Glass's float rules (-ffp-contract=off). Debian's amd64 binary has no fused multiply-add (x86-64's
# baseline has none); its arm64 binary has 130 (GCC contracts by default, and ARMv8 has FMA),
# which change lod_normal_map.png: an aarch64 build must say GLASS_MESHOPTIMIZER_SOURCE.
set(GLASS_MESHOPTIMIZER_SOURCE "" CACHE PATH "meshoptimizer's source tree, compiled into Glass with -ffp-contract=off (empty: Debian's library)")
if(NOT GLASS_MESHOPTIMIZER_SOURCE)
  find_package(meshoptimizer REQUIRED)
  if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    message(WARNING "Debian's libmeshoptimizer on ${CMAKE_SYSTEM_PROCESSOR} may hold fused multiply-adds (arm64's "
                    "does: lod_normal_map.png then differs). Say -DGLASS_MESHOPTIMIZER_SOURCE=$(bash scripts/debian_source.sh "
                    "meshoptimizer), as scripts/setup.sh does.")
  endif()
endif()
find_package(nlohmann_json REQUIRED)  # Debian's nlohmann-json3-dev (3.11): scene files, traces as JSON
find_package(PkgConfig REQUIRED)
# Through pkg-config: Debian's OpenImageIO CMake config names /usr/include/opencv4.
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)

# Determinism: no -ffast-math anywhere; no fused multiply-add contraction, so Debug and
# Release (and any optimisation level) compute the same floats and the same image.
add_library(glass_flags INTERFACE)
target_compile_options(glass_flags INTERFACE -ffp-contract=off -fno-fast-math -Wall -Wextra
                       $<$<BOOL:${GLASS_WERROR}>:-Werror>)

# The longest translation units first (the pbr and normal-mapped variants take 15 to 52 s each):
# the Makefile compiles in this order, so the second core works through the short ones meanwhile
# instead of waiting at the end for one long one.
add_library(glass
  rasterizer/scene/render_variants_pbr.cpp
  rasterizer/shading/shaders/library_draws_pbr.cpp
  rasterizer/scene/render_variants_normal_mapped.cpp
  rasterizer/shading/shaders/library_draws_mapped.cpp
  rasterizer/scene/render_variants_phong.cpp
  rasterizer/scene/render_variants_gouraud.cpp
  rasterizer/scene/render_variants_flat.cpp
  rasterizer/shading/shaders/library_draws_lit.cpp
  rasterizer/image.cpp
  rasterizer/geometry/bake.cpp
  rasterizer/geometry/gltf.cpp
  rasterizer/geometry/mikktspace.cpp
  rasterizer/geometry/obj.cpp
  rasterizer/geometry/shapes.cpp
  rasterizer/geometry/simplify.cpp
  rasterizer/geometry/tangents.cpp
  rasterizer/geometry/tinyobjloader.cpp
  rasterizer/pipeline/debug_break.cpp
  rasterizer/pipeline/render_target.cpp
  rasterizer/pipeline/stats.cpp
  rasterizer/pipeline/tiles.cpp
  rasterizer/pipeline/trace.cpp
  rasterizer/scene/render.cpp
  rasterizer/scene/render_variants_unlit.cpp
  rasterizer/scene/file_materials.cpp
  rasterizer/scene/json_reader.cpp
  rasterizer/scene/scene.cpp
  rasterizer/scene/settings.cpp
  rasterizer/scene/scene_file.cpp
  rasterizer/scene/showcase.cpp
  rasterizer/texture/mipmap.cpp
  rasterizer/texture/sampler.cpp
  rasterizer/texture/texture.cpp
)
add_library(glass::glass ALIAS glass)
target_include_directories(glass PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/rasterizer>
                                         $<INSTALL_INTERFACE:include/glass>)
# The depth convention, decided once for everything that links Glass (see math.hpp).
target_compile_definitions(glass PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE)
# tinyobjloader: Debian's header only (in /usr/include), its implementation compiled into the
# library (rasterizer/geometry/tinyobjloader.cpp, under Glass's float rules), not its binary.
target_link_libraries(glass PUBLIC glm::glm PkgConfig::OpenImageIO PRIVATE $<BUILD_INTERFACE:glass_flags>
                      TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
if(GLASS_MESHOPTIMIZER_SOURCE)
  file(GLOB glass_meshoptimizer_sources ${GLASS_MESHOPTIMIZER_SOURCE}/src/*.cpp)
  if(NOT glass_meshoptimizer_sources OR NOT EXISTS ${GLASS_MESHOPTIMIZER_SOURCE}/src/meshoptimizer.h)
    message(FATAL_ERROR "GLASS_MESHOPTIMIZER_SOURCE is '${GLASS_MESHOPTIMIZER_SOURCE}': no meshoptimizer source tree (src/meshoptimizer.h) there")
  endif()
  target_sources(glass PRIVATE ${glass_meshoptimizer_sources})
  target_include_directories(glass PRIVATE $<BUILD_INTERFACE:${GLASS_MESHOPTIMIZER_SOURCE}/src>)
  set_source_files_properties(${glass_meshoptimizer_sources} PROPERTIES COMPILE_OPTIONS "-w")  # its code, its warnings
  message(STATUS "Glass: meshoptimizer compiled from ${GLASS_MESHOPTIMIZER_SOURCE} (-ffp-contract=off)")
else()
  target_link_libraries(glass PRIVATE meshoptimizer::meshoptimizer)
endif()
target_compile_options(glass INTERFACE -ffp-contract=off)

# The wide path's instruction set (rasterizer/wide.hpp). Its 8 lanes are one 256-bit AVX2
# register or two SSE2 ones: the same bits either way (no FMA: -mavx2 does not enable it, and
# -ffp-contract=off would not contract anyway). "auto" uses AVX2 when the machine that builds
# has it; "avx2" always (the binaries then need an AVX2 CPU); "baseline" the x86-64 baseline.
# On aarch64 the option chooses nothing: NEON is ARMv8's baseline, and the wide path always uses
# it (two 128-bit registers a WFloat; no FMA there either, -ffp-contract=off); the same bits.
set(GLASS_SIMD "auto" CACHE STRING "Instruction set of the wide path: auto, avx2 or baseline")
set_property(CACHE GLASS_SIMD PROPERTY STRINGS auto avx2 baseline)
if(GLASS_SIMD STREQUAL "auto" AND NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(GLASS_USE_AVX2 OFF)
elseif(GLASS_SIMD STREQUAL "auto")
  include(CheckCXXSourceRuns)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" GLASS_HOST_HAS_AVX2)
  set(GLASS_USE_AVX2 ${GLASS_HOST_HAS_AVX2})
elseif(GLASS_SIMD STREQUAL "avx2")
  set(GLASS_USE_AVX2 ON)
elseif(GLASS_SIMD STREQUAL "baseline")
  set(GLASS_USE_AVX2 OFF)
else()
  message(FATAL_ERROR "GLASS_SIMD is '${GLASS_SIMD}': say auto, avx2 or baseline")
endif()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64|ARM64")
  # ARMv8's baseline has NEON (128-bit): a WFloat is two NEON registers, whatever GLASS_SIMD says.
  message(STATUS "Glass: the wide path uses NEON, aarch64's baseline (GLASS_SIMD=${GLASS_SIMD} is for x86-64)")
elseif(GLASS_USE_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(glass PUBLIC -mavx2)
  message(STATUS "Glass: the wide path uses AVX2 (GLASS_SIMD=${GLASS_SIMD})")
else()
  message(STATUS "Glass: the wide path uses the baseline instruction set (GLASS_SIMD=${GLASS_SIMD})")
endif()

# The wide path's lane type (rasterizer/wide.hpp): std::experimental::simd where the standard
# library has a usable one (libstdc++, GCC 11 and later), else Glass's portable 8-lane type
# (rasterizer/wide_portable.hpp: libc++ 14's <experimental/simd> is declarations only, MSVC has
# none). The two give the same bits (each operation lane by lane); "portable" forces the portable
# type where std::experimental::simd exists too, so that the golden tests prove it (the suite does).
set(GLASS_LANES "auto" CACHE STRING "Lane type of the wide path: auto, std (std::experimental::simd) or portable")
set_property(CACHE GLASS_LANES PROPERTY STRINGS auto std portable)
include(CheckCXXSourceCompiles)
check_cxx_source_compiles([[
#include <experimental/simd>
namespace stdx = std::experimental;
int main() {
  float in[8] = {1, 2, 3, 4, 5, 6, 7, 8}, out[8];
  stdx::fixed_size_simd<float, 8> a(in, stdx::element_aligned);
  stdx::fixed_size_simd<float, 8> b = stdx::sqrt(a * a + 1.0f) / stdx::abs(a);
  stdx::where(a < b, b) = stdx::floor(a);
  const auto i = stdx::static_simd_cast<stdx::fixed_size_simd<int, 8>>(b);
  b.copy_to(out, stdx::element_aligned);
  return stdx::popcount(i > 2) + int(out[0]) + (stdx::all_of(stdx::isfinite(b)) ? 1 : 0);
}]] GLASS_HAS_STD_SIMD)
if(GLASS_LANES STREQUAL "auto")
  if(GLASS_HAS_STD_SIMD)
    set(GLASS_PORTABLE_LANES 0)
  else()
    set(GLASS_PORTABLE_LANES 1)
  endif()
elseif(GLASS_LANES STREQUAL "std")
  if(NOT GLASS_HAS_STD_SIMD)
    message(FATAL_ERROR "GLASS_LANES is 'std' but this standard library has no usable <experimental/simd>: say auto or portable")
  endif()
  set(GLASS_PORTABLE_LANES 0)
elseif(GLASS_LANES STREQUAL "portable")
  set(GLASS_PORTABLE_LANES 1)
else()
  message(FATAL_ERROR "GLASS_LANES is '${GLASS_LANES}': say auto, std or portable")
endif()
target_compile_definitions(glass PUBLIC GLASS_PORTABLE_LANES=${GLASS_PORTABLE_LANES})
if(GLASS_PORTABLE_LANES)
  message(STATUS "Glass: the wide path's lanes are Glass's portable type, rasterizer/wide_portable.hpp (GLASS_LANES=${GLASS_LANES})")
else()
  message(STATUS "Glass: the wide path's lanes are std::experimental::simd (GLASS_LANES=${GLASS_LANES})")
endif()

# The standard scenes (benchmarks/standard_scenes.cpp: every standard scene's shader drawn, about
# 11 s to compile), compiled once for the benchmarks and llvmpipe_agreement_test, not once each.
if(GLASS_BUILD_TESTS OR GLASS_BUILD_BENCHMARKS)
  add_library(glass_standard_scenes OBJECT benchmarks/standard_scenes.cpp)
  target_link_libraries(glass_standard_scenes PUBLIC glass::glass PRIVATE glass_flags)
  target_include_directories(glass_standard_scenes PUBLIC ${PROJECT_SOURCE_DIR}/benchmarks ${PROJECT_SOURCE_DIR}/examples)
  target_compile_definitions(glass_standard_scenes PRIVATE GLASS_IMAGES_DIR="${PROJECT_SOURCE_DIR}/images")
endif()

if(GLASS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(GLASS_BUILD_TOOLS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
if(GLASS_BUILD_COURSE)
  add_subdirectory(course)
endif()
if(GLASS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLASS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
# cmake --install: the library, its headers and glassConfig.cmake, for find_package(glass).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/install.cmake)
  include(cmake/install.cmake)
endif()
if(GLASS_BUILD_FUZZERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
