# Bare-metal Cortex-M4F with the single-precision FPU (STM32F4): the float
# planner (double arithmetic would be software-emulated). Emulated by QEMU's
# mps2-an386 board.
set(COOP_CPU_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(COOP_QEMU_MACHINE mps2-an386)
set(COOP_QEMU_CPU cortex-m4)
set(COOP_TARGET_SCALAR float)
set(COOP_TARGET_CLOCK_MHZ 168)
# The planner (localOptim, groupOptim) at -Os in its own translation unit
# (firmware/targets/cortex-m/CMakeLists.txt): at -O2 the Panda image is
# 64 976 B, too close to the 64 KiB budget; -Os costs about 37 % more
# instructions per cycle. The M7 keeps one translation unit at -O2.
set(COOP_PLANNER_OPT -Os)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
