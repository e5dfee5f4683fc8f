foreach(sample lights vertices matrices textures)
  add_executable(${sample} ${sample}/main.cpp)
  target_link_libraries(${sample} PRIVATE d3d9emu)
  target_compile_options(${sample} PRIVATE -Wall -Wextra)
endforeach()
# The Textures samples' picture, beside the tutorials (they look in their working folder).
configure_file(tutorials/textures/banana.bmp ${CMAKE_CURRENT_BINARY_DIR}/tutorials/banana.bmp COPYONLY)
target_compile_definitions(textures PRIVATE D3D9EMU_SAMPLE_IMAGE="${CMAKE_CURRENT_BINARY_DIR}/tutorials/banana.bmp")
add_subdirectory(tutorials)
