// Minimal Cortex-M runtime: vector table, reset handler (FPU on, .data copied,
// .bss zeroed, stack painted, static constructors run), fault handlers that
// report over semihosting. Symbols come from mps2.ld.

#include "startup.hpp"

#include <cstdint>

#include "console.hpp"
#include "semihosting.hpp"

extern "C" {
extern std::uint32_t __data_load[];
extern std::uint32_t __data_start[];
extern std::uint32_t __data_end[];
extern std::uint32_t __bss_start[];
extern std::uint32_t __bss_end[];
extern std::uint32_t __stack_bottom[];
extern std::uint32_t __stack_top[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

[[noreturn]] void Reset_Handler();
[[noreturn]] void Fault_Handler();
}

namespace {

constexpr std::uint32_t kStackPaint = 0xC0FFEE5Au;
volatile std::uint32_t* const kCpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);

}  // namespace

namespace coop::cortexm {

std::size_t stackHighWater() {
  const std::uint32_t* w = __stack_bottom;
  while (w < __stack_top && *w == kStackPaint) ++w;
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(w));
}

std::size_t stackReserved() {
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(__stack_bottom));
}

void printStackFigures() {
  console().text("stack_reserved_bytes ").integer(static_cast<std::int64_t>(stackReserved()));
  console().newline();
  console().text("stack_used_bytes ").integer(static_cast<std::int64_t>(stackHighWater()));
  console().newline();
}

}  // namespace coop::cortexm

// Runs before anything else: no float code, no library call before the FPU
// is enabled (CP10 and CP11 full access).
extern "C" void Reset_Handler() {
  *kCpacr = *kCpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");

  volatile std::uint32_t* src = __data_load;
  for (volatile std::uint32_t* dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (volatile std::uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0u;

  // Paint the stack below the reset handler's own frame (a 64-byte margin).
  std::uintptr_t sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (volatile std::uint32_t* w = __stack_bottom;
       reinterpret_cast<std::uintptr_t>(w) < sp - 64u;) {
    *w++ = kStackPaint;
  }

  for (void (**ctor)() = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();

  const int rc = imageMain();
  coop::cortexm::console().flush();
  coop::cortexm::semihostExit(rc);
}

// Any fault (e.g. an M7 image on the M4, whose FPU has no double unit: a
// NOCP usage fault escalated to HardFault) ends the run with status 3.
extern "C" void Fault_Handler() {
  std::uint32_t ipsr;
  asm volatile("mrs %0, ipsr" : "=r"(ipsr));
  coop::cortexm::console()
      .text("FAULT: exception ")
      .integer(static_cast<std::int64_t>(ipsr & 0x1FFu))
      .newline();
  coop::cortexm::semihostExit(3);
}

namespace {

using Handler = void (*)();

// Entry 0 is the initial stack pointer, then the 15 system exceptions and a
// few external interrupts (none is enabled by the images).
__attribute__((section(".isr_vector"), used)) const Handler kVectorTable[16] = {
    reinterpret_cast<Handler>(__stack_top),
    Reset_Handler,
    Fault_Handler,  // NMI
    Fault_Handler,  // HardFault
    Fault_Handler,  // MemManage
    Fault_Handler,  // BusFault
    Fault_Handler,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    Fault_Handler,  // SVCall
    Fault_Handler,  // DebugMonitor
    nullptr,
    Fault_Handler,  // PendSV
    Fault_Handler,  // SysTick
};

}  // namespace
