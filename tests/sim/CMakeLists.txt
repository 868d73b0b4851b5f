# The MuJoCo simulator (host_sim/sim): model, controllers, internal load,
# the experiment in lockstep, coop-sim's command line and its live mode.
coop_add_test(test_sim_model test_sim_model.cpp LIBS coop_sim)
coop_add_test(test_sim_control test_sim_control.cpp LIBS coop_sim)
coop_add_test(test_sim_routine test_sim_routine.cpp LIBS coop_sim)
coop_add_test(test_sim_experiment test_sim_experiment.cpp LIBS coop_sim)
target_compile_definitions(test_sim_experiment PRIVATE
  COOP_SIM_TEST_ROUTINE="${PROJECT_SOURCE_DIR}/host_sim/sim/routines/short.json")
# The mixed teams on the paper routine: Release builds (not under the
# sanitizers, where the four runs take several minutes).
if(NOT COOP_SANITIZE)
  coop_add_test(test_sim_paper_routine test_sim_paper_routine.cpp LIBS coop_sim
                PROPERTIES COST 1000)
  target_compile_definitions(test_sim_paper_routine PRIVATE
    COOP_SIM_PAPER_ROUTINE="${PROJECT_SOURCE_DIR}/host_sim/sim/routines/paper.json")
endif()

add_test(NAME sim.command_line_rejects_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:coop-sim>
                 ${PROJECT_SOURCE_DIR}/host_sim/sim/routines/short.json)
add_test(NAME sim.live_hub_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_restart.sh $<TARGET_FILE:coop-sim>
                 ${PROJECT_SOURCE_DIR}/host_sim/sim/routines/live_test.json)
set_tests_properties(sim.live_hub_restart PROPERTIES TIMEOUT 300 RUN_SERIAL ON)
