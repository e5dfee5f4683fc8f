find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Unit and rendering tests against the public API (and, where a stage is tested alone,
# the library's internal headers).
add_executable(d3d9emu_tests
  test_buffers.cpp
  test_clip_planes.cpp
  test_cube_texture.cpp
  test_depth_texture.cpp
  test_d3dx_font.cpp
  test_d3dx_line.cpp
  test_d3dx_math.cpp
  test_d3dx_mesh.cpp
  test_d3dx_objects.cpp
  test_d3dx_surface.cpp
  test_d3dx_vertex_format.cpp
  test_d3dx_volume.cpp
  test_d3dx_xfile.cpp
  test_device.cpp
  test_fog.cpp
  test_fvf.cpp
  test_lifetime.cpp
  test_lighting.cpp
  test_output_merger.cpp
  test_points.cpp
  test_process_vertices.cpp
  test_render_target_texture.cpp
  test_rasterizer.cpp
  test_state_block.cpp
  test_state_defaults.cpp
  test_surface_copies.cpp
  test_swap_chain.cpp
  test_textures.cpp
  test_threads.cpp
  test_validation.cpp
  test_volume_texture.cpp
  test_vertex_blend.cpp
  test_vertex_declaration.cpp
  test_vulkan.cpp
)
target_include_directories(d3d9emu_tests PRIVATE ${PROJECT_SOURCE_DIR}/d3d9emu ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(d3d9emu_tests PRIVATE d3d9emu GTest::gtest_main glm::glm hwy::hwy ZLIB::ZLIB meshoptimizer::meshoptimizer)
# The invalid-call table runs as one test: a process per row would cost more than the rows.
# The Vulkan backend's own tests run apart, with the other Vulkan tests' sanitizer options.
gtest_discover_tests(d3d9emu_tests DISCOVERY_TIMEOUT 60
  TEST_FILTER "-Table/InvalidCall.*:VulkanBackend.*:D3DXFiles.TexturesSaveAsDdsWithEveryLevelAndReadBack")
add_test(NAME invalid_call_table COMMAND d3d9emu_tests --gtest_filter=Table/InvalidCall.*)
# Reading a DDS file with mip levels through OpenImageIO leaves a dynamic TLS entry that
# GCC 12's LeakSanitizer crashes on when it walks the threads at exit (the test passes; the
# leak check faults). Without TLS roots the check runs: apart, with use_tls=0.
add_test(NAME dds_levels_read_back COMMAND d3d9emu_tests --gtest_filter=D3DXFiles.TexturesSaveAsDdsWithEveryLevelAndReadBack)
set_tests_properties(dds_levels_read_back PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:use_tls=0")

# The Win32 layer, in its own executable: it brings the window functions, not main().
find_package(SDL2 CONFIG REQUIRED)
add_executable(d3d9emu_win32_tests test_win32.cpp test_win32_strings.cpp)
target_include_directories(d3d9emu_win32_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/d3d9emu)
target_link_libraries(d3d9emu_win32_tests PRIVATE d3d9emu_win32_core GTest::gtest_main SDL2::SDL2)
gtest_discover_tests(d3d9emu_win32_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-Win32Scripted.*"
  PROPERTIES ENVIRONMENT D3D9EMU_HEADLESS=1)
# D3D9EMU_INPUT and the fixed clock are read once per process: these run in one of their own.
add_test(NAME scripted_input_and_fixed_clocks COMMAND d3d9emu_win32_tests --gtest_filter=Win32Scripted.*)
set_tests_properties(scripted_input_and_fixed_clocks PROPERTIES ENVIRONMENT
  "D3D9EMU_HEADLESS=1;D3D9EMU_FIXED_TIMESTEP_MS=16;D3D9EMU_INPUT=1:key:VK_F2\\;3:click:10,20\\;4:move:5,6\\;5:wheel:-120\\;6:down:A\\;6:bogus")

# The tutorials unchanged, headless: a fixed clock, D3D9EMU_FRAMES to end them through
# their own message loops, and the last captured frame against its golden image.
# The Vulkan backend (lavapipe on a machine without a GPU), validation layer on: any
# validation message aborts the test. The Vulkan tests share one shader cache folder.
# Under the asan preset LeakSanitizer is off for them: lavapipe leaks a little from code the
# loader has unloaded by exit, which no suppression can name (valgrind finds nothing of ours).
set(vulkan_common_env "D3D9EMU_VK_VALIDATION=1;XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/vulkan-cache;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1")
set(vulkan_env "D3D9EMU_BACKEND=vulkan;${vulkan_common_env}")
# Device choice and missing-driver errors (on a fresh machine LeakSanitizer reported 384 bytes
# from lavapipe, already unloaded, in every asan run of these).
add_test(NAME vulkan_backend_choice COMMAND d3d9emu_tests --gtest_filter=VulkanBackend.*)
set_tests_properties(vulkan_backend_choice PROPERTIES ENVIRONMENT "${vulkan_common_env}")
# They run where the build put banana.bmp, as the Textures tutorial looks for it there.
set(tutorials createdevice vertices matrices lights textures textures_tci meshes)
set(tutorial_dir ${PROJECT_BINARY_DIR}/samples/tutorials)
foreach(tutorial ${tutorials})
  foreach(prefix "" vulkan_)
    add_test(NAME ${prefix}tutorial_${tutorial}_headless
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:tutorial_${tutorial}> -DCOMPARE=$<TARGET_FILE:compare_images>
              -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/tutorial_${tutorial}.png
              -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${prefix}tutorial_${tutorial} -DWORKDIR=${tutorial_dir}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_tutorial.cmake)
  endforeach()
  set_tests_properties(vulkan_tutorial_${tutorial}_headless PROPERTIES ENVIRONMENT "${vulkan_env}")
endforeach()

# The corpus (samples/corpus/programs.txt): programs written as D3D9 code is found in the
# wild, each run headless with the keys and clicks its line gives, on both backends, its last
# frame against its golden image; and the two backends' pictures against each other.
file(STRINGS ${PROJECT_SOURCE_DIR}/samples/corpus/programs.txt corpus_lines REGEX "^[a-z]")
# A line of programs.txt: name, charset, frames, then the input entries.
macro(corpus_fields line)
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(GET fields 0 name)
  list(GET fields 2 frames)
  set(input "")
  list(LENGTH fields count)
  if(count GREATER 3)
    list(SUBLIST fields 3 -1 input)
    list(JOIN input " " input)
  endif()
endmacro()
# Where the Vulkan backend may differ more than a golden image's tolerance, and why:
# trilinear filtering on walls seen at a slant, where lavapipe approximates the level of detail
# (as for the conformance suite's perspective floor): mortar lines move by up to 8/255.
set(corpus_vulkan_tolerance_lightmap_room 10)
# photo_snapshot: the same on its trilinear floor (its checker edges move by up to 7/255);
# the photo and the sign agree to 2/255.
set(corpus_vulkan_tolerance_photo_snapshot 8)
# sprite_fountain (no number: the golden rule, 1 pixel in 1000 beyond 2/255): 600 scaled
# sprites a frame, sized by a square root on each backend; a square's edge a hair from a
# pixel centre on one backend is a hair past it on the other, and that row of glow flips.
foreach(line ${corpus_lines})
  corpus_fields("${line}")
  foreach(prefix "" vulkan_)
    set(tolerance "")
    if(prefix STREQUAL "vulkan_")
      set(tolerance "${corpus_vulkan_tolerance_${name}}")
    endif()
    add_test(NAME ${prefix}corpus_${name}_headless
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:corpus_${name}> -DCOMPARE=$<TARGET_FILE:compare_images>
              -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/corpus/${name}.png -DFRAMES=${frames} "-DINPUT=${input}"
              -DMAX_DIFFERENCE=${tolerance} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${prefix}corpus_${name}
              -DWORKDIR=${tutorial_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_tutorial.cmake)
  endforeach()
  set_tests_properties(vulkan_corpus_${name}_headless PROPERTIES ENVIRONMENT "${vulkan_env}")
endforeach()


# The same tutorial sources compile for Windows, against the Windows headers.
add_test(NAME tutorials_compile_against_windows_headers
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/headers/compile_for_windows.sh ${PROJECT_SOURCE_DIR}/samples)

# One tutorial in a real window on Xvfb, started and stopped by the test script.
# On Vulkan the frames reach the window through a Vulkan swap chain (VK_KHR_xlib_surface).
foreach(prefix "" vulkan_)
  add_test(NAME ${prefix}tutorial_lights_in_a_window_on_xvfb
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/test_xvfb.sh $<TARGET_FILE:tutorial_lights>)
  # Two windows, one device: the top view's yellow teapot is in the second window only
  # (an additional swap chain), and on Vulkan both windows have swap chains (60 + 60).
  add_test(NAME ${prefix}corpus_two_views_in_two_windows_on_xvfb
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/test_xvfb.sh $<TARGET_FILE:corpus_two_views> 120)
endforeach()

# Every value the headers declare, printed by a program generated from the headers
# themselves, then compared with mingw-w64's copy of the Windows SDK headers.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(values_cpp ${CMAKE_CURRENT_BINARY_DIR}/print_header_values.cpp)
file(GLOB public_headers ${PROJECT_SOURCE_DIR}/include/*.h ${PROJECT_SOURCE_DIR}/include/d3d9emu/*.h)
add_custom_command(OUTPUT ${values_cpp}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_values.py generate ${PROJECT_SOURCE_DIR}/include ${values_cpp}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_values.py ${public_headers})
add_executable(print_header_values ${values_cpp})
target_link_libraries(print_header_values PRIVATE d3d9emu)
add_test(NAME header_values_match_mingw
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_values.py compare $<TARGET_FILE:print_header_values>)

# The library exports nothing of glslang or SPIRV-Tools, which it links in statically.
add_test(NAME library_exports_no_bundled_library
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_exports.sh $<TARGET_FILE:d3d9emu>)

# The public headers compile on their own in every language mode from C++98 on, warning-free.
foreach(std c++98 c++03 c++11 c++14 c++17 c++20)
  add_test(NAME headers_compile_${std}
    COMMAND ${CMAKE_CXX_COMPILER} -std=${std} -Wall -Wextra -pedantic -Werror -fsyntax-only
            -I${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/headers/all_headers.cpp)
endforeach()
# ... and in the Unicode spelling, where the TCHAR names are the W ones.
foreach(std c++98 c++20)
  add_test(NAME headers_compile_unicode_${std}
    COMMAND ${CMAKE_CXX_COMPILER} -std=${std} -DUNICODE -D_UNICODE -Wall -Wextra -pedantic -Werror -fsyntax-only
            -I${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/headers/all_headers.cpp)
endforeach()

# Golden images of the samples: render, then compare with the committed PNG.
add_executable(compare_images golden/compare_images.cpp)
target_link_libraries(compare_images PRIVATE PkgConfig::OIIO)
# textures_tci is the textures sample with --tci.
foreach(golden lights vertices matrices textures textures_tci)
  string(REPLACE "_tci" "" sample ${golden})
  set(args "")
  if(golden MATCHES "_tci$")
    set(args "--tci")
  endif()
  foreach(prefix "" vulkan_)
    add_test(NAME ${prefix}golden_${golden}
      COMMAND ${CMAKE_COMMAND} -DSAMPLE=$<TARGET_FILE:${sample}> -DARGS=${args} -DCOMPARE=$<TARGET_FILE:compare_images>
              -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/${golden}.png -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${prefix}${golden}.png
              -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.cmake)
  endforeach()
  set_tests_properties(vulkan_golden_${golden} PROPERTIES ENVIRONMENT "${vulkan_env}")
endforeach()

# OpenImageIO opened only for image files other than PNG writes; the Lights sample's peak memory.
add_test(NAME image_module_on_demand
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/memory/image_module_on_demand.sh $<TARGET_FILE:lights>
          ${PROJECT_BINARY_DIR}/samples/tutorials)

# An outside program built against the installed library with pkg-config only.
add_test(NAME installed_library_builds_outside_program
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/install/outside_app.cpp)

# valgrind memcheck on the samples and one unchanged tutorial (headless, a few frames).
add_library(hwy_timer_shim SHARED valgrind/hwy_timer_shim.cpp)
set(memcheck ${CMAKE_CURRENT_SOURCE_DIR}/valgrind/memcheck.sh $<TARGET_FILE:hwy_timer_shim>)
foreach(sample lights vertices matrices textures)
  add_test(NAME memcheck_${sample}
    COMMAND ${memcheck} $<TARGET_FILE:${sample}> --frames 3 --out ${CMAKE_CURRENT_BINARY_DIR}/memcheck_${sample}.png)
endforeach()
add_test(NAME memcheck_tutorial_lights COMMAND ${memcheck} $<TARGET_FILE:tutorial_lights>)
set_tests_properties(memcheck_tutorial_lights PROPERTIES
  ENVIRONMENT "D3D9EMU_HEADLESS=1;D3D9EMU_FRAMES=3;D3D9EMU_FIXED_TIMESTEP_MS=40")

# Load: its own program, so that its memory figures see nothing but its own work.
add_executable(d3d9emu_stress stress/test_stress.cpp)
target_include_directories(d3d9emu_stress PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(d3d9emu_stress PRIVATE d3d9emu GTest::gtest_main)
add_test(NAME stress_load COMMAND d3d9emu_stress)
set_tests_properties(stress_load PROPERTIES TIMEOUT 600)

# The unit tests again, on Vulkan, in one process (a process per test would start the
# driver 230 times): with specialised shaders, with the uber-shader alone, and with
# specialised shaders compiled on a thread while the uber-shader stands in (async).
add_test(NAME vulkan_unit_tests COMMAND d3d9emu_tests)
add_test(NAME vulkan_uber_shader_unit_tests COMMAND d3d9emu_tests)
# (Not the statistics line's exact pipeline reuse count: with a compiler thread it depends on timing.)
add_test(NAME vulkan_async_shader_unit_tests COMMAND d3d9emu_tests --gtest_filter=-Device.StatisticsLineAtRelease)
set_tests_properties(vulkan_unit_tests vulkan_tutorial_lights_in_a_window_on_xvfb
  vulkan_corpus_two_views_in_two_windows_on_xvfb PROPERTIES ENVIRONMENT "${vulkan_env}")
set_tests_properties(vulkan_async_shader_unit_tests PROPERTIES ENVIRONMENT "${vulkan_env};D3D9EMU_VK_SHADERS=async")
set_tests_properties(vulkan_uber_shader_unit_tests PROPERTIES ENVIRONMENT "${vulkan_env};D3D9EMU_VK_SHADERS=uber")
add_test(NAME vulkan_stress_load COMMAND d3d9emu_stress)
set_tests_properties(vulkan_stress_load PROPERTIES ENVIRONMENT "${vulkan_env}" TIMEOUT 600)
# CPU and Vulkan side by side: at most 1/255 apart on every pixel; 2/255 where textures
# are filtered (lavapipe weighs texels in 8-bit steps, the CPU backend in float); the
# point-sampled tutorials as a golden image (1 pixel in 1000 beyond 2/255: a pixel centre on
# a texel edge may land on either side, as on D3D9 hardware).
set(agree_tests "")
foreach(golden lights vertices matrices textures textures_tci)
  string(REPLACE "_tci" "" sample ${golden})
  set(args "")
  set(difference 1)
  if(golden MATCHES "^textures")
    set(difference 2)
  endif()
  if(golden MATCHES "_tci$")
    set(args "--tci")
  endif()
  add_test(NAME backends_agree_${golden}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${sample}> -DSAMPLE=1 -DARGS=${args} -DCOMPARE=$<TARGET_FILE:compare_images>
            -DMAX_DIFFERENCE=${difference} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/backends_${golden}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_backends.cmake)
  list(APPEND agree_tests backends_agree_${golden})
endforeach()
foreach(tutorial ${tutorials})
  set(difference 1)
  if(tutorial MATCHES "^textures")
    set(difference "")
  endif()
  add_test(NAME backends_agree_tutorial_${tutorial}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:tutorial_${tutorial}> -DCOMPARE=$<TARGET_FILE:compare_images>
            -DMAX_DIFFERENCE=${difference} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/backends_tutorial_${tutorial}
            -DWORKDIR=${tutorial_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_backends.cmake)
  list(APPEND agree_tests backends_agree_tutorial_${tutorial})
endforeach()
foreach(line ${corpus_lines})
  corpus_fields("${line}")
  add_test(NAME backends_agree_corpus_${name}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:corpus_${name}> -DCOMPARE=$<TARGET_FILE:compare_images>
            -DFRAMES=${frames} "-DINPUT=${input}" -DMAX_DIFFERENCE=${corpus_vulkan_tolerance_${name}}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/backends_corpus_${name}
            -DWORKDIR=${tutorial_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_backends.cmake)
  list(APPEND agree_tests backends_agree_corpus_${name})
endforeach()
set_tests_properties(${agree_tests} PROPERTIES ENVIRONMENT "${vulkan_common_env}")
# The backends-agree sweep (tests/backends_agree/sweep.cpp): 2000 random fixed-function
# draws on both backends in one process, which must give the same pixels.
add_executable(d3d9emu_backends_agree backends_agree/sweep.cpp)
target_include_directories(d3d9emu_backends_agree PRIVATE ${PROJECT_SOURCE_DIR}/d3d9emu ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(d3d9emu_backends_agree PRIVATE d3d9emu GTest::gtest_main)
add_test(NAME backends_agree_sweep COMMAND d3d9emu_backends_agree)
set_tests_properties(backends_agree_sweep PROPERTIES ENVIRONMENT "D3D9EMU_HEADLESS=1;${vulkan_common_env}")
add_test(NAME vulkan_shader_cache_second_run_compiles_nothing
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vulkan/shader_cache_test.sh $<TARGET_FILE:lights> ${CMAKE_CURRENT_BINARY_DIR}/shader_cache_test)
set_tests_properties(vulkan_shader_cache_second_run_compiles_nothing PROPERTIES ENVIRONMENT "${vulkan_common_env}")

add_subdirectory(fuzz)

