# The node tests run against the real HubCore (a real peer), so they need the hub.
if(NOT TARGET coop::hub)
  return()
endif()
coop_add_test(robot_node_test robot_node_test.cpp LIBS coop::hub coop::linux)
coop_add_test(planner_node_test planner_node_test.cpp LIBS coop::hub coop::linux)
