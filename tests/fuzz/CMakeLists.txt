# The API fuzz target. fuzz_replay (any compiler) runs the committed corpus and the
# inputs of every crash found so far; with D3D9EMU_FUZZ (clang, the asan preset) fuzz_api
# is the libFuzzer binary, and ctest fuzzes for D3D9EMU_FUZZ_SECONDS from the corpus.
add_executable(fuzz_replay fuzz_api.cpp replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE d3d9emu)
add_test(NAME fuzz_corpus_replay
  COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
# The .x reader's target, the same way: its seeds and the inputs of crashes found (xfile_corpus).
add_executable(fuzz_xfile_replay fuzz_xfile.cpp replay_main.cpp)
target_link_libraries(fuzz_xfile_replay PRIVATE d3d9emu)
add_test(NAME fuzz_xfile_corpus_replay
  COMMAND fuzz_xfile_replay ${CMAKE_CURRENT_SOURCE_DIR}/xfile_corpus)

if(D3D9EMU_FUZZ)
  set(D3D9EMU_FUZZ_SECONDS 60 CACHE STRING "How long ctest's fuzz run lasts")
  add_executable(fuzz_api fuzz_api.cpp)
  target_compile_options(fuzz_api PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_api PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_api PRIVATE d3d9emu)
  # New inputs go to a folder of the build; the committed corpus is only read.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work)
  add_test(NAME fuzz_api_bounded
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_api> ${work}
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${D3D9EMU_FUZZ_SECONDS})
  set_tests_properties(fuzz_api_bounded PROPERTIES TIMEOUT 900)
  add_executable(fuzz_xfile fuzz_xfile.cpp)
  target_compile_options(fuzz_xfile PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_xfile PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_xfile PRIVATE d3d9emu)
  add_test(NAME fuzz_xfile_bounded
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_xfile> ${CMAKE_CURRENT_BINARY_DIR}/fuzz_xfile_work
            ${CMAKE_CURRENT_SOURCE_DIR}/xfile_corpus 30)
  set_tests_properties(fuzz_xfile_bounded PROPERTIES TIMEOUT 900)
endif()
