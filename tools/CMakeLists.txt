# The glass command: renders a scene file (or the built-in showcase) from the command line.
#   glass render scene.json -o out.png --size 800x600 --stats --trace-pixel 320,240
find_package(CLI11 CONFIG REQUIRED)  # Debian's libcli11-dev (2.1)

add_executable(glass_cli glass/main.cpp glass/view.cpp)
# The library target is already called glass; the program is still `glass`.
set_target_properties(glass_cli PROPERTIES OUTPUT_NAME glass)
target_link_libraries(glass_cli PRIVATE glass::glass glass_flags CLI11::CLI11)
target_compile_definitions(glass_cli PRIVATE GLASS_VERSION="${PROJECT_VERSION}")
# glass view's window (tools/glass/view.hpp): SDL2 from Debian's libsdl2-dev, when it is installed
# (scripts/setup.sh installs it). Without it the rest builds, and `glass view` says what is missing.
find_package(SDL2 CONFIG QUIET)
if(TARGET SDL2::SDL2)
  target_link_libraries(glass_cli PRIVATE SDL2::SDL2)
  target_compile_definitions(glass_cli PRIVATE GLASS_HAVE_SDL2)
  set(GLASS_HAVE_SDL2 ON PARENT_SCOPE)
  message(STATUS "glass view: SDL2 ${SDL2_VERSION} found")
else()
  message(STATUS "glass view: SDL2 not found (libsdl2-dev); glass view will say so")
endif()

# cmake --install: bin/glass.
include(GNUInstallDirs)
install(TARGETS glass_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
