# Host-only tools: demos, the coop-plan JSON tool, benchmarks.
add_subdirectory(tools)
add_subdirectory(bench)
