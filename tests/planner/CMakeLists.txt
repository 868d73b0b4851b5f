coop_add_test(test_local_optim test_local_optim.cpp LIBS coop::firmware)
coop_add_test(test_group_optim test_group_optim.cpp LIBS coop::firmware)
coop_add_test(test_planner_inputs test_planner_inputs.cpp LIBS coop::firmware)
coop_add_test(test_reference_interpolator test_reference_interpolator.cpp LIBS coop::firmware)
coop_add_test(test_joint_pd test_joint_pd.cpp LIBS coop::firmware)

# No heap, with Eigen's runtime guard live (no NDEBUG) and NaN-initialised matrices.
coop_add_test(test_planner_no_heap test_planner_no_heap.cpp LIBS coop::firmware)
target_compile_definitions(test_planner_no_heap PRIVATE EIGEN_RUNTIME_NO_MALLOC
                                                        EIGEN_INITIALIZE_MATRICES_BY_NAN)
target_compile_options(test_planner_no_heap PRIVATE -UNDEBUG)
