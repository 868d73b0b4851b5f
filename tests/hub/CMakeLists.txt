coop_add_test(hub_core_test hub_core_test.cpp LIBS coop::hub)
coop_add_test(hub_config_test config_test.cpp LIBS coop::hub)

# What follows runs real processes (coop-hub, coop-robot, coop-scip-sim) at
# real-time rates, or the laser pipeline end to end: native only. Under
# qemu-user a spawned target executable does not start without binfmt_misc,
# the emulated planner misses the 100 Hz cycle, and the laser test takes
# minutes. A cross build runs the hub's core and configuration tests above.
if(CMAKE_CROSSCOMPILING)
  return()
endif()

# Real processes on loopback: needs coop-hub and coop-robot built first.
coop_add_test(hub_loopback_test loopback_test.cpp LIBS coop::hub coop_hub_tools)
target_compile_definitions(hub_loopback_test PRIVATE COOP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(hub_loopback_test coop-hub coop-robot)

# The benchmark program runs in ctest too (briefly; its figures are not asserted,
# only that rounds complete and every robot applies the same agreement).
add_test(NAME coop_hub_bench_smoke
         COMMAND coop-hub-bench --robots 2 --robots 8 --rate 500 --seconds 0.5)

# The laser in the hub: emulator -> LaserFeed -> HubCore in one process.
coop_add_test(hub_laser_test laser_hub_test.cpp LIBS coop::hub)

# The laser end to end with real processes: coop-scip-sim -> coop-hub -> coop-robot.
coop_add_test(hub_laser_loopback_test laser_loopback_test.cpp LIBS coop::hub coop_hub_tools)
target_compile_definitions(hub_laser_loopback_test PRIVATE COOP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(hub_laser_loopback_test coop-hub coop-robot coop-scip-sim)

# The README's first command, shortened to 8 s (plus a run stopped early).
# Under the sanitizers planning is slower than the cycle: the hold planner there.
if(COOP_SANITIZE)
  set(_demo_planner hold)
else()
  set(_demo_planner coop)
endif()
add_test(NAME demo_smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/demo_smoke.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${_demo_planner})
set_tests_properties(demo_smoke PROPERTIES TIMEOUT 90)
