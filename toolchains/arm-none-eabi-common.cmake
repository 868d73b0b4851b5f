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

# -ffunction-sections/-fdata-sections + --gc-sections keep only what is used.
# No exceptions, no RTTI, no thread-safe statics (no OS), no atexit.
set(COOP_BARE_METAL_FLAGS
    "${COOP_CPU_FLAGS} -mthumb -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit -fno-math-errno -DCOOP_PLANNER_COMPACT=1")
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
