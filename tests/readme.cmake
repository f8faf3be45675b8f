# Readme.TheShaderInTenLinesDraws: the README's C++ example ("A shader in ten lines", its one
# ```cpp block), cut out of README.md when CMake configures, compiled with the warnings of the
# rest and run: the front door's code stays code that compiles and draws. It runs in a folder
# of the build that links to images/, as the README's root-relative texture path expects.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
file(READ ${PROJECT_SOURCE_DIR}/README.md glass_readme)
if(NOT glass_readme MATCHES "```cpp\n([^`]*)```")
  message(FATAL_ERROR "README.md has no ```cpp block: tests/readme.cmake compiles the README's shader")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme/readme_shader.cpp "${CMAKE_MATCH_1}")
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/images ${CMAKE_CURRENT_BINARY_DIR}/readme/images SYMBOLIC)
add_executable(readme_shader ${CMAKE_CURRENT_BINARY_DIR}/readme/readme_shader.cpp)
target_link_libraries(readme_shader PRIVATE glass::glass glass_flags)
add_test(NAME Readme.TheShaderInTenLinesDraws
         COMMAND sh -c "rm -f lit_texture.png && \"$1\" && test -s lit_texture.png" sh $<TARGET_FILE:readme_shader>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/readme)
