# coop-sim: the paper's experiment in physics (MuJoCo 2.2 from Debian).
find_package(mujoco REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(coop_sim STATIC
  arm_model.cpp
  team_model.cpp
  world.cpp
  internal_load.cpp
  routine.cpp
  virtual_hokuyo.cpp
  live_hub.cpp
  run_meter.cpp
  run_csv.cpp
  experiment.cpp
  summary.cpp)
target_include_directories(coop_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coop_sim
  PUBLIC coop::hub coop::laser coop::planner mujoco::mujoco
  PRIVATE coop_hub_tools coop::cli nlohmann_json::nlohmann_json coop::settings)
# The plots need Debian's python3 (python3-matplotlib installs there), not
# whichever python3 comes first on the PATH.
find_program(COOP_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT COOP_SYSTEM_PYTHON3)
  set(COOP_SYSTEM_PYTHON3 python3)
endif()
# The run folder's plots and the default routines ship beside the sources.
target_compile_definitions(coop_sim PUBLIC
  COOP_SIM_PYTHON="${COOP_SYSTEM_PYTHON3}"
  COOP_SIM_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  COOP_VERSION_STRING="${PROJECT_VERSION}")

add_executable(coop-sim coop_sim_main.cpp)
target_link_libraries(coop-sim PRIVATE coop_sim coop::cli coop::settings)
add_dependencies(coop-sim coop-hub)
