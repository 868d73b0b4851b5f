# Project-wide compile settings, applied through the coop_settings interface target.
add_library(coop_settings INTERFACE)
add_library(coop::settings ALIAS coop_settings)
# The flags every compiler gets (also the clang-built objects,
# cmake/CoopClangCompile.cmake); compiler-specific ones follow below.
set(COOP_COMMON_FLAGS
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
  # No fused multiply-add: results are reproducible across x86-64 and ARM.
  -ffp-contract=off
  # sqrt never sets errno (nothing reads it), so GCC may vectorise loops with
  # sqrt in them; the bare-metal toolchains set the same.
  -fno-math-errno)
if(COOP_WERROR)
  list(APPEND COOP_COMMON_FLAGS -Werror)
endif()
target_compile_options(coop_settings INTERFACE ${COOP_COMMON_FLAGS})
# GCC's garbage collector runs dozens of times per Eigen-heavy file at its
# default thresholds; raising them trades about 0.3 GB of RAM per compile for
# 10-15 % less compile time (the planner's no-heap proof: 81 -> 70 s). Compile
# time only: the generated code is the same.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(coop_settings INTERFACE
    "SHELL:--param ggc-min-expand=1000" "SHELL:--param ggc-min-heapsize=2000000")
endif()
if(COOP_SANITIZE)
  # UBSan without its null and alignment checks. GCC emits the two as one
  # check on every pointer and reference use, which doubles the compile time
  # of the Eigen-heavy files (test_group_optim: about 80 -> 40 s) and is what made
  # the sanitizer build the longest part of CI. What they would find is
  # covered otherwise: ASan reports every null or wild dereference, and no
  # code here loads through a cast pointer (the wire codec reads bytes, and
  # byte_io.hpp bit-casts with memcpy). The other UBSan checks stay on.
  set(coop_sanitizers -fsanitize=address,undefined -fno-sanitize=null,alignment)
  target_compile_options(coop_settings INTERFACE
    ${coop_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(coop_settings INTERFACE ${coop_sanitizers})
endif()
