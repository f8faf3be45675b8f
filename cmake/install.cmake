# cmake --install: the static library, its headers, and a CMake package, so a course's own
# repository can say
#
#   find_package(glass 0.1 REQUIRED)
#   target_link_libraries(autograder PRIVATE glass::glass)
#
# Layout under the prefix:
#   lib/libglass.a
#   include/glass/...                  rasterizer/'s headers, folders kept: <glass.hpp>, <scene/render.hpp>
#   lib/cmake/glass/glassConfig.cmake  (+ glassConfigVersion.cmake, glassTargets*.cmake)
#   share/glass/gdb/glass_printers.py  the gdb pretty-printers (tools/gdb/)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GLASS_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/glass)

# Glass's headers are C++20: a consumer gets -std=c++20 (or later) from glass::glass even if
# its own project does not ask for it.
target_compile_features(glass INTERFACE cxx_std_20)

# include/glass is also the target's INSTALL_INTERFACE include directory (CMakeLists.txt).
install(TARGETS glass EXPORT glassTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/rasterizer/ DESTINATION include/glass FILES_MATCHING PATTERN "*.hpp")
# The exported target carries GLM_FORCE_DEPTH_ZERO_TO_ONE and -ffp-contract=off (the glass
# target's interface); its link interface names the dependencies glassConfig.cmake finds.
install(EXPORT glassTargets NAMESPACE glass:: FILE glassTargets.cmake DESTINATION ${GLASS_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/glassConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/glassConfig.cmake
                              INSTALL_DESTINATION ${GLASS_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the interface, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/glassConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/glassConfig.cmake ${PROJECT_BINARY_DIR}/glassConfigVersion.cmake
        DESTINATION ${GLASS_INSTALL_CMAKEDIR})

if(EXISTS ${PROJECT_SOURCE_DIR}/tools/gdb/glass_printers.py)
  install(FILES ${PROJECT_SOURCE_DIR}/tools/gdb/glass_printers.py DESTINATION ${CMAKE_INSTALL_DATADIR}/glass/gdb)
endif()
