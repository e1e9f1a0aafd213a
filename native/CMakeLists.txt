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
