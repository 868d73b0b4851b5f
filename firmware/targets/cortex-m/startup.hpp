#pragma once
// What the minimal Cortex-M runtime (startup.cpp) offers the images.

#include <cstddef>

namespace coop::cortexm {

/// Bytes of the stack region written so far: the reset handler paints the
/// stack with a pattern before main, this finds the lowest overwritten word.
/// The figure is exact for the paths the image ran (the planner has one path).
std::size_t stackHighWater();

/// Size of the reserved stack region [bytes].
std::size_t stackReserved();

/// Prints "stack_reserved_bytes N" and "stack_used_bytes N" (read by
/// check_memory.cmake).
void printStackFigures();

}  // namespace coop::cortexm

/// The image's entry point, called by the reset handler after .data/.bss and
/// the FPU are set up; its return value becomes QEMU's exit status.
int imageMain();
