add_executable(coop-kin coop_kin.cpp)
target_link_libraries(coop-kin PRIVATE coop::cli coop::kinematics coop::settings)

find_package(nlohmann_json 3 REQUIRED)
add_library(coop_scenario_json STATIC scenario_json.cpp json_path_parser.cpp)
target_include_directories(coop_scenario_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coop_scenario_json PUBLIC coop::planner nlohmann_json::nlohmann_json
                      PRIVATE coop::cli coop::settings)


add_executable(coop-plan coop_plan.cpp)
target_link_libraries(coop-plan PRIVATE coop::cli coop_scenario_json coop::settings)
# The random two-Panda scenarios coop-convergence and the Newton accuracy test share.
add_library(coop_team_scenarios INTERFACE)
target_include_directories(coop_team_scenarios INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coop_team_scenarios INTERFACE coop::planner)

# Convergence figures of the planner (CONVERGENCE.md): paper vs smooth law, fast vs Euler.
add_executable(coop-convergence coop_convergence.cpp)
target_link_libraries(coop-convergence PRIVATE coop::cli coop::planner coop::settings
                                               coop_team_scenarios)
# The bench's parameter sets (header only): the early exit at the peers' accuracy.
target_include_directories(coop-convergence PRIVATE ${PROJECT_SOURCE_DIR}/host_sim/bench)
