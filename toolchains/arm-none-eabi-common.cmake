# Shared part of the bare-metal Cortex-M toolchains (Debian gcc-arm-none-eabi,
# libstdc++-arm-none-eabi-newlib). Included by cortex-m7.cmake and
# cortex-m4f.cmake after they set COOP_CPU_FLAGS and COOP_QEMU_MACHINE.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "")
# No OS to link a test executable against: try_compile builds a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Flash (the fast solver, Solver::kFast, is the images' planner; measured on
# the M4F Panda image at -O2, 88.1 KB with all of this off):
#  - COOP_PLANNER_NO_EULER_SOLVER: Solver::kEuler's loops left out (-2.2 KB);
#  - EIGEN_UNROLLING_LIMIT=0: Eigen's fixed-size expressions as loops, not
#    unrolled (-16.7 KB). It changes the order of Eigen's sums (its unrolled
#    reductions add pairwise, its loops left to right), so results differ
#    from the host's in the last bits; the host's SSE2 build differs from
#    the unrolled image in the same way;
#  - COOP_ROTATION_OWN_SINCOS: rotX/rotZ of a run-time angle use coop's
#    sinCos instead of libm's sin/cos (-4.2 KB).
# RAM (static + stack <= 16 KiB; the fast solver's frames put the M7 Panda
# image at 18.8 KB): COOP_PLANNER_STACK_SPLIT keeps the fast solver's pieces
# out of line (COOP_PLANNER_NOINLINE), so that their locals are on the stack
# only while they run (M7 Panda stack 8 656 -> 6 064 B).
set(COOP_IMAGE_BUDGET_FLAGS
    "-DCOOP_PLANNER_NO_EULER_SOLVER=1 -DEIGEN_UNROLLING_LIMIT=0 -DCOOP_ROTATION_OWN_SINCOS=1 -DCOOP_PLANNER_STACK_SPLIT=1")
# -ffunction-sections/-fdata-sections + --gc-sections keep only what is used.
# No exceptions, no RTTI, no thread-safe statics (no OS), no atexit.
set(COOP_BARE_METAL_FLAGS
    "${COOP_CPU_FLAGS} -mthumb -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit -fno-math-errno -DCOOP_PLANNER_COMPACT=1 ${COOP_IMAGE_BUDGET_FLAGS}")
set(CMAKE_C_FLAGS_INIT "${COOP_CPU_FLAGS} -mthumb -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${COOP_BARE_METAL_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${COOP_CPU_FLAGS} -mthumb")
# -O2, not -O3: -O3's unrolling makes the M7 planner image ~81 KB (over the
# 64 KiB flash budget) for 1.17x fewer instructions; at -O2 it is ~61 KB.
# (CMake appends its own "-O3 -DNDEBUG" to *_RELEASE_INIT, so set the cache entry.)
if(NOT DEFINED COOP_BARE_METAL_OPT)
  set(COOP_BARE_METAL_OPT -O2)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "${COOP_BARE_METAL_OPT} -DNDEBUG" CACHE STRING "Flags for Release builds")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${COOP_CPU_FLAGS} -mthumb -nostartfiles -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
if(NOT DEFINED Eigen3_DIR)
  set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen's CMake config (header-only)")
endif()

# ctest runs the images on QEMU's MPS2 boards with semihosting (output on
# stderr, the image's exit code becomes QEMU's).
set(COOP_QEMU_SYSTEM qemu-system-arm CACHE STRING "")
set(CMAKE_CROSSCOMPILING_EMULATOR ${COOP_QEMU_SYSTEM} -M ${COOP_QEMU_MACHINE} -cpu ${COOP_QEMU_CPU}
    -nographic -monitor none -serial none -semihosting-config enable=on,target=native -kernel)
