coop_add_test(hub_core_test hub_core_test.cpp LIBS coop::hub)
coop_add_test(hub_config_test config_test.cpp LIBS coop::hub)

# Real processes on loopback: needs coop-hub and coop-robot built first.
coop_add_test(hub_loopback_test loopback_test.cpp LIBS coop::hub coop_hub_tools)
target_compile_definitions(hub_loopback_test PRIVATE COOP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(hub_loopback_test coop-hub coop-robot)
