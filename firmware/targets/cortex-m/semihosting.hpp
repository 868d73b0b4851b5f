#pragma once
// ARM semihosting (bkpt 0xAB on M-profile) for console output and the exit
// code. QEMU: -semihosting-config enable=on,target=native; the text arrives on
// QEMU's stderr and the exit code becomes QEMU's.

namespace coop::cortexm {

/// Writes a NUL-terminated string to the host console (SYS_WRITE0).
void semihostWrite(const char* text);

/// Ends the emulation with `code` as the host's exit status
/// (SYS_EXIT_EXTENDED, ADP_Stopped_ApplicationExit).
[[noreturn]] void semihostExit(int code);

}  // namespace coop::cortexm
