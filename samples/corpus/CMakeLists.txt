# The corpus (programs.txt): each program built unchanged against our headers, with the
# Win32 layer's main(); "unicode" ones as a Visual Studio Unicode project builds them.
file(STRINGS programs.txt corpus_lines REGEX "^[a-z]")
foreach(line ${corpus_lines})
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(GET fields 0 name)
  list(GET fields 1 charset)
  add_executable(corpus_${name} ${name}.cpp)
  target_link_libraries(corpus_${name} PRIVATE d3d9emu_win32)
  target_compile_options(corpus_${name} PRIVATE -Wall)
  if(charset STREQUAL "unicode")
    target_compile_definitions(corpus_${name} PRIVATE UNICODE _UNICODE)
  endif()
endforeach()
# env_teapot's cube map (made by media/make_sky_cube.py, ours to ship), where the tests run
# the programs: beside the tutorials.
configure_file(media/sky_cube.dds ${PROJECT_BINARY_DIR}/samples/tutorials/sky_cube.dds COPYONLY)
