# Benchmark smoke run and the constant-instruction-count check (host only).
# Release only: under the sanitizers the NLopt peers' thousands of evaluations
# take minutes, and valgrind cannot run sanitizer builds.
if(CMAKE_CROSSCOMPILING OR NOT TARGET coop-bench OR COOP_SANITIZE)
  return()
endif()
# A few iterations of every benchmark; coop-bench exits with 1 when a peer's
# result does not match coop's, when the potential's gradient check fails, or
# a benchmark reports an error.
add_test(NAME bench_smoke
         COMMAND coop-bench --calls=20 --worst-case=200 --random=3 --benchmark_min_time=0.0001
                 --benchmark_filter=. --report=${CMAKE_CURRENT_BINARY_DIR}/smoke_report.json)
set_tests_properties(bench_smoke PROPERTIES TIMEOUT 300)
add_test(NAME planner_instruction_count
         COMMAND ${CMAKE_COMMAND} -DICOUNT=$<TARGET_FILE:coop-icount>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/icount -P ${CMAKE_CURRENT_SOURCE_DIR}/icount.cmake)
set_tests_properties(planner_instruction_count PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "SKIPPED:")
# The peers' derivatives and their reaching coop's optimum (issue 18).
coop_add_test(bench_peers_test peers_test.cpp LIBS coop_bench_peers)
# coop-icount's iteration cap: a bad one is refused with its message, a good
# one runs (the cap only shortens the work).
foreach(bad 0 abc 5x 31)
  add_test(NAME icount_rejects_iterations_${bad}
           COMMAND coop-icount paper local double fast ${bad})
  set_tests_properties(icount_rejects_iterations_${bad} PROPERTIES
                       PASS_REGULAR_EXPRESSION "ITERATIONS must be 1 to 30,")
endforeach()
add_test(NAME icount_accepts_iterations COMMAND coop-icount paper_obstacles local double fast 5)
set_tests_properties(icount_accepts_iterations PROPERTIES PASS_REGULAR_EXPRESSION "status 0")
