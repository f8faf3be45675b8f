# One test file per stage, mirroring rasterizer/. Golden images live in images/golden/;
# a failing comparison writes its render and a diff image into the build's test_output/.
find_package(GTest REQUIRED)
include(GoogleTest)

function(glass_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE glass::glass glass_flags GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE GLASS_IMAGES_DIR="${PROJECT_SOURCE_DIR}/images"
                                             GLASS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_output")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(test IN ITEMS
    varyings_test clip_test setup_test rasterize_halfspace_test interpolate_test depth_test stats_test draw_test
    render_target_test image_test sampler_test mipmap_test texture_system_test hello_texture_test photo_cube_test
    texture_filtering_test shapes_test obj_test camera_test reflectance_test shaders_test shading_models_test
    lit_texture_test normal_map_test tangents_test mikktspace_test gltf_test normal_mapping_test
    normal_mapping_example_test simplify_test bake_test lod_normal_map_test
    stability_geometry_test stability_depth_test property_test stability_shading_test stability_texture_test
    stability_tangents_test bad_input_test scene_file_test render_test trace_test counters_test debug_views_test
    glass_cli_test gdb_test rasterize_scanline_test tiles_test accuracy_cost_test allocation_test
    glass_math_test rasterize_quads_test wide_fragment_test settings_table_test pbr_test
    file_materials_test srgb8_target_test wide_portable_test)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${test}.cpp)
    glass_test(${test})
  endif()
endforeach()

# fuzz/: the fuzz targets' functions, compiled here without libFuzzer, replay every seed and
# kept crash input (fuzz/corpus/<target>/, fuzz/crashes/<target>/) in every build.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regression_test.cpp)
  add_executable(fuzz_regression_test fuzz_regression_test.cpp ${PROJECT_SOURCE_DIR}/fuzz/obj_target.cpp
                 ${PROJECT_SOURCE_DIR}/fuzz/gltf_target.cpp ${PROJECT_SOURCE_DIR}/fuzz/rasterizer_target.cpp)
  target_link_libraries(fuzz_regression_test PRIVATE glass::glass glass_flags GTest::gtest GTest::gtest_main)
  target_compile_definitions(fuzz_regression_test PRIVATE GLASS_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz")
  gtest_discover_tests(fuzz_regression_test DISCOVERY_TIMEOUT 60)
endif()

# The glass command, run as a subprocess by its test.
if(TARGET glass_cli AND TARGET glass_cli_test)
  add_dependencies(glass_cli_test glass_cli)
  target_compile_definitions(glass_cli_test PRIVATE GLASS_CLI="$<TARGET_FILE:glass_cli>"
                             GLASS_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")
  if(GLASS_HAVE_SDL2)  # glass view has its window (tools/CMakeLists.txt)
    target_compile_definitions(glass_cli_test PRIVATE GLASS_CLI_HAS_VIEW)
  endif()
endif()
foreach(test IN ITEMS scene_file_test wide_fragment_test render_test)
  if(TARGET ${test})
    target_compile_definitions(${test} PRIVATE GLASS_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")
  endif()
endforeach()
if(TARGET file_materials_test)  # the gallery's scenes (examples/gallery/, assets from assimp-testmodels)
  target_compile_definitions(file_materials_test PRIVATE GLASS_GALLERY_DIR="${PROJECT_SOURCE_DIR}/examples/gallery")
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/llvmpipe.cmake)
  include(llvmpipe.cmake)  # llvmpipe_agreement_test: Glass's images against Mesa's llvmpipe, where it is installed
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gdb.cmake)
  include(gdb.cmake)  # gdb_test's subject program, built for the debugger
endif()
include(docs.cmake)  # Docs.*: the documentation site, built by mkdocs --strict
if(GLASS_BUILD_COURSE)
  include(course.cmake)  # Course.*: each assignment's grader against the stub, the reference and a wrong solution
endif()
include(readme.cmake)  # Readme.*: the README's shader compiles and draws
include(include_layers.cmake)  # IncludeLayers.*: no room of rasterizer/ includes a room after it
