cmake_minimum_required(VERSION 3.25)
project(coop VERSION 0.1.0 LANGUAGES CXX)

# Every executable lands in <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(COOP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(COOP_WERROR "Treat warnings as errors" OFF)
option(COOP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# A bare-metal target builds only the heap-free core and its images.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(COOP_BARE_METAL ON)
else()
  set(COOP_BARE_METAL OFF)
endif()

include(cmake/CoopWarnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(kinematics)
add_subdirectory(firmware)
if(NOT COOP_BARE_METAL)
  add_subdirectory(hub)
  add_subdirectory(host_sim)
endif()

if(COOP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
