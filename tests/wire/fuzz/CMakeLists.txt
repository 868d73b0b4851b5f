# libFuzzer target for the decoders, built with clang when it is installed
# (the project compiler may be gcc: the fuzzer is compiled by a custom command).
# ctest runs it over the committed corpus and then for a bounded time.
find_program(COOP_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(NOT COOP_CLANGXX OR CMAKE_CROSSCOMPILING)
  message(STATUS "coop: clang++ not found (or cross build): wire fuzzer not built")
  return()
endif()
# libFuzzer's runtime ships in the clang runtime package; check it links.
execute_process(
  COMMAND ${COOP_CLANGXX} -fsanitize=fuzzer -x c++ -o /dev/null -
  INPUT_FILE ${CMAKE_CURRENT_SOURCE_DIR}/probe.cpp
  RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
if(NOT probe_result EQUAL 0)
  message(STATUS "coop: clang cannot link -fsanitize=fuzzer (install libclang-rt-dev): fuzzer not built")
  return()
endif()

set(fuzzer ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/wire_decoder_fuzzer)
set(srcs ${CMAKE_CURRENT_SOURCE_DIR}/decoder_fuzzer.cpp
         ${PROJECT_SOURCE_DIR}/firmware/targets/linux/src/sodium_authenticator.cpp)
file(GLOB wire_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/firmware/include/coop/wire/*.hpp
     ${PROJECT_SOURCE_DIR}/firmware/targets/linux/include/coop/linux/*.hpp)
set(eigen_inc $<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>)
add_custom_command(
  OUTPUT ${fuzzer}
  COMMAND ${COOP_CLANGXX} -std=c++17 -O1 -g -fno-omit-frame-pointer
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
          -I${PROJECT_SOURCE_DIR}/firmware/include
          -I${PROJECT_SOURCE_DIR}/kinematics/include
          -I${PROJECT_SOURCE_DIR}/firmware/targets/linux/include
          "-I$<JOIN:${eigen_inc},;-I>"
          ${SODIUM_CFLAGS} ${srcs} ${SODIUM_LDFLAGS} -o ${fuzzer}
  DEPENDS ${srcs} ${wire_headers}
  COMMAND_EXPAND_LISTS
  COMMENT "Building the wire decoder fuzzer with clang (libFuzzer)"
  VERBATIM)
add_custom_target(wire_decoder_fuzzer ALL DEPENDS ${fuzzer})

# Every committed input, then 30 s of mutation from them (into a scratch
# corpus; COOP_TIMED_FUZZING, tests/CMakeLists.txt).
add_test(NAME wire_decoder_fuzz_corpus
         COMMAND ${fuzzer} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
if(NOT COOP_TIMED_FUZZING)
  return()
endif()
# New inputs go to a scratch folder in the build tree, never into the committed corpus.
add_test(NAME wire_decoder_fuzz_30s
         COMMAND sh -c "rm -rf fuzz_scratch && mkdir -p fuzz_scratch fuzz_artifacts && exec \"$0\" -max_total_time=30 -max_len=400 -rss_limit_mb=1024 -print_final_stats=1 -seed=1 -artifact_prefix=fuzz_artifacts/ fuzz_scratch \"$1\""
                 ${fuzzer} ${CMAKE_CURRENT_SOURCE_DIR}/corpus
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(wire_decoder_fuzz_30s PROPERTIES TIMEOUT 120)
