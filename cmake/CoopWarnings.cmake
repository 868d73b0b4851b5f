# Project-wide compile settings, applied through the coop_settings interface target.
add_library(coop_settings INTERFACE)
add_library(coop::settings ALIAS coop_settings)
target_compile_options(coop_settings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
  # No fused multiply-add: results are reproducible across x86-64 and ARM.
  -ffp-contract=off
  # sqrt never sets errno (nothing reads it), so GCC may vectorise loops with
  # sqrt in them; the bare-metal toolchains set the same.
  -fno-math-errno)
if(COOP_WERROR)
  target_compile_options(coop_settings INTERFACE -Werror)
endif()
if(COOP_SANITIZE)
  target_compile_options(coop_settings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(coop_settings INTERFACE -fsanitize=address,undefined)
endif()
