# Linux ports of the firmware: libsodium authenticator, key file, POSIX UDP
# transport and clock (coop::linux), and the coop-robot program.
# The command-line convention of every Linux program (coop::cli, CLI11):
# coop-robot here, the hub's and host_sim's programs too.
set(COOP_GIT_COMMIT "" CACHE STRING "The commit --version reports (default: git rev-parse HEAD)")
add_subdirectory(cli)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

add_library(coop_linux STATIC
  src/sodium_authenticator.cpp
  src/key_file.cpp
  src/udp_transport.cpp)
add_library(coop::linux ALIAS coop_linux)
target_include_directories(coop_linux PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coop_linux PUBLIC coop::planner PkgConfig::SODIUM PRIVATE coop::settings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/coop_robot.cpp)
  add_executable(coop-robot coop_robot.cpp)
  target_link_libraries(coop-robot PRIVATE coop::linux coop::cli coop::settings)
endif()
