# Cross-building Glass for 64-bit ARM (aarch64) with Debian's g++-aarch64-linux-gnu, against a
# sysroot of Debian's arm64 packages (scripts/arm64_sysroot.sh makes one), the programs run
# under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR, which ctest uses too):
#
#   cmake -S . -B build/aarch64 -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake \
#         -DGLASS_ARM64_SYSROOT=$HOME/.cache/glass/arm64/sysroot \
#         -DGLASS_MESHOPTIMIZER_SOURCE=$HOME/.cache/glass/arm64/meshoptimizer
#
# scripts/golden_build.sh aarch64 does this for the suite (scripts/test.sh, step 8).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(GLASS_ARM64_SYSROOT "$ENV{GLASS_ARM64_SYSROOT}" CACHE PATH "Debian's arm64 packages, unpacked (scripts/arm64_sysroot.sh)")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES GLASS_ARM64_SYSROOT)  # the configure checks' projects too
if(NOT GLASS_ARM64_SYSROOT OR NOT EXISTS "${GLASS_ARM64_SYSROOT}/usr/include")
  message(FATAL_ERROR "GLASS_ARM64_SYSROOT ('${GLASS_ARM64_SYSROOT}') is no sysroot: run scripts/arm64_sysroot.sh")
endif()
set(CMAKE_SYSROOT "${GLASS_ARM64_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH "${GLASS_ARM64_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# The sysroot's own pkg-config files (OpenImageIO), their paths inside the sysroot.
set(ENV{PKG_CONFIG_LIBDIR} "${GLASS_ARM64_SYSROOT}/usr/lib/aarch64-linux-gnu/pkgconfig:${GLASS_ARM64_SYSROOT}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${GLASS_ARM64_SYSROOT}")
# The libraries' own dependencies (OpenImageIO's), found at link time in the sysroot.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,-rpath-link,${GLASS_ARM64_SYSROOT}/usr/lib/aarch64-linux-gnu -Wl,-rpath-link,${GLASS_ARM64_SYSROOT}/lib/aarch64-linux-gnu")
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L "${GLASS_ARM64_SYSROOT}")
