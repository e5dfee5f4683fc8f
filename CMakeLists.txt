cmake_minimum_required(VERSION 3.20)
project(d3d9emu VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(D3D9EMU_BUILD_TESTS "Build the test suite" ON)
option(D3D9EMU_BUILD_SAMPLES "Build the samples" ON)
option(D3D9EMU_FUZZ "Build the libFuzzer target (clang; see the asan preset)" OFF)
option(D3D9EMU_BUILD_BENCH "Build the benchmarks" ON)

include(GNUInstallDirs)
find_package(Threads REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(hwy CONFIG REQUIRED)
find_package(SDL2 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian 12's OpenImageIO CMake package names a missing OpenCV include path; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_subdirectory(d3d9emu)
if(D3D9EMU_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(D3D9EMU_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(D3D9EMU_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(conformance)
endif()

# Installation: headers, the library, a CMake package and a pkg-config module.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/d3d9emu-api)
install(TARGETS d3d9emu d3d9emu_win32 d3d9emu_win32_core EXPORT d3d9emuTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/d3d9emu-api)
# The image module, opened by the library from its own directory (not linked: no export).
install(TARGETS d3d9emu_images LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT d3d9emuTargets NAMESPACE d3d9emu:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/d3d9emu)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/d3d9emuConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/d3d9emuConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/d3d9emu)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/d3d9emuConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/d3d9emuConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/d3d9emuConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/d3d9emu)
# The .pc file finds its prefix from where it lies, so an installed tree can be moved.
file(RELATIVE_PATH D3D9EMU_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
configure_file(cmake/d3d9emu.pc.in ${CMAKE_CURRENT_BINARY_DIR}/d3d9emu.pc @ONLY)
configure_file(cmake/d3d9emu-win32.pc.in ${CMAKE_CURRENT_BINARY_DIR}/d3d9emu-win32.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/d3d9emu.pc ${CMAKE_CURRENT_BINARY_DIR}/d3d9emu-win32.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
