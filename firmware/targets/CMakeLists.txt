# Target support shared by the Linux and bare-metal builds: the paper's
# scenario, the host-computed reference values, and the images.
add_library(coop_targets_common INTERFACE)
add_library(coop::targets ALIAS coop_targets_common)
target_include_directories(coop_targets_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(coop_targets_common INTERFACE coop::firmware)

if(NOT CMAKE_CROSSCOMPILING)
  # Host tool that prints common/include/coop/targets/reference_values.hpp.
  add_executable(coop-reference-values reference/make_reference_values.cpp)
  target_link_libraries(coop-reference-values PRIVATE coop::targets coop::settings)
endif()

if(COOP_BARE_METAL AND COOP_BUILD_TESTS)
  add_subdirectory(cortex-m)
endif()
