# coop::cli: the command-line convention of every coop program (cli.hpp):
# CLI11, --help, --version with the git commit, exit 2 with one line on misuse.
# Linux side only (hub/, firmware/targets/linux, host_sim/).
find_package(CLI11 2 REQUIRED CONFIG)

# The version and commit, regenerated at every build (written only when they change).
set(coop_version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(coop_cli_version
  BYPRODUCTS ${coop_version_cpp}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in -DOUTPUT=${coop_version_cpp}
          -DCOOP_VERSION=${PROJECT_VERSION} -DCOOP_GIT_COMMIT=${COOP_GIT_COMMIT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  COMMENT "coop version ${PROJECT_VERSION}, git commit"
  VERBATIM)

add_library(coop_cli STATIC src/cli.cpp ${coop_version_cpp})
add_library(coop::cli ALIAS coop_cli)
add_dependencies(coop_cli coop_cli_version)
target_include_directories(coop_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coop_cli PUBLIC CLI11::CLI11 PRIVATE coop::settings)
