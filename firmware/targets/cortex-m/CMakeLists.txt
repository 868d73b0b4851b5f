# Bare-metal test images for QEMU's MPS2 boards (mps2-an500: Cortex-M7,
# mps2-an386: Cortex-M4F), run by ctest through CMAKE_CROSSCOMPILING_EMULATOR
# (qemu-system-arm ... -semihosting-config enable=on,target=native -kernel).

set(COOP_TARGET_SCALAR "${COOP_TARGET_SCALAR}" CACHE STRING "Scalar of the planner on this target")
if(NOT COOP_TARGET_SCALAR)
  message(FATAL_ERROR "COOP_TARGET_SCALAR (double|float) comes from the toolchain file")
endif()

# The arm of the images: one build per model. The host reference values
# (common/include/coop/targets/reference_values.hpp) are the Panda's; an
# image of another model checks what holds without them (planner_image.cpp).
set(COOP_MODEL "panda" CACHE STRING "Arm model of the bare-metal images (panda|iiwa14)")
set_property(CACHE COOP_MODEL PROPERTY STRINGS panda iiwa14)
if(COOP_MODEL STREQUAL "panda")
  set(coop_model_type coop::PandaModel)
elseif(COOP_MODEL STREQUAL "iiwa14")
  set(coop_model_type coop::Iiwa14Model)
else()
  message(FATAL_ERROR "COOP_MODEL is '${COOP_MODEL}': expected panda or iiwa14")
endif()

# Startup, semihosting and console as objects, so the vector table is always linked.
add_library(coop_cortexm_runtime OBJECT startup.cpp semihosting.cpp console.cpp markers.cpp)
target_link_libraries(coop_cortexm_runtime PUBLIC coop::settings)
target_include_directories(coop_cortexm_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

set(coop_linker_script ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)

# coop_add_image(NAME SOURCES... [DEFINES ...]): NAME.elf linked with mps2.ld.
function(coop_add_image name)
  cmake_parse_arguments(arg "" "" "DEFINES" ${ARGN})
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_compile_definitions(${name} PRIVATE COOP_TARGET_SCALAR=${COOP_TARGET_SCALAR}
                                             COOP_TARGET_MODEL=${coop_model_type} ${arg_DEFINES})
  target_link_libraries(${name} PRIVATE coop_cortexm_runtime coop::targets coop::settings)
  target_link_options(${name} PRIVATE -T${coop_linker_script} --specs=nano.specs
                      -Wl,-Map=$<TARGET_FILE:${name}>.map)
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${coop_linker_script})
endfunction()

# What the images check: the Panda's against the host's reference values,
# another model's against what needs no reference (central differences,
# its limits).
if(COOP_MODEL STREQUAL "panda")
  set(kinematics_check kinematics_matches_host)
  set(cycle_check planner_cycle_matches_host)
else()
  set(kinematics_check kinematics_matches_differences_${COOP_MODEL})
  set(cycle_check planner_cycle_within_limits_${COOP_MODEL})
endif()

coop_add_image(coop_kinematics_image kinematics_image.cpp)
add_test(NAME cortex_m.${kinematics_check} COMMAND coop_kinematics_image)
set_tests_properties(cortex_m.${kinematics_check} PROPERTIES TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "PASS")

# The two counting modes of count_instructions.sh (block lengths from in_asm,
# and one instruction per block with -singlestep) give the same count.
add_test(NAME cortex_m.instruction_count_modes_agree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_count_modes.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/count_instructions.sh
                 ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:coop_kinematics_image>)
set_tests_properties(cortex_m.instruction_count_modes_agree PROPERTIES
                     PASS_REGULAR_EXPRESSION "COUNT MODES AGREE" TIMEOUT 120)

# The no-heap guard must reject an image that allocates: these probes are
# built only by their tests, which pass on the linker script's message.
foreach(probe malloc operator_new)
  set(defines)
  if(probe STREQUAL "operator_new")
    set(defines COOP_PROBE_OPERATOR_NEW)
  endif()
  coop_add_image(coop_heap_probe_${probe} heap_probe.cpp DEFINES ${defines})
  set_target_properties(coop_heap_probe_${probe} PROPERTIES EXCLUDE_FROM_ALL ON)
  add_test(NAME cortex_m.no_heap_guard_rejects_${probe}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target coop_heap_probe_${probe})
  set_tests_properties(cortex_m.no_heap_guard_rejects_${probe} PROPERTIES
                       PASS_REGULAR_EXPRESSION "heap allocation pulled into a bare-metal image"
                       TIMEOUT 120 RESOURCE_LOCK coop_build_tree)
