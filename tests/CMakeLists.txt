# GoogleTest suites, one folder per component, one file per unit.
if(CMAKE_CROSSCOMPILING)
  # Debian ships GoogleTest sources; build them for the target.
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  # Debian's GoogleTest (1.12+) defines the GTest:: aliases itself.
  if(NOT TARGET GTest::gtest)
    add_library(GTest::gtest ALIAS gtest)
    add_library(GTest::gtest_main ALIAS gtest_main)
  endif()
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_library(coop_test_support STATIC support/allocation_counter.cpp support/reference_linalg.cpp)
target_include_directories(coop_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coop_test_support PUBLIC coop::kinematics coop::settings)

# The no-heap proofs with Eigen's runtime guard (kinematics, planner) build
# the guarded code with every Eigen assert live, with clang because GCC takes
# minutes over it (cmake/CoopClangCompile.cmake). They run in the host Release
# build only: the code and the proof do not depend on the target or on the
# sanitizers, and the bare-metal images prove the same at link time
# (firmware/targets/cortex-m).
if(NOT COOP_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  set(COOP_NO_HEAP_PROOFS ON)
  include(${PROJECT_SOURCE_DIR}/cmake/CoopClangCompile.cmake)
else()
  set(COOP_NO_HEAP_PROOFS OFF)
endif()

# The fuzzers (tests/wire/fuzz, tests/laser) are the same clang builds in
# every preset, so their timed runs happen once, in the sanitizer build
# (host-debug); the other presets replay the committed corpora only.
set(COOP_TIMED_FUZZING ${COOP_SANITIZE})

# coop_add_test(NAME SOURCES... [LIBS ...] [PROPERTIES ...]): a GoogleTest
# executable registered with ctest; PROPERTIES are set on each of its tests
# (COST: a long test starts first instead of lengthening the run's tail).
function(coop_add_test name)
  cmake_parse_arguments(arg "" "" "LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} coop_test_support GTest::gtest_main coop::settings)
  if(arg_PROPERTIES)
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                         PROPERTIES ${arg_PROPERTIES})
  else()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Components that need the hub (libsodium) or the host tools (KDL, NLopt,
# nlohmann-json, Google Benchmark, MuJoCo) are left out of cross builds that
# turn those off. A test inside an always-built folder that needs a host-only
# library guards itself with if(NOT CMAKE_CROSSCOMPILING).
set(coop_test_components kinematics planner wire node embedded cli)
if(COOP_BUILD_HUB)
  list(APPEND coop_test_components hub laser)
endif()
if(COOP_BUILD_HOST_TOOLS)
  list(APPEND coop_test_components bench tools)
endif()
if(COOP_BUILD_HOST_TOOLS AND COOP_BUILD_HUB AND NOT COOP_SANITIZE)
  list(APPEND coop_test_components sim)
endif()
foreach(component ${coop_test_components})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
