# coop_laser: Hokuyo SCIP 2.0 decoder, TCP/serial client, sensor emulator and
# scan -> obstacle extraction for the hub (Linux; heap allowed).
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The decoder alone (standard library only): the fuzz target builds it too.
set(COOP_SCIP_DECODER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/scip_encoding.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/scip_decoder.cpp
  CACHE INTERNAL "SCIP decoder sources")

add_library(coop_laser STATIC
  ${COOP_SCIP_DECODER_SOURCES}
  src/scan.cpp
  src/scene.cpp
  src/transport.cpp
  src/laser_client.cpp
  src/scip_simulator.cpp
  src/obstacle_extractor.cpp)
add_library(coop::laser ALIAS coop_laser)
target_include_directories(coop_laser PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coop_laser
  PUBLIC coop::firmware Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json coop::cli coop::settings)

# The tools' strict parsing of option values (exit status 2 on a bad one).
add_library(coop_laser_tool_options STATIC tools/option_values.cpp)
target_include_directories(coop_laser_tool_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(coop_laser_tool_options PUBLIC coop::laser PRIVATE coop::settings)

add_executable(coop-scip-sim tools/coop_scip_sim.cpp)
target_link_libraries(coop-scip-sim PRIVATE coop::cli coop_laser_tool_options nlohmann_json::nlohmann_json
                                            coop::settings)
add_executable(coop-laser-watch tools/coop_laser_watch.cpp)
target_link_libraries(coop-laser-watch PRIVATE coop::cli coop_laser_tool_options coop::settings)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(coop-laser-bench bench/laser_bench.cpp)
  target_link_libraries(coop-laser-bench PRIVATE coop::laser benchmark::benchmark coop::settings)
endif()

# libFuzzer target for the decoder, built with clang++ beside the main build
# (whatever the main compiler is), when clang++ is available.
find_program(COOP_CLANGXX NAMES clang++ clang++-14)
set(_fuzz_default OFF)
# The fuzz target is a host program (host clang++): not part of a cross build.
if(COOP_CLANGXX AND NOT CMAKE_CROSSCOMPILING)
  # clang++ without its sanitizer runtimes (libclang-rt-*-dev) cannot link a fuzzer.
  set(_probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
  file(WRITE ${_probe}
       "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${COOP_CLANGXX} -fsanitize=fuzzer,address,undefined ${_probe}
                          -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                  RESULT_VARIABLE _probe_rc OUTPUT_QUIET ERROR_QUIET)
  if(_probe_rc EQUAL 0)
    set(_fuzz_default ON)
  else()
    message(STATUS "clang++ cannot link -fsanitize=fuzzer: the SCIP fuzz target is off")
  endif()
endif()
option(COOP_LASER_FUZZ "Build the SCIP decoder libFuzzer target (needs clang++)" ${_fuzz_default})
if(COOP_LASER_FUZZ)
  if(NOT COOP_CLANGXX)
    message(FATAL_ERROR "COOP_LASER_FUZZ needs clang++")
  endif()
  set(COOP_SCIP_FUZZER ${CMAKE_BINARY_DIR}/bin/coop-scip-fuzz CACHE INTERNAL "")
  set(_fuzz_src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scip_decoder_fuzz.cpp)
  add_custom_command(
    OUTPUT ${COOP_SCIP_FUZZER}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bin
    COMMAND ${COOP_CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=all -I${CMAKE_CURRENT_SOURCE_DIR}/include
            ${_fuzz_src} ${COOP_SCIP_DECODER_SOURCES} -o ${COOP_SCIP_FUZZER}
    DEPENDS ${_fuzz_src} ${COOP_SCIP_DECODER_SOURCES}
            ${CMAKE_CURRENT_SOURCE_DIR}/include/coop/laser/scip_decoder.hpp
            ${CMAKE_CURRENT_SOURCE_DIR}/include/coop/laser/scip_encoding.hpp
    COMMENT "Building the SCIP decoder fuzz target with clang++"
    VERBATIM)
  add_custom_target(coop-scip-fuzz ALL DEPENDS ${COOP_SCIP_FUZZER})
endif()
