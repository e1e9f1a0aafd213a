find_package(CLI11 2.1 REQUIRED)

add_executable(dualarm
  main.cpp
  file_io.cpp
)
target_link_libraries(dualarm PRIVATE dualarm_core dualarm_warnings CLI11::CLI11)
