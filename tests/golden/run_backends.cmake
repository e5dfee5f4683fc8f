# Renders one program on the CPU and the Vulkan backend and compares the two pictures:
# at most MAX_DIFFERENCE/255 per channel anywhere. PROGRAM is a sample (SAMPLE=1: it takes
# --out) or a tutorial (captured through D3D9EMU_CAPTURE).
set(ENV{D3D9EMU_HEADLESS} 1)
set(ENV{D3D9EMU_FRAMES} 8)
set(ENV{D3D9EMU_FIXED_TIMESTEP_MS} 40)
foreach(backend cpu vulkan)
  set(ENV{D3D9EMU_BACKEND} ${backend})
  file(REMOVE_RECURSE ${OUT}/${backend})
  file(MAKE_DIRECTORY ${OUT}/${backend})
  if(SAMPLE)
    execute_process(COMMAND ${PROGRAM} --frames 8 --ms-per-frame 40 --out ${OUT}/${backend}/frame_00007.png
                    RESULT_VARIABLE rc TIMEOUT 120)
  else()
    set(ENV{D3D9EMU_CAPTURE} ${OUT}/${backend})
    execute_process(COMMAND ${PROGRAM} RESULT_VARIABLE rc TIMEOUT 120)
  endif()
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} on the ${backend} backend exited with ${rc}")
  endif()
endforeach()
execute_process(COMMAND ${COMPARE} ${OUT}/vulkan/frame_00007.png ${OUT}/cpu/frame_00007.png
                --max-difference ${MAX_DIFFERENCE} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the Vulkan backend's picture differs from the CPU backend's by more than ${MAX_DIFFERENCE}/255")
endif()
