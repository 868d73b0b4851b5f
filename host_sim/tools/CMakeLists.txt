add_executable(coop-kin coop_kin.cpp)
target_link_libraries(coop-kin PRIVATE coop::kinematics coop::settings)

# Convergence figures of the planner (CONVERGENCE.md): paper vs smooth law, fast vs Euler.
add_executable(coop-convergence coop_convergence.cpp)
target_link_libraries(coop-convergence PRIVATE coop::firmware coop::settings)
