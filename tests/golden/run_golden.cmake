# Renders a sample with fixed options (and ARGS) and compares the PNG with its golden image.
execute_process(COMMAND ${SAMPLE} ${ARGS} --frames 8 --ms-per-frame 40 --out ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${SAMPLE} failed: ${rc}")
endif()
execute_process(COMMAND ${COMPARE} ${OUT} ${GOLDEN} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OUT} differs from ${GOLDEN}")
endif()
