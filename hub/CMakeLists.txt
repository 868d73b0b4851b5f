# The negotiation hub (Linux, Pi-class boards).
add_library(coop_hub STATIC
  src/config.cpp
  src/hub_core.cpp
  src/reply_limiter.cpp
  src/laser_feed.cpp
  src/status.cpp
  src/udp_hub.cpp)
add_library(coop::hub ALIAS coop_hub)
target_include_directories(coop_hub PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The laser (hub/laser, added below) feeds the agreements' obstacles.
target_link_libraries(coop_hub PUBLIC coop::firmware coop::linux coop::laser PRIVATE coop::settings)

add_executable(coop-hub src/coop_hub_main.cpp)
target_link_libraries(coop-hub PRIVATE coop::hub coop::cli coop::settings)

add_executable(coop-keygen src/coop_keygen_main.cpp)
target_link_libraries(coop-keygen PRIVATE coop::linux coop::cli coop::settings)

add_subdirectory(laser)

# Tools: the round latency / CPU benchmark (spawns coop-hub).
add_library(coop_hub_tools INTERFACE)
target_include_directories(coop_hub_tools INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/tools)
add_executable(coop-hub-bench tools/coop_hub_bench.cpp)
target_link_libraries(coop-hub-bench PRIVATE coop::cli coop::hub coop_hub_tools coop::settings)
add_dependencies(coop-hub-bench coop-hub)

# The demo's once-a-second print-out (reads the hub's and the robots' status files).
find_package(nlohmann_json 3 REQUIRED)
add_executable(coop-team-status tools/coop_team_status.cpp)
target_link_libraries(coop-team-status PRIVATE coop::cli nlohmann_json::nlohmann_json coop::settings)
