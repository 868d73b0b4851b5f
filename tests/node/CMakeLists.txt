coop_add_test(robot_node_test robot_node_test.cpp LIBS coop::hub coop::linux)
if(EXISTS ${PROJECT_SOURCE_DIR}/firmware/include/coop/planner.hpp)
  coop_add_test(planner_node_test planner_node_test.cpp LIBS coop::hub coop::linux)
endif()
