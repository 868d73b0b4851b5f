coop_add_test(robot_node_test robot_node_test.cpp LIBS coop::hub coop::linux)
coop_add_test(planner_node_test planner_node_test.cpp LIBS coop::hub coop::linux)
