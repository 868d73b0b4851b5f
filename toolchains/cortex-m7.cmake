# Bare-metal Cortex-M7 with the double-precision FPU (i.MX RT1062, STM32H7):
# the double planner. Emulated by QEMU's mps2-an500 board.
set(COOP_CPU_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard")
set(COOP_QEMU_MACHINE mps2-an500)
set(COOP_QEMU_CPU cortex-m7)
set(COOP_TARGET_SCALAR double)
set(COOP_TARGET_CLOCK_MHZ 600)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
