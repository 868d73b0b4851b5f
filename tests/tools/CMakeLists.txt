# The host tools, run as processes the way a user runs them.
if(NOT TARGET coop-plan)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
coop_add_test(test_coop_plan test_coop_plan.cpp LIBS nlohmann_json::nlohmann_json coop::planner)
target_compile_definitions(test_coop_plan PRIVATE
  COOP_PLAN_BIN="$<TARGET_FILE:coop-plan>"
  COOP_KIN_BIN="$<TARGET_FILE:coop-kin>"
  COOP_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/host_sim/scenarios")
add_dependencies(test_coop_plan coop-plan coop-kin)
