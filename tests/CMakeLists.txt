# Unit tests of the core (Catch2 2.13), built natively and, under emcmake, to wasm run by Node.
set(DUALARM_TEST_SOURCES
  core/main.cpp
  core/api_test.cpp
  core/bar_grid_test.cpp
  core/cgrasp_test.cpp
  core/chain3_test.cpp
  core/closed_chain_test.cpp
  core/check_test.cpp
  core/detmath_test.cpp
  core/collision_test.cpp
  core/geometry_test.cpp
  core/kinematics_test.cpp
  core/large_buffer_test.cpp
  core/link_test.cpp
  core/plan_io_test.cpp
  core/plan_options_test.cpp
  core/planner1_test.cpp
  core/planner1_bar_search_test.cpp
  core/planner1_cell_tables_test.cpp
  core/planner1_grasps_test.cpp
  core/planner1_regrasps_test.cpp
  core/planner1_stats_test.cpp
  core/planner2_test.cpp
  core/planner2_stats_test.cpp
  core/planner3_test.cpp
  core/planner3_aims_test.cpp
  core/planner3_potential_test.cpp
  core/planner3_smoothing_test.cpp
  core/planner3_stats_test.cpp
  core/planner_run_test.cpp
  core/render_svg_test.cpp
  core/scene_io_test.cpp
  core/scene_gen_test.cpp
  core/scenes_test.cpp
  core/search_test.cpp
  core/stats_table_test.cpp
  core/text_test.cpp
  core/trajectory_test.cpp
  core/trajectory_io_test.cpp
  core/trajectory_mapping_test.cpp
  core/trajectory_path_test.cpp
  core/trajectory_plot_test.cpp
  core/transit_test.cpp
  core/transit_rrt_test.cpp
  core/validity_test.cpp
  core/workspace_potential_test.cpp
)

add_executable(dualarm_tests ${DUALARM_TEST_SOURCES})
# Catch2 and nlohmann/json parsed once for all the test files; main.cpp defines CATCH_CONFIG_MAIN
# before its own include, so it goes without.
target_precompile_headers(dualarm_tests PRIVATE <catch2/catch.hpp> <nlohmann/json.hpp>)
set_source_files_properties(core/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_link_libraries(dualarm_tests PRIVATE dualarm_core dualarm_warnings)
# The core's internal headers (core/src), for the tests of its internal modules.
target_include_directories(dualarm_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_definitions(dualarm_tests PRIVATE DUALARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# the core's internal modules (core/src/*.h) are tested too, as planner_run_test.cpp does
target_include_directories(dualarm_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)

if(NOT EMSCRIPTEN)
  find_package(Catch2 2.13 REQUIRED)
  target_link_libraries(dualarm_tests PRIVATE Catch2::Catch2)

  # Every bundled scene against the published JSON Schema (valijson, native only).
  add_executable(dualarm_schema_tests core/main.cpp core/schema_test.cpp)
  target_include_directories(dualarm_schema_tests SYSTEM PRIVATE /usr/include)
  target_link_libraries(dualarm_schema_tests PRIVATE dualarm_core dualarm_warnings Catch2::Catch2)
  target_compile_definitions(dualarm_schema_tests PRIVATE DUALARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # Writes the path checker's plan fixtures: make_plan_fixtures <repo root> (run after changing them).
  add_executable(make_plan_fixtures data/make_plan_fixtures.cpp)
  target_link_libraries(make_plan_fixtures PRIVATE dualarm_core dualarm_warnings)

  # Writes the links of tests/data/links/vectors.json: make_link_vectors <repo root>.
  add_executable(make_link_vectors data/links/make_link_vectors.cpp)
  target_link_libraries(make_link_vectors PRIVATE dualarm_core dualarm_warnings)

  # Planner 3 over 10 seeds of each figure (a few seconds) runs beside the rest, natively only:
  # the wasm build is held to the native plans by the golden digests.
  add_test(NAME core_unit COMMAND dualarm_tests "~[seeds]")
  add_test(NAME planner3_seeds COMMAND dualarm_tests "[seeds]")
  add_test(NAME scene_schema COMMAND dualarm_schema_tests)
  add_test(NAME cli COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh" $<TARGET_FILE:dualarm>
                            "${PROJECT_SOURCE_DIR}")

  # One libFuzzer target per reader of outside input; scripts/test.sh runs each on its corpus,
  # tests/fuzz/<target without _fuzz>/.
  if(DUALARM_FUZZ)
    foreach(target scene_reader_fuzz plan_reader_fuzz link_decoder_fuzz)
      add_executable(${target} fuzz/${target}.cpp)
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_libraries(${target} PRIVATE dualarm_core)
    endforeach()
    # the plan reader's fuzzer reads the fixture scenes of tests/data/scenes
    target_compile_definitions(plan_reader_fuzz PRIVATE DUALARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
else()
  # The same unit tests compiled to wasm and run by Node, reading the repo's files through NODERAWFS.
  # Catch2 comes from the staged include folder (see the top-level CMakeLists.txt).
  target_link_options(dualarm_tests PRIVATE -sSINGLE_FILE=1 -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1
                      -sMAXIMUM_MEMORY=1GB -sEXIT_RUNTIME=1)
  find_program(DUALARM_NODE NAMES node nodejs REQUIRED)
  # Node 20's global fetch breaks Emscripten 3.1.6's loader.
  set_target_properties(dualarm_tests PROPERTIES CROSSCOMPILING_EMULATOR
                                                 "${DUALARM_NODE};--no-experimental-fetch")
  add_test(NAME core_unit COMMAND dualarm_tests "~[seeds]")

  # The module as the page sees it, against the bundled scenes and the plan fixtures; compared
  # byte for byte with the native CLI when its path is given (-DDUALARM_CLI=.../native/dualarm).
  set(DUALARM_CLI "" CACHE FILEPATH "Native dualarm CLI the Node tests compare the wasm module with")
  add_test(NAME wasm_node COMMAND "${DUALARM_NODE}" --no-experimental-fetch --test
                                  "${CMAKE_CURRENT_SOURCE_DIR}/node/")
  set_tests_properties(wasm_node PROPERTIES
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    ENVIRONMENT "DUALARM_WASM=$<TARGET_FILE:dualarm_wasm>;DUALARM_CLI=${DUALARM_CLI}")
endif()
