# Target support shared by the Linux and bare-metal builds: the paper's
# scenario, the host-computed reference values, and the images.
add_library(coop_targets_common INTERFACE)
add_library(coop::targets ALIAS coop_targets_common)
target_include_directories(coop_targets_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(coop_targets_common INTERFACE coop::firmware)
if(NOT COOP_BARE_METAL)
  target_link_libraries(coop_targets_common INTERFACE coop::planner)
endif()
# The coordinated-cycle parts need the planner (firmware/include/coop/planner.hpp).
if(EXISTS ${PROJECT_SOURCE_DIR}/firmware/include/coop/planner.hpp)
  set(COOP_HAVE_PLANNER ON)
  target_compile_definitions(coop_targets_common INTERFACE COOP_HAVE_PLANNER=1)
else()
  set(COOP_HAVE_PLANNER OFF)
  message(STATUS "coop: no planner yet, target images check the kinematics only")
endif()

# One coordinated cycle per scenario: callgrind's count on the host, and the
# phase counts under qemu-user on the Linux targets.
# Both tools only compute numbers (valgrind and qemu count their
# instructions), so the sanitizer build leaves them out.
if(COOP_HAVE_PLANNER AND NOT COOP_BARE_METAL AND NOT COOP_SANITIZE)
  add_executable(coop-cycle-probe reference/cycle_probe.cpp)
  target_link_libraries(coop-cycle-probe PRIVATE coop::targets coop::settings)
  if(CMAKE_CROSSCOMPILING AND COOP_BUILD_TESTS)
    add_test(NAME embedded.target_cycle_constant_time
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cortex-m/count_instructions.sh 1
                     paper_stick,no_obstacle,obstacle_at_every_poi,near_singularity,near_joint_limits
                     ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:coop-cycle-probe> --segments all)
    set_tests_properties(embedded.target_cycle_constant_time PROPERTIES
                         PASS_REGULAR_EXPRESSION "CONSTANT TIME OK" TIMEOUT 900)
  endif()
endif()

if(NOT CMAKE_CROSSCOMPILING AND NOT COOP_SANITIZE)
  # Host tool that prints common/include/coop/targets/reference_values.hpp.
  add_executable(coop-reference-values reference/make_reference_values.cpp)
  target_link_libraries(coop-reference-values PRIVATE coop::targets coop::settings)

  # Constant time on the host: callgrind counts of one cycle per scenario
  # differ by less than 1 %. Not under the sanitizers (valgrind cannot run
  # ASan binaries).
  find_program(COOP_VALGRIND valgrind)
  if(COOP_HAVE_PLANNER AND COOP_BUILD_TESTS AND COOP_VALGRIND AND NOT COOP_SANITIZE)
    # The default preset for the Panda, then the iiwa 14 (its double planner
    # is precompiled in coop::planner; the reference values stay the
    # Panda's), then the paper preset (500 + 500 Euler steps).
    foreach(variant "" "_iiwa14;--model;iiwa14" "_paper;--preset;paper")
      list(POP_FRONT variant suffix)
      add_test(NAME embedded.host_cycle_constant_time${suffix}
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reference/callgrind_cycle.sh 1 ${COOP_VALGRIND}
                       $<TARGET_FILE:coop-cycle-probe> ${variant} paper_stick no_obstacle
                       obstacle_at_every_poi near_singularity near_joint_limits)
      set_tests_properties(embedded.host_cycle_constant_time${suffix} PROPERTIES
                           PASS_REGULAR_EXPRESSION "CONSTANT TIME OK" TIMEOUT 300)
    endforeach()
  endif()
endif()

if(COOP_BARE_METAL AND COOP_BUILD_TESTS)
  add_subdirectory(cortex-m)
endif()
