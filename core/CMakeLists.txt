add_library(dualarm_core STATIC
  src/api.cpp
  src/api_link.cpp
  src/api_plan.cpp
  src/api_trajectory.cpp
  src/bar_grid.cpp
  src/cgrasp.cpp
  src/closed_chain.cpp
  src/chain3.cpp
  src/check.cpp
  src/collision.cpp
  src/detmath.cpp
  src/geometry.cpp
  src/grasp_grid_options.cpp
  src/json_util.cpp
  src/kinematics.cpp
  src/large_buffer.cpp
  src/link.cpp
  src/plan.cpp
  src/plan_context.cpp
  src/plan_io.cpp
  src/plan_options.cpp
  src/planner1.cpp
  src/planner1_assembly.cpp
  src/planner1_bar_search.cpp
  src/planner1_grasps.cpp
  src/planner1_potential.cpp
  src/planner1_regrasps.cpp
  src/planner1_stats.cpp
  src/planner2.cpp
  src/planner2_assembly.cpp
  src/planner2_graph.cpp
  src/planner2_jump_points.cpp
  src/planner2_search.cpp
  src/planner2_stats.cpp
  src/planner2_transfer.cpp
  src/planner3.cpp
  src/planner3_aims.cpp
  src/planner3_connect.cpp
  src/planner3_descent.cpp
  src/planner3_escapes.cpp
  src/planner3_potential.cpp
  src/planner3_search.cpp
  src/planner3_smoothing.cpp
  src/planner3_stats.cpp
  src/planner3_transit.cpp
  src/planner_run.cpp
  src/render_svg.cpp
  src/scene.cpp
  src/scene_io.cpp
  src/scene_gen.cpp
  src/svg_text.cpp
  src/text.cpp
  src/trajectory.cpp
  src/trajectory_certify.cpp
  src/trajectory_closure.cpp
  src/trajectory_columns.cpp
  src/trajectory_io.cpp
  src/trajectory_mapping.cpp
  src/trajectory_path.cpp
  src/trajectory_plot.cpp
  src/trajectory_profile.cpp
  src/trajectory_sampling.cpp
  src/transit.cpp
  src/transit_grid.cpp
  src/transit_rrt.cpp
  src/validity.cpp
  src/workspace_potential.cpp
)
target_include_directories(dualarm_core PUBLIC include PRIVATE src)
target_link_libraries(dualarm_core PUBLIC dualarm_deps PRIVATE dualarm_warnings)
target_compile_definitions(dualarm_core PRIVATE DUALARM_VERSION="${PROJECT_VERSION}")

# Share links are decoded with zlib's raw inflate natively; the wasm build only encodes (the page
# inflates with the browser's DecompressionStream).
if(DUALARM_LINK_DECODER)
  find_package(ZLIB REQUIRED)
  target_link_libraries(dualarm_core PRIVATE ZLIB::ZLIB)
  target_compile_definitions(dualarm_core PUBLIC DUALARM_LINK_DECODER=1)
endif()

# nlohmann/json is the heaviest header the core parses: once per build, not once per file.
target_precompile_headers(dualarm_core PRIVATE <nlohmann/json.hpp>)

# Planner 1's bar search asks its grasp-type tests and its potential at every neighbour of every
# cell it expands: compiled as one translation unit they inline, as they did in one file, while
# each keeps its own file (docs/decisions.md). The other files are compiled one by one.
set_target_properties(dualarm_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(src/planner1_bar_search.cpp src/planner1_grasps.cpp
                            src/planner1_potential.cpp PROPERTIES UNITY_GROUP planner1_search)
