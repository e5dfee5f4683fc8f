# The tutorials as their authors wrote them: one line each, no source change for Linux.
# UNICODE, as a Visual Studio project's "Character Set: Unicode" defines it, selects the
# W functions and TCHAR = WCHAR for the tutorials written with L"strings" and wWinMain.
# A second name builds the same source as another variant, with that macro defined (as
# the SDK selected the Textures tutorial's SHOW_HOW_TO_USE_TCI).
function(add_d3d9_tutorial name)
  cmake_parse_arguments(T "UNICODE" "SOURCE;DEFINE" "" ${ARGN})
  if(NOT T_SOURCE)
    set(T_SOURCE ${name})
  endif()
  add_executable(tutorial_${name} ${T_SOURCE}/main.cpp)
  target_link_libraries(tutorial_${name} PRIVATE d3d9emu_win32)
  if(T_UNICODE)
    target_compile_definitions(tutorial_${name} PRIVATE UNICODE _UNICODE)
  endif()
  if(T_DEFINE)
    target_compile_definitions(tutorial_${name} PRIVATE ${T_DEFINE})
  endif()
endfunction()

add_d3d9_tutorial(createdevice UNICODE)
add_d3d9_tutorial(vertices)
add_d3d9_tutorial(matrices)
add_d3d9_tutorial(lights UNICODE)
add_d3d9_tutorial(textures UNICODE)
add_d3d9_tutorial(textures_tci UNICODE SOURCE textures DEFINE SHOW_HOW_TO_USE_TCI)
add_d3d9_tutorial(meshes UNICODE)
# Its mesh, beside the tutorials (made by meshes/make_spindle.py, ours to ship).
configure_file(meshes/spindle.x ${CMAKE_CURRENT_BINARY_DIR}/spindle.x COPYONLY)
