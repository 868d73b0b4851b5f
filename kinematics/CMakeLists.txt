# Header-only, heap-free, fixed-size Panda kinematics (namespace coop).
add_library(coop_kinematics INTERFACE)
add_library(coop::kinematics ALIAS coop_kinematics)
target_include_directories(coop_kinematics INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coop_kinematics INTERFACE Eigen3::Eigen)
target_compile_features(coop_kinematics INTERFACE cxx_std_17)
