# 32-bit ARM Linux, hard float (Raspberry Pi 2/3 with a 32-bit OS): Debian
# crossbuild-essential-armhf, i.e. ARMv7-A + VFPv3-D16 (no Pi Zero or Pi 1).
# Tests run under qemu-arm.
set(CMAKE_SYSTEM_PROCESSOR arm)
set(COOP_CROSS_TRIPLE arm-linux-gnueabihf)
set(COOP_CROSS_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross-common.cmake)
