coop_add_test(test_local_optim test_local_optim.cpp LIBS coop::planner)
coop_add_test(test_group_optim test_group_optim.cpp LIBS coop::planner)
coop_add_test(test_planner_inputs test_planner_inputs.cpp LIBS coop::planner)
coop_add_test(test_reference_interpolator test_reference_interpolator.cpp LIBS coop::planner)
coop_add_test(test_joint_pd test_joint_pd.cpp LIBS coop::planner)
coop_add_test(test_planner_limits test_planner_limits.cpp LIBS coop::planner)
coop_add_test(test_self_motion_limit test_self_motion_limit.cpp LIBS coop::planner)

# No heap, with Eigen's runtime guard live (no NDEBUG) and NaN-initialised
# matrices, one executable per scalar and model (the iiwa in float is what its
# Cortex-M4F image runs). -O0: the proof does not depend on optimisation, and
# optimising the guarded planner (every Eigen assert live) takes many minutes.
# Compiled by clang (cmake/CoopClangCompile.cmake: GCC takes about 100 s per
# scalar, clang about 20). Host Release build only (COOP_NO_HEAP_PROOFS,
# tests/CMakeLists.txt).
if(COOP_NO_HEAP_PROOFS)
  set(names test_planner_no_heap_double test_planner_no_heap_float
            test_planner_no_heap_iiwa14_double test_planner_no_heap_iiwa14_float)
  set(scalars double float double float)
  set(models PandaModel PandaModel Iiwa14Model Iiwa14Model)
  set(suites PlannerNoHeapDouble PlannerNoHeapFloat PlannerNoHeapIiwa14Double
             PlannerNoHeapIiwa14Float)
  foreach(name scalar model suite IN ZIP_LISTS names scalars models suites)
    coop_add_test(${name} LIBS coop::firmware)
    target_compile_definitions(${name} PRIVATE EIGEN_RUNTIME_NO_MALLOC
                                               EIGEN_INITIALIZE_MATRICES_BY_NAN
                                               COOP_NO_HEAP_SCALAR=${scalar}
                                               COOP_NO_HEAP_MODEL=${model}
                                               COOP_NO_HEAP_SUITE=${suite})
    coop_compile_with_clang(${name} test_planner_no_heap.cpp OPTIONS -UNDEBUG -O0)
  endforeach()
endif()

# Convergence (issue 8): the smooth law's continuity and the fast solver.
coop_add_test(test_smooth_law test_smooth_law.cpp LIBS coop::planner)
coop_add_test(test_potential_hessian test_potential_hessian.cpp LIBS coop::planner)
coop_add_test(test_early_exit_obstacle_work test_early_exit_obstacle_work.cpp LIBS coop::planner)
coop_add_test(test_group_residual_jacobian test_group_residual_jacobian.cpp LIBS coop::planner)
coop_add_test(test_fast_solver test_fast_solver.cpp LIBS coop::planner)
coop_add_test(test_flow_trial_step test_flow_trial_step.cpp LIBS coop::planner)
# Where the Newton solver lands against the long Euler run, from 200 random
# starts (at most 1 in another basin: the host's figure). Host builds only: on
# armhf under qemu-user 5 of 200 borderline starts tip into other basins
# (measured 2026-12-17; the last bits of the Newton steps differ there, and
# the basin crossings are issue 18's open defect), and the run takes 88 s.
# Its scenarios come from host_sim/tools (COOP_BUILD_HOST_TOOLS).
if(NOT CMAKE_CROSSCOMPILING AND TARGET coop_team_scenarios)
  coop_add_test(test_newton_accuracy test_newton_accuracy.cpp LIBS coop::planner
                coop_team_scenarios)
endif()

# The fast solver's worst-case instruction count, printed by callgrind (Release only:
# the count is meaningless in a sanitizer build).
find_program(COOP_VALGRIND valgrind)
if(COOP_VALGRIND AND NOT COOP_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  add_executable(fast_solver_instructions fast_solver_instructions.cpp)
  target_link_libraries(fast_solver_instructions PRIVATE coop::planner coop::settings)
  add_test(NAME fast_solver_instructions
           COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:fast_solver_instructions>
                   -D VALGRIND=${COOP_VALGRIND} -D OUT=${CMAKE_CURRENT_BINARY_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fast_solver_instructions.cmake)
  add_test(NAME fast_solver_instructions_iiwa14
           COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:fast_solver_instructions>
                   -D VALGRIND=${COOP_VALGRIND} -D OUT=${CMAKE_CURRENT_BINARY_DIR} -D MODEL=iiwa14
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fast_solver_instructions.cmake)
endif()
