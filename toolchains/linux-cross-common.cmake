# Shared part of the Debian cross toolchains for ARM Linux boards. Included by
# aarch64-linux-gnu.cmake and arm-linux-gnueabihf.cmake after they set
# COOP_CROSS_TRIPLE and COOP_CROSS_QEMU.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${COOP_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${COOP_CROSS_TRIPLE}-g++)

# Debian multiarch: the target's libraries live in /usr/<triple> (crossbuild
# packages) and /usr/lib/<triple> (libfoo-dev:<arch>).
set(CMAKE_FIND_ROOT_PATH /usr/${COOP_CROSS_TRIPLE})
set(CMAKE_LIBRARY_ARCHITECTURE ${COOP_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# Eigen is header-only and architecture-independent; its CMake config is not
# under the find root, so point at it directly.
if(NOT DEFINED Eigen3_DIR)
  set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen's CMake config (header-only)")
endif()

# CLI11 (coop::cli) is header-only too.
if(NOT DEFINED CLI11_DIR)
  set(CLI11_DIR /usr/share/cmake/CLI11 CACHE PATH "CLI11's CMake config (header-only)")
endif()

# pkg-config for libfoo-dev:<arch> packages (libsodium for the hub).
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${COOP_CROSS_TRIPLE}/pkgconfig:/usr/share/pkgconfig)

# binfmt_misc is not mounted on the CI machines: run target binaries (tests,
# gtest discovery) through qemu-user with the target's sysroot.
set(CMAKE_CROSSCOMPILING_EMULATOR ${COOP_CROSS_QEMU} -L /usr/${COOP_CROSS_TRIPLE})
