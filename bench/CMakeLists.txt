# Benchmarks (see the README's Performance section). bench_frames needs OSMesa
# (Debian libosmesa6-dev) for its peer, Mesa's OpenGL fixed-function pipeline on llvmpipe.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
if(OSMESA_FOUND)
  add_executable(bench_frames frames/main.cpp frames/scenes.cpp frames/d3d9_renderer.cpp peers/gl_renderer.cpp)
  target_include_directories(bench_frames PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(bench_frames PRIVATE d3d9emu PkgConfig::OSMESA)
  target_compile_definitions(bench_frames PRIVATE BENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  # bench_profile for the GL peer: a process without our library, for its peak memory.
  add_executable(bench_gl_profile frames/profile.cpp frames/scenes.cpp peers/gl_renderer.cpp)
  target_include_directories(bench_gl_profile PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(bench_gl_profile PRIVATE PkgConfig::OSMESA)
  target_compile_definitions(bench_gl_profile PRIVATE BENCH_GL_PEER)
  add_dependencies(bench_frames bench_profile bench_gl_profile)
else()
  message(STATUS "OSMesa not found: bench_frames is not built (apt-get install libosmesa6-dev)")
endif()

# One scene on one of our backends, for profiling and for alternating two library builds.
add_executable(bench_profile frames/profile.cpp frames/scenes.cpp frames/d3d9_renderer.cpp)
target_include_directories(bench_profile PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_profile PRIVATE d3d9emu)

# One 4M-vertex draw: its time and how much memory it takes beyond its buffer and targets.
add_executable(bench_big_draw memory/big_draw.cpp)
target_include_directories(bench_big_draw PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_big_draw PRIVATE d3d9emu)

# Micro-benchmarks of the CPU backend's stages, against its internal headers.
find_package(benchmark CONFIG REQUIRED)
add_executable(bench_micro micro/micro.cpp)
target_include_directories(bench_micro PRIVATE ${PROJECT_SOURCE_DIR}/d3d9emu)
target_link_libraries(bench_micro PRIVATE d3d9emu benchmark::benchmark glm::glm hwy::hwy)