endforeach()

# coop_add_memory_test(IMAGE RAM_BUDGET FLASH_BUDGET): the memory proof of an image.
function(coop_add_memory_test image ram_budget flash_budget)
  add_test(NAME cortex_m.${image}_memory_within_budget
           COMMAND ${CMAKE_COMMAND} -DIMAGE=$<TARGET_FILE:${image}>
                   "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DSIZE_TOOL=${CMAKE_SIZE}
                   -DRAM_BUDGET=${ram_budget} -DFLASH_BUDGET=${flash_budget}
                   -DLABEL=${COOP_QEMU_MACHINE} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_memory.cmake)
  set_tests_properties(cortex_m.${image}_memory_within_budget PROPERTIES
                       PASS_REGULAR_EXPRESSION "MEMORY BUDGET OK" TIMEOUT 300)
endfunction()
coop_add_memory_test(coop_kinematics_image 16384 65536)

# The planner image: the coordinated cycle on every CycleScenario, checked
# against the host (numerics), its memory (budgets of issue 6: RAM static +
# stack <= 16 KiB, flash <= 64 KiB) and, on the M7, its instruction counts.
if(NOT COOP_HAVE_PLANNER)
  return()
endif()
# COOP_PLANNER_OPT (from the toolchain, e.g. -Os): the planner's localOptim and
# groupOptim in their own translation unit with these extra flags (flash);
# empty: the planner is compiled inside planner_image.cpp with the image's flags.
set(COOP_PLANNER_OPT "${COOP_PLANNER_OPT}" CACHE STRING "Extra flags of the planner image's planner (empty: one translation unit)")
if(COOP_PLANNER_OPT)
  coop_add_image(coop_planner_image planner_image.cpp planner_instances.cpp
                 DEFINES COOP_IMAGE_SPLIT_PLANNER)
  separate_arguments(coop_planner_opt UNIX_COMMAND "${COOP_PLANNER_OPT}")
  set_source_files_properties(planner_instances.cpp PROPERTIES COMPILE_OPTIONS "${coop_planner_opt}")
else()
  coop_add_image(coop_planner_image planner_image.cpp)
endif()
add_test(NAME cortex_m.${cycle_check} COMMAND coop_planner_image)
set_tests_properties(cortex_m.${cycle_check} PROPERTIES TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "PASS")
coop_add_memory_test(coop_planner_image 16384 65536)
# Constant time (issue 6 asks it of the M7; the M4F's counts are the
# README's figures for that target). The ceiling holds the cycle to 2 % above
# the largest measured cycle of the default planner (2026-12-25 13:40;
# Panda: M7 2.78 M, M4F 3.42 M instructions; iiwa 14: M7 2.76 M, M4F
# 3.40 M): GCC's inlining across the
# image is fragile, and an unrelated header change once added 9 % to the M7
# cycle unnoticed. Lower it with the README when the cycle gets cheaper.
if(COOP_MODEL STREQUAL "iiwa14")
  if(COOP_TARGET_SCALAR STREQUAL "float")
    set(cycle_ceiling 3466000)
  else()
    set(cycle_ceiling 2812000)
  endif()
elseif(COOP_TARGET_SCALAR STREQUAL "float")
  set(cycle_ceiling 3489000)
else()
  set(cycle_ceiling 2837000)
endif()
add_test(NAME cortex_m.planner_cycle_constant_time
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/count_instructions.sh 1
                 paper_stick,no_obstacle,obstacle_at_every_poi,near_singularity,near_joint_limits
                 ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:coop_planner_image>)
set_tests_properties(cortex_m.planner_cycle_constant_time PROPERTIES
                     PASS_REGULAR_EXPRESSION "CONSTANT TIME OK" TIMEOUT 900
                     ENVIRONMENT COOP_CYCLE_CEILING=${cycle_ceiling})
