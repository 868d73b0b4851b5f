# GoogleTest suites, one folder per component, one file per unit.
if(CMAKE_CROSSCOMPILING)
  # Debian ships GoogleTest sources; build them for the target.
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  add_library(GTest::gtest ALIAS gtest)
  add_library(GTest::gtest_main ALIAS gtest_main)
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_library(coop_test_support STATIC support/allocation_counter.cpp)
target_include_directories(coop_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coop_test_support PUBLIC coop::settings)

# coop_add_test(NAME SOURCES... [LIBS ...]): a GoogleTest executable registered with ctest.
function(coop_add_test name)
  cmake_parse_arguments(arg "" "" "LIBS" ${ARGN})
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} coop_test_support GTest::gtest_main coop::settings)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endfunction()

foreach(component kinematics planner wire node hub laser embedded bench tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
