# A user's own project on an installed coop (tests/install/install_consume.sh):
# find_package(coop) and one LocalOptim. On Linux it links the precompiled
# coop::planner and runs; on bare metal (no coop::planner there) it compiles
# the header-only planner (coop::firmware) into a static library, as a
# firmware project does.
cmake_minimum_required(VERSION 3.25)
project(coop_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(coop 0.1 REQUIRED)

if(TARGET coop::planner)
  add_executable(consumer main.cpp)
  target_link_libraries(consumer PRIVATE coop::planner)
else()
  add_library(consumer STATIC main.cpp)
  target_compile_definitions(consumer PRIVATE COOP_CONSUMER_NO_MAIN=1)
  target_link_libraries(consumer PRIVATE coop::firmware)
endif()
