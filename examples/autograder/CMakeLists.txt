# A course's autograder, as its own repository would build it: against an installed Glass
# (cmake --install), found with find_package. Nothing here refers to Glass's source tree.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/glass/is/installed
#   cmake --build build && ctest --test-dir build
# 3.22 is Ubuntu 22.04's CMake (Gradescope's image): nothing here is newer; up to 3.25 each policy is NEW.
cmake_minimum_required(VERSION 3.22...3.25)
project(glass_autograder LANGUAGES CXX)

option(AUTOGRADER_WERROR "Treat warnings as errors" OFF)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# glass::glass brings its headers, GLM_FORCE_DEPTH_ZERO_TO_ONE and -ffp-contract=off, so the
# student's shader, compiled here, computes the same floats as Glass's own.
find_package(glass 0.1 REQUIRED)
find_package(GTest REQUIRED)
include(GoogleTest)
enable_testing()

add_executable(autograder_test autograder_test.cpp)
target_link_libraries(autograder_test PRIVATE glass::glass GTest::gtest GTest::gtest_main)
target_compile_options(autograder_test PRIVATE -Wall -Wextra $<$<BOOL:${AUTOGRADER_WERROR}>:-Werror>)
# Where a failing comparison saves the reference, the student's image and where they differ.
target_compile_definitions(autograder_test PRIVATE AUTOGRADER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/autograder_output")
gtest_discover_tests(autograder_test DISCOVERY_TIMEOUT 60)
