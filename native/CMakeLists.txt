find_package(CLI11 2.1 REQUIRED)

add_executable(dualarm
  main.cpp
  bench_table.cpp
  file_io.cpp
  terminal.cpp
)
target_link_libraries(dualarm PRIVATE dualarm_core dualarm_warnings CLI11::CLI11)
# `dualarm bench` times the bundled scenes of the tree it was built from.
target_compile_definitions(dualarm PRIVATE DUALARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# How soon each planner stops after a time limit or a cancel (scripts/test.sh prints it).
add_executable(dualarm_stop_latency stop_latency.cpp bench_table.cpp)
find_package(Threads REQUIRED)
target_link_libraries(dualarm_stop_latency PRIVATE dualarm_core dualarm_warnings Threads::Threads)
target_compile_definitions(dualarm_stop_latency PRIVATE DUALARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Transit queries alone: the paper's door against the sampling strategy (docs/benchmarks.md).
add_executable(dualarm_transit_bench transit_bench.cpp bench_table.cpp)
target_link_libraries(dualarm_transit_bench PRIVATE dualarm_core dualarm_warnings)
target_compile_definitions(dualarm_transit_bench PRIVATE DUALARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# With Debian's libompl-dev installed, the bench also times OMPL's RRTConnect on the same queries:
# a peer benchmark only, never a dependency of the product.
find_package(ompl QUIET)
if(OMPL_FOUND)
  target_compile_definitions(dualarm_transit_bench PRIVATE DUALARM_OMPL=1)
  target_include_directories(dualarm_transit_bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # OMPL's own library: the Boost libraries it names are its runtime's, not the bench's
  set(dualarm_ompl_libraries ${OMPL_LIBRARIES})
  list(FILTER dualarm_ompl_libraries INCLUDE REGEX "ompl")
  target_link_libraries(dualarm_transit_bench PRIVATE ${dualarm_ompl_libraries})
endif()

# The bench tables, unit-tested on their own (they are the CLI's, not the core's).
if(DUALARM_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  add_executable(dualarm_bench_table_tests ../tests/core/main.cpp bench_table_test.cpp bench_table.cpp)
  target_link_libraries(dualarm_bench_table_tests PRIVATE dualarm_core dualarm_warnings
                        Catch2::Catch2)
  # this folder is added before the top level enables testing, so it enables its own
  enable_testing()
  add_test(NAME bench_table COMMAND dualarm_bench_table_tests)
endif()
