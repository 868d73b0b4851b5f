# Target-support tests: the committed host reference values against this
# build's computation (host: header current; cross: target reproduces host).
# Numbers only: not repeated in the sanitizer build.
if(COOP_SANITIZE)
  return()
endif()
coop_add_test(reference_values_test reference_values_test.cpp LIBS coop::targets)
if(CMAKE_CROSSCOMPILING)
  target_compile_definitions(reference_values_test PRIVATE COOP_CROSS_TARGET)
endif()
