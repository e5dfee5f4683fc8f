# The library, one folder per pipeline stage (see docs/architecture.md).
add_library(d3d9emu SHARED
  api/buffer9.cpp
  api/device9.cpp
  api/device9_draw.cpp
  api/device9_process_vertices.cpp
  api/device9_resources.cpp
  api/device9_state.cpp
  api/device9_unsupported.cpp
  api/direct3d9.cpp
  api/guids.cpp
  api/index_range.cpp
  api/object_tracker.cpp
  api/query9.cpp
  api/state_block9.cpp
  api/surface9.cpp
  api/swap_chain9.cpp
  api/texture_images.cpp
  api/vertex_declaration9.cpp
  backends/factory.cpp
  backends/cpu/clipper.cpp
  backends/cpu/cpu_backend.cpp
  backends/cpu/cpu_resources.cpp
  backends/cpu/pixel_span.cpp
  backends/cpu/rasterizer.cpp
  backends/cpu/texture_sampler.cpp
  backends/cpu/texture_stages.cpp
  backends/cpu/vertex_lanes.cpp
  backends/cpu/vertex_processor.cpp
  backends/vulkan/ffp_shaders.cpp
  backends/vulkan/shader_cache.cpp
  backends/vulkan/vulkan_api.cpp
  backends/vulkan/vulkan_backend.cpp
  backends/vulkan/vulkan_device.cpp
  backends/vulkan/vulkan_swapchain.cpp
  d3dx/dds_file.cpp
  d3dx/d3dx_font.cpp
  d3dx/d3dx_volume.cpp
  d3dx/d3dx_line.cpp
  d3dx/d3dx_surface.cpp
  d3dx/d3dx_math.cpp
  d3dx/d3dx_mesh.cpp
  d3dx/d3dx_tangent_frame.cpp
  d3dx/d3dx_objects.cpp
  d3dx/d3dx_shapes.cpp
  d3dx/d3dx_sprite.cpp
  d3dx/d3dx_teapot.cpp
  d3dx/d3dx_texture.cpp
  d3dx/d3dx_vertex_format.cpp
  d3dx/d3dx_xfile.cpp
  d3dx/image_pixels.cpp
  d3dx/xfile_tokens.cpp
  ffp/ffp_reduce.cpp
  ffp/fvf.cpp
  ffp/vertex_blend.cpp
  ffp/vertex_declaration.cpp
  formats/texture_formats.cpp
  present/capture.cpp
  present/image_file.cpp
  present/window_presenter.cpp
  state/device_state.cpp
  util/config.cpp
  util/environment.cpp
  util/log.cpp
  util/thread_pool.cpp
  util/win32_time.cpp
  text/font_face.cpp
  text/text_layout.cpp
)
target_include_directories(d3d9emu
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/d3d9emu-api>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(d3d9emu PRIVATE -Wall -Wextra)
# MSVC's #pragma warning and #pragma comment in programs that include our headers: GCC 12
# warns of them under -Wall whatever a header says (the pkg-config module passes the same).
target_compile_options(d3d9emu INTERFACE -Wno-unknown-pragmas)
# The library's calls to its own functions bind inside it: no PLT jump per call (a call
# per pixel run went through one) and inlining across them is allowed. Programs do not
# replace our functions with their own.
target_compile_options(d3d9emu PRIVATE -fno-semantic-interposition)
target_link_options(d3d9emu PRIVATE -Wl,-Bsymbolic-functions)
# The static libraries linked in (glslang, SPIRV-Tools) stay inside: a program with its own
# glslang or SPIRV-Tools must not meet ours.
target_link_options(d3d9emu PRIVATE -Wl,--exclude-libs,ALL)
target_link_libraries(d3d9emu PRIVATE glm::glm hwy::hwy SDL2::SDL2 Threads::Threads ${CMAKE_DL_LIBS})
# Image files: OpenImageIO in a module of its own beside the library, opened when a program
# first reads or writes one (present/image_codec.h says why).
add_library(d3d9emu_images MODULE present/image_codec.cpp)
target_include_directories(d3d9emu_images PRIVATE ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(d3d9emu_images PRIVATE -Wall -Wextra -fvisibility=hidden)
target_link_libraries(d3d9emu_images PRIVATE PkgConfig::OIIO)
set_target_properties(d3d9emu_images PROPERTIES OUTPUT_NAME d3d9emu-images PREFIX lib
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# A program linked with the library gets the module too.
add_dependencies(d3d9emu d3d9emu_images)
# PNG files (captures) are written by libpng without the module.
find_package(PNG REQUIRED)
target_link_libraries(d3d9emu PRIVATE PNG::PNG)
# Text (ID3DXFont, GDI on surfaces): FreeType rasterises the face fontconfig matches to the name.
pkg_check_modules(FONTS REQUIRED IMPORTED_TARGET freetype2 fontconfig)
target_link_libraries(d3d9emu PRIVATE PkgConfig::FONTS)
# MSZIP-compressed .x files: zlib inflates their deflate blocks.
target_link_libraries(d3d9emu PRIVATE ZLIB::ZLIB)
# ID3DXMesh::Optimize's vertex-cache and strip orders.
target_link_libraries(d3d9emu PRIVATE meshoptimizer::meshoptimizer)
# Vulkan: headers only (the loader is opened at run time), and glslang as static libraries.
# Debian's glslang CMake package wants the glslangValidator tool, so the libraries are found one by one.
find_path(VULKAN_INCLUDE_DIR vulkan/vulkan.h REQUIRED)
find_path(GLSLANG_INCLUDE_DIR glslang/Public/ShaderLang.h REQUIRED)
foreach(lib glslang SPIRV MachineIndependent GenericCodeGen OSDependent OGLCompiler glslang-default-resource-limits
            SPIRV-Tools-opt SPIRV-Tools)
  find_library(GLSLANG_LIB_${lib} NAMES ${lib} REQUIRED)
  list(APPEND GLSLANG_LIBRARIES ${GLSLANG_LIB_${lib}})
endforeach()
target_include_directories(d3d9emu SYSTEM PRIVATE ${VULKAN_INCLUDE_DIR} ${GLSLANG_INCLUDE_DIR})
# Listed twice: the static libraries refer to each other in a circle.
target_link_libraries(d3d9emu PRIVATE ${GLSLANG_LIBRARIES} ${GLSLANG_LIBRARIES})
# Vulkan structures are written {sType} with the rest zero, as Vulkan code is.
set_source_files_properties(backends/vulkan/vulkan_backend.cpp backends/vulkan/vulkan_device.cpp
  backends/vulkan/vulkan_swapchain.cpp PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)
# glslang is built without RTTI: the file that uses its classes is too (else UBSan's vptr
# check refers to type information the library does not have). Its code from glslang's
# headers stays hidden, as the static libraries are.
set_source_files_properties(backends/vulkan/shader_cache.cpp
  PROPERTIES COMPILE_OPTIONS "-Wno-missing-field-initializers;-fno-rtti;-fvisibility=hidden")
# The lanes give the scalar code's bits only without fused multiply-adds.
set_source_files_properties(backends/cpu/vertex_lanes.cpp backends/cpu/vertex_processor.cpp
  backends/cpu/pixel_span.cpp backends/cpu/rasterizer.cpp
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_target_properties(d3d9emu PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

# The Win32 layer the SDK tutorials need (<windows.h>), on SDL2: an optional library.
# d3d9emu_win32 adds main() for programs that define WinMain or wWinMain;
# d3d9emu_win32_core is the same without main(), for tests that bring their own.
add_library(d3d9emu_win32_core STATIC
  win32/gdi.cpp
  win32/input.cpp
  win32/message_queue.cpp
  win32/scripted_input.cpp
  win32/system.cpp
  win32/virtual_keys.cpp
  win32/windows.cpp
)
target_include_directories(d3d9emu_win32_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(d3d9emu_win32_core PRIVATE -Wall -Wextra)
target_link_libraries(d3d9emu_win32_core PUBLIC d3d9emu PRIVATE SDL2::SDL2)
# Programs written for Windows rely on MSVC doing no type-based alias analysis (a float handed
# to SetRenderState as *(DWORD*)&f): they are compiled without it (d3d9emu-win32.pc says so too).
target_compile_options(d3d9emu_win32_core INTERFACE -fno-strict-aliasing)
add_library(d3d9emu_win32 STATIC win32/entry.cpp)
target_compile_options(d3d9emu_win32 PRIVATE -Wall -Wextra)
target_link_libraries(d3d9emu_win32 PUBLIC d3d9emu_win32_core)
