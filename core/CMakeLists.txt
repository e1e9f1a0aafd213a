add_library(dualarm_core STATIC
  src/api.cpp
  src/api_plan.cpp
  src/bar_grid.cpp
  src/check.cpp
  src/collision.cpp
  src/detmath.cpp
  src/geometry.cpp
  src/json_util.cpp
  src/kinematics.cpp
  src/plan.cpp
  src/plan_context.cpp
  src/plan_io.cpp
  src/planner1.cpp
  src/render_svg.cpp
  src/scene.cpp
  src/scene_io.cpp
  src/transit.cpp
  src/validity.cpp
  src/workspace_potential.cpp
)
target_include_directories(dualarm_core PUBLIC include PRIVATE src)
target_link_libraries(dualarm_core PUBLIC dualarm_deps PRIVATE dualarm_warnings)
target_compile_definitions(dualarm_core PRIVATE DUALARM_VERSION="${PROJECT_VERSION}")
