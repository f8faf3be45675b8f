# libFuzzer targets (clang only): obj_fuzzer, gltf_fuzzer, rasterizer_fuzzer. Configure with
# the "asan" preset (cmake --preset asan), which builds the whole glass library (and the tests)
# with -fsanitize=fuzzer-no-link,address,undefined; each fuzzer links -fsanitize=fuzzer for
# libFuzzer's main. scripts/fuzz.sh builds and runs them; fuzz/README.md says how.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GLASS_BUILD_FUZZERS needs clang with libFuzzer (Debian: clang, libclang-rt-14-dev), "
                      "not ${CMAKE_CXX_COMPILER_ID}: configure with `cmake --preset asan`")
endif()

foreach(target IN ITEMS obj gltf rasterizer)
  add_executable(${target}_fuzzer ${target}_fuzzer.cpp ${target}_target.cpp)
  target_link_libraries(${target}_fuzzer PRIVATE glass::glass glass_flags)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
