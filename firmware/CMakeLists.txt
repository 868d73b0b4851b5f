# Heap-free, exception-free controller core (namespace coop). Depends on kinematics only.
add_library(coop_firmware INTERFACE)
add_library(coop::firmware ALIAS coop_firmware)
target_include_directories(coop_firmware INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coop_firmware INTERFACE coop::kinematics)

# Linux ports (libsodium, POSIX UDP) and coop-robot.
if(NOT COOP_BARE_METAL AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(targets/linux)
endif()
