# One lesson per folder. Each example writes its images into the folder given as its
# first argument (default: out/ in the working directory).
function(glass_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE glass::glass glass_flags)
  target_compile_definitions(${name} PRIVATE GLASS_IMAGES_DIR="${PROJECT_SOURCE_DIR}/images")
endfunction()

glass_example(hello_texture 01_hello_texture/main.cpp)
glass_example(photo_cube 02_photo_cube/main.cpp)
glass_example(texture_filtering 03_texture_filtering/main.cpp)
glass_example(shading_models 04_shading_models/main.cpp)
glass_example(lit_texture 05_lit_texture/main.cpp)
foreach(example IN ITEMS 06_normal_mapping:normal_mapping 07_lod_normal_map:lod_normal_map 08_accuracy_cost:accuracy_cost
                     09_pbr:pbr_spheres)
  string(REPLACE ":" ";" parts ${example})
  list(GET parts 0 folder)
  list(GET parts 1 name)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/main.cpp)
    glass_example(${name} ${folder}/main.cpp)
  endif()
endforeach()

# The default showcase: every example, images into <source>/out/.
add_custom_target(showcase
  COMMAND hello_texture ${PROJECT_SOURCE_DIR}/out
  COMMAND photo_cube ${PROJECT_SOURCE_DIR}/out
  COMMAND texture_filtering ${PROJECT_SOURCE_DIR}/out
  COMMAND shading_models ${PROJECT_SOURCE_DIR}/out
  COMMAND lit_texture ${PROJECT_SOURCE_DIR}/out
  COMMAND normal_mapping ${PROJECT_SOURCE_DIR}/out
  COMMAND lod_normal_map ${PROJECT_SOURCE_DIR}/out
  COMMAND pbr_spheres ${PROJECT_SOURCE_DIR}/out
  DEPENDS hello_texture photo_cube texture_filtering shading_models lit_texture normal_mapping lod_normal_map pbr_spheres
  COMMENT "Rendering the showcase into ${PROJECT_SOURCE_DIR}/out"
  VERBATIM)
