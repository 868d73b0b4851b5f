# Heap-free, exception-free controller core (namespace coop). Depends on kinematics only.
add_library(coop_firmware INTERFACE)
add_library(coop::firmware ALIAS coop_firmware)
target_include_directories(coop_firmware INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coop_firmware INTERFACE coop::kinematics)

# The planner compiled once (coop/planner/instances.hpp): what host tools, the
# Linux node and most tests link. Bare-metal images compile it with their own flags.
if(NOT COOP_BARE_METAL)
  # One file per entry point, scalar and model: each compiles in under 30 s.
  add_library(
    coop_planner STATIC
    src/local_optim_double.cpp src/group_optim_double.cpp src/local_optim_float.cpp
    src/group_optim_float.cpp src/local_optim_iiwa14_double.cpp
    src/group_optim_iiwa14_double.cpp src/pose_mean.cpp)
  add_library(coop::planner ALIAS coop_planner)
  target_link_libraries(coop_planner PUBLIC coop::firmware PRIVATE coop::settings)
  target_compile_definitions(coop_planner PUBLIC COOP_PLANNER_PRECOMPILED=1)
endif()

# Linux ports (libsodium, POSIX UDP) and coop-robot.
if(NOT COOP_BARE_METAL AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(targets/linux)
endif()
