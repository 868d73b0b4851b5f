add_executable(coop-kin coop_kin.cpp)
target_link_libraries(coop-kin PRIVATE coop::kinematics coop::settings)
