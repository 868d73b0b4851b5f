coop_add_test(test_forward_kinematics test_forward_kinematics.cpp LIBS coop::kinematics)
coop_add_test(test_jacobian test_jacobian.cpp LIBS coop::kinematics)
coop_add_test(test_jacobian_derivative test_jacobian_derivative.cpp LIBS coop::kinematics)
coop_add_test(test_directional_motion test_directional_motion.cpp LIBS coop::kinematics)
coop_add_test(test_so3 test_so3.cpp LIBS coop::kinematics)
coop_add_test(test_sincos test_sincos.cpp LIBS coop::kinematics)
coop_add_test(test_elementwise test_elementwise.cpp test_elementwise_compact.cpp LIBS coop::kinematics)
coop_add_test(test_atan2 test_atan2.cpp LIBS coop::kinematics)
coop_add_test(test_pose_mean test_pose_mean.cpp LIBS coop::kinematics)

# No heap: always built without NDEBUG so that Eigen's runtime no-malloc guard
# (an eigen_assert) is live, and with matrices initialised to NaN so that any
# read of an unset coefficient shows up in the results.
# Compiled by clang at -O0, like the planner's proof (tests/planner). Host
# Release build only (COOP_NO_HEAP_PROOFS, tests/CMakeLists.txt).
if(COOP_NO_HEAP_PROOFS)
  coop_add_test(test_kinematics_no_heap LIBS coop::kinematics)
  target_compile_definitions(test_kinematics_no_heap PRIVATE EIGEN_RUNTIME_NO_MALLOC
                                                             EIGEN_INITIALIZE_MATRICES_BY_NAN)
  coop_compile_with_clang(test_kinematics_no_heap test_no_heap.cpp OPTIONS -UNDEBUG -O0)
endif()

# KDL is a host-only reference peer.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(orocos_kdl REQUIRED)
  coop_add_test(test_kdl_agreement test_kdl_agreement.cpp LIBS coop::kinematics
                ${orocos_kdl_LIBRARIES})
  target_include_directories(test_kdl_agreement SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
endif()
