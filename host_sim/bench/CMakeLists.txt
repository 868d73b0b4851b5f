# coop-bench: coop's planner against KDL + dynamic Eigen, NLopt, Ceres and Ipopt (issues 7, 18),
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
find_package(Ceres REQUIRED)
# PITFALLS: Ipopt 3.11 has no CMake config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(coop_bench_scenarios STATIC scenarios.cpp)
target_include_directories(coop_bench_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coop_bench_scenarios PUBLIC coop::planner coop::settings)

# Ceres' and Ipopt's headers are included by ceres_peer.cpp and ipopt_peer.cpp only.
add_library(coop_bench_peers STATIC kdl_planner.cpp potential.cpp group_problem.cpp nlopt_peer.cpp
                                    ceres_peer.cpp ipopt_peer.cpp peer_comparison.cpp)
target_include_directories(coop_bench_peers PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(coop_bench_peers SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(coop_bench_peers PUBLIC coop_bench_scenarios ${orocos_kdl_LIBRARIES}
                                              NLopt::nlopt_cxx coop::settings)
target_link_libraries(coop_bench_peers PRIVATE Ceres::ceres PkgConfig::IPOPT benchmark::benchmark
                                               nlohmann_json::nlohmann_json)

add_executable(coop-bench coop_bench.cpp)
target_link_libraries(coop-bench PRIVATE coop::cli coop_bench_peers benchmark::benchmark
                                         nlohmann_json::nlohmann_json coop::settings)

add_executable(coop-icount coop_icount.cpp)
target_link_libraries(coop-icount PRIVATE coop_bench_scenarios coop::settings)
