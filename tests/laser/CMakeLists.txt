if(NOT TARGET coop_laser)
  return()
endif()
coop_add_test(test_scip_decoder test_scip_decoder.cpp LIBS coop::laser)
coop_add_test(test_obstacle_extractor test_obstacle_extractor.cpp LIBS coop::laser)
# The rest runs at the scanner's rate over loopback, or runs host programs:
# native only (see tests/hub/CMakeLists.txt).
if(CMAKE_CROSSCOMPILING)
  return()
endif()
coop_add_test(test_laser_loopback test_laser_loopback.cpp LIBS coop::laser)
coop_add_test(test_option_values test_option_values.cpp LIBS coop_laser_tool_options)

# The decoder's fuzz target: every committed corpus input once, then ~20 s of
# fuzzing (COOP_TIMED_FUZZING, tests/CMakeLists.txt).
if(TARGET coop-scip-fuzz)
  set(_corpus ${PROJECT_SOURCE_DIR}/hub/laser/fuzz/corpus)
  file(GLOB _inputs CONFIGURE_DEPENDS ${_corpus}/*)
  add_test(NAME laser_fuzz_corpus COMMAND ${COOP_SCIP_FUZZER} ${_inputs})
  set_tests_properties(laser_fuzz_corpus PROPERTIES LABELS fuzz TIMEOUT 120)
  if(COOP_TIMED_FUZZING)
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
    file(MAKE_DIRECTORY ${_work})
    add_test(NAME laser_fuzz_20s
             COMMAND ${COOP_SCIP_FUZZER} -max_total_time=20 -max_len=16384 -timeout=10
                     -print_final_stats=1 ${_work} ${_corpus})
    set_tests_properties(laser_fuzz_20s PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endif()

# The emulator and the watch tool as a user runs them.
add_test(NAME laser_sim_watch_smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim_watch_smoke.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_SOURCE_DIR}/stick_scene.json)
set_tests_properties(laser_sim_watch_smoke PROPERTIES TIMEOUT 60)
# Bad option values: a clear message naming the option and exit status 2.
add_test(NAME laser_tools_reject_bad_values
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_values.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(laser_tools_reject_bad_values PROPERTIES TIMEOUT 60)
