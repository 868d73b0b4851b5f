# coop-bench: coop's planner against KDL + dynamic Eigen and NLopt (issue 7),
# and coop-icount for the constant-instruction-count check (issue 3). Host only.
# Built without -march=native: valgrind 3.19 cannot decode AVX-512.
if(CMAKE_CROSSCOMPILING)
  return()
endif()
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
# PITFALLS: the C++ wrapper library has its own config folder.
find_package(NLopt REQUIRED CONFIG PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx
             NO_DEFAULT_PATH)
find_package(nlohmann_json 3 REQUIRED)

add_library(coop_bench_scenarios STATIC scenarios.cpp)
target_include_directories(coop_bench_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coop_bench_scenarios PUBLIC coop::planner coop::settings)

add_library(coop_bench_peers STATIC kdl_planner.cpp potential.cpp nlopt_peer.cpp)
target_include_directories(coop_bench_peers PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(coop_bench_peers SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(coop_bench_peers PUBLIC coop_bench_scenarios ${orocos_kdl_LIBRARIES}
                                              NLopt::nlopt_cxx coop::settings)

add_executable(coop-bench coop_bench.cpp)
target_link_libraries(coop-bench PRIVATE coop::cli coop_bench_peers benchmark::benchmark
                                         nlohmann_json::nlohmann_json coop::settings)

add_executable(coop-icount coop_icount.cpp)
target_link_libraries(coop-icount PRIVATE coop_bench_scenarios coop::settings)
