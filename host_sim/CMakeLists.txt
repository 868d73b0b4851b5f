# Host-only tools: demos, the coop-plan JSON tool, benchmarks.
add_subdirectory(tools)
# The benchmarks and their peers (KDL, NLopt) only run in optimised builds:
# the sanitizer build leaves them out (tests/bench skips itself there too).
if(NOT COOP_SANITIZE)
  add_subdirectory(bench)
endif()
# The MuJoCo simulator (needs the hub's code: HubCore, LaserFeed, the SCIP emulator).
if(COOP_BUILD_HUB AND NOT COOP_SANITIZE)
  add_subdirectory(sim)
endif()
