# The tutorials as their authors wrote them: one line each, no source change for Linux.
# UNICODE, as a Visual Studio project's "Character Set: Unicode" defines it, selects the
# W functions and TCHAR = WCHAR for the tutorials written with L"strings" and wWinMain.
function(add_d3d9_tutorial name)
  add_executable(tutorial_${name} ${name}/main.cpp)
  target_link_libraries(tutorial_${name} PRIVATE d3d9emu_win32)
  if("UNICODE" IN_LIST ARGN)
    target_compile_definitions(tutorial_${name} PRIVATE UNICODE _UNICODE)
  endif()
endfunction()

add_d3d9_tutorial(createdevice UNICODE)
add_d3d9_tutorial(vertices)
add_d3d9_tutorial(matrices)
add_d3d9_tutorial(lights UNICODE)
