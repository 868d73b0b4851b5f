# The command-line convention (coop::cli) of every program this build makes,
# run as a user runs them (under the emulator in a cross build).
# Each entry: program and an option that takes a value (or, for a program
# without one, the name of its required positional; - for neither).
set(coop_cli_programs
  coop-hub --config
  coop-keygen FILE
  coop-robot --hub
  coop-plan -
  coop-kin --grasp
  coop-convergence --random
  coop-bench --calls
  coop-scip-sim --listen
  coop-laser-watch --sensor
  coop-team-status --label
  coop-hub-bench --rate
  coop-sim --routine)
set(coop_cli_args)
set(coop_cli_deps)
list(LENGTH coop_cli_programs n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET coop_cli_programs ${i} program)
  list(GET coop_cli_programs ${j} option)
  if(TARGET ${program})
    list(APPEND coop_cli_args ${program} $<TARGET_FILE:${program}> ${option})
    list(APPEND coop_cli_deps ${program})
  endif()
endforeach()
if(coop_cli_args)
  set(emulator)
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emu)
    set(emulator --emulator "${emu}")
  endif()
  add_test(NAME cli.convention
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_convention.sh ${emulator} ${coop_cli_args})
  set_tests_properties(cli.convention PROPERTIES TIMEOUT 300)
endif()

# coop-robot --model: its choices, its default and a bad value.
if(TARGET coop-robot)
  add_test(NAME cli.coop_robot_model
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/coop_robot_model.sh ${emulator}
                   $<TARGET_FILE:coop-robot>)
  set_tests_properties(cli.coop_robot_model PROPERTIES PASS_REGULAR_EXPRESSION "COOP ROBOT MODEL OK"
                       TIMEOUT 60)
endif()

coop_add_test(test_cli test_cli.cpp LIBS coop::cli)
