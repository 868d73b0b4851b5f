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

# Host tools (host_sim/: MuJoCo, nlohmann-json, KDL, NLopt) and the hub
# (libsodium) are not available for every target: the cross presets turn
# them off. Bare-metal builds never have them.
if(CMAKE_CROSSCOMPILING)
  set(coop_native_default OFF)
else()
  set(coop_native_default ON)
endif()
option(COOP_BUILD_HOST_TOOLS "Build host_sim/ (simulation, JSON tools, benchmarks)" ${coop_native_default})
option(COOP_BUILD_HUB "Build the negotiation hub (needs libsodium for the target)" ${coop_native_default})
if(COOP_BARE_METAL)
  set(COOP_BUILD_HOST_TOOLS OFF CACHE BOOL "" FORCE)
  set(COOP_BUILD_HUB OFF CACHE BOOL "" FORCE)
endif()

include(cmake/CoopWarnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(COOP_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(kinematics)
add_subdirectory(firmware)
add_subdirectory(firmware/targets)
if(COOP_BUILD_HUB)
  add_subdirectory(hub)
endif()
if(COOP_BUILD_HOST_TOOLS)
  add_subdirectory(host_sim)
endif()

# cmake --install and the CMake package (find_package(coop)); cpack -G DEB.
include(cmake/CoopInstall.cmake)
if(NOT COOP_BARE_METAL)
  include(cmake/CoopPackaging.cmake)
endif()

if(COOP_BUILD_TESTS)
  # The preset's configure found only packages of the groups its command
  # installs (scripts/deps/presets.txt). COOP_PRESET comes from CMakePresets.json.
  set(COOP_PRESET "" CACHE STRING "The configure preset of this build (set by CMakePresets.json)")
  find_program(COOP_DPKG dpkg)
  if(COOP_PRESET AND COOP_DPKG)
    add_test(NAME deps.preset_groups
             COMMAND ${PROJECT_SOURCE_DIR}/tests/deps/check_preset_groups.sh ${COOP_PRESET}
                     ${CMAKE_BINARY_DIR}/CMakeCache.txt)
    set_tests_properties(deps.preset_groups PROPERTIES TIMEOUT 300)
  endif()
  # Install into a temporary prefix and build a project of a user's own on
  # it (find_package(coop)): run on the host, configure and build only for
  # the Cortex-M7 (tests/install/install_consume.sh).
  if(NOT CMAKE_CROSSCOMPILING AND NOT COOP_SANITIZE)
    add_test(NAME install.consume
             COMMAND ${PROJECT_SOURCE_DIR}/tests/install/install_consume.sh ${CMAKE_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(install.consume PROPERTIES TIMEOUT 300)
  elseif(COOP_BARE_METAL AND CMAKE_TOOLCHAIN_FILE MATCHES "cortex-m7")
    add_test(NAME install.consume
             COMMAND ${PROJECT_SOURCE_DIR}/tests/install/install_consume.sh ${CMAKE_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR} ${CMAKE_TOOLCHAIN_FILE})
    set_tests_properties(install.consume PROPERTIES TIMEOUT 600)
  endif()
  # The Debian packages of this build: contents, control fields, units, lintian.
  if(NOT COOP_BARE_METAL AND NOT COOP_SANITIZE)
    add_test(NAME package.deb
             COMMAND ${PROJECT_SOURCE_DIR}/tests/package/check_packages.sh ${CMAKE_BINARY_DIR}
                     ${CPACK_DEBIAN_PACKAGE_ARCHITECTURE})
    set_tests_properties(package.deb PROPERTIES TIMEOUT 600)
  endif()
  # No GoogleTest on bare metal: the test images of firmware/targets/cortex-m
  # register their own ctest tests there (run under qemu-system-arm).
  if(NOT COOP_BARE_METAL)
    add_subdirectory(tests)
  endif()
endif()
