# coop_compile_with_clang(TARGET SOURCE [OPTIONS ...]): adds SOURCE to TARGET,
# compiled by clang++ into an object that the project compiler links.
#
# For the no-heap proofs only. They build the whole planner with every Eigen
# assert live, and GCC 12 spends minutes on each (about 100 s per planner proof
# at -O0, half of it in overload resolution); clang 14 compiles the same file
# with the same warnings in about 20 s. The proof is of the source, not of the
# compiler: heap use comes from Eigen's and our code paths, which are the same
# under both, and the bare-metal images prove the GCC build at link time
# (firmware/targets/cortex-m). clang uses GCC's libstdc++, so the object links
# with the GCC-built test support and GoogleTest.
#
# The object gets TARGET's include directories and definitions, Eigen as a
# system header, the project's warnings and OPTIONS (e.g. -O0 -UNDEBUG). Without
# clang, or in a cross build, SOURCE is compiled normally with OPTIONS.
find_program(COOP_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)

function(coop_compile_with_clang target source)
  cmake_parse_arguments(arg "" "" "OPTIONS" ${ARGN})
  if(NOT COOP_CLANGXX OR CMAKE_CROSSCOMPILING)
    target_sources(${target} PRIVATE ${source})
    target_compile_options(${target} PRIVATE ${arg_OPTIONS})
    return()
  endif()
  get_filename_component(src ${source} ABSOLUTE)
  set(obj ${CMAKE_CURRENT_BINARY_DIR}/${target}.clang.o)
  # The project's flags without GCC's own (cmake/CoopWarnings.cmake).
  set(warnings ${COOP_COMMON_FLAGS})
  # Eigen first, as -isystem: clang then ignores the same directory in -I.
  set(eigen_inc $<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>)
  # Without the system include folder (GoogleTest's): as -I it would come
  # before libstdc++'s, whose #include_next then misses the C headers.
  set(inc "$<FILTER:$<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>,EXCLUDE,^/usr(/local)?/include/?$>")
  set(defs $<TARGET_PROPERTY:${target},COMPILE_DEFINITIONS>)
  add_custom_command(
    OUTPUT ${obj}
    COMMAND ${COOP_CLANGXX} -std=c++17 ${warnings} "-isystem$<JOIN:${eigen_inc},;-isystem>"
            "$<$<BOOL:${inc}>:-I$<JOIN:${inc},;-I>>" "$<$<BOOL:${defs}>:-D$<JOIN:${defs},;-D>>"
            ${arg_OPTIONS} -MD -MF ${obj}.d -c ${src} -o ${obj}
    DEPFILE ${obj}.d
    COMMAND_EXPAND_LISTS
    COMMENT "Building ${target} (${source}) with clang"
    VERBATIM)
  target_sources(${target} PRIVATE ${obj})
endfunction()
