# 64-bit ARM Linux (Raspberry Pi 3/4/5 with a 64-bit OS): Debian
# crossbuild-essential-arm64, tests run under qemu-aarch64.
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(COOP_CROSS_TRIPLE aarch64-linux-gnu)
set(COOP_CROSS_QEMU qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross-common.cmake)
