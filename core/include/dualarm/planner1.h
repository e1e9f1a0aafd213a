#pragma once
/// Planner 1 of Koga and Latombe (section 4): arms above the bar's plane, two 2-link arms without
/// joint stops. A bar path by best-first search on a grid over C_obj with grasp-type continuity,
/// the fewest regrasps along it, and transit paths on a 4-D grid over the arms.

#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/settings_field.h"
#include "dualarm/transit.h"
#include "dualarm/workspace_potential.h"

namespace dualarm {

/// Where the fewest regrasps go along the bar path (their number is the same).
enum class RegraspPlacement {
  RunEnds,   // the paper: each run of one type as long as it goes, the regrasp at its end
  Roomiest,  // each regrasp where the arms have the most clearance, so its transit is easy
};

// Planner 1's own plan options, in three lists for the table's order (plan_options.cpp), one row
// each: X(type, name, default, row, label, doc), as Planner 3's (planner3.h). The paper is silent
// on all but allow_regrasps and closeness_cells; why the others:
// - bar_margin_m: m added to the bar's radius in the C_obj grid; negative: half the largest travel
//   of a bar point in one grid step, so that two adjacent free cells have a free straight motion
//   between.
// - arm_clearance_m: 0 lets the arms merely not touch, as in the paper. A step keeps a type only
//   when the arms' clearances at its ends (and, where needed, halfway) exceed their travel, which
//   proves the closed chain's straight motion free.
// - closeness_max_turn_rad: the paper's closeness bounds the elbow, this bounds link 2 too, so
//   that joints unwrap unambiguously.
// - regrasp_placement: Roomiest keeps the paper's number of regrasps, at the places that make
//   their transits easy.
#define DUALARM_PLANNER1_REGRASP_OPTIONS(X)                        \
  X(bool, allow_regrasps, true, (kind(Kind::Boolean)), "regrasps", \
    "false keeps one grasp type along the whole bar path")
#define DUALARM_PLANNER1_CLOSENESS_OPTIONS(X)                                               \
  X(double, closeness_cells, 2.0, (number(Sign::Positive, {}, 100.0)), "closeness (cells)", \
    "how far an elbow may move in one step of a grasp type, in cells")
#define DUALARM_PLANNER1_OPTIONS(X)                                                               \
  X(double, bar_margin_m, -1.0, (number(Sign::Any, {}, 1.0e3).with_unit("m")), "bar margin (m)",  \
    "added to the bar's radius in its grid; negative: half a grid step's travel")                 \
  X(double, arm_clearance_m, 0.0, (number(Sign::NonNegative, {}, 1.0e3).with_unit("m")),          \
    "arm clearance (m)", "clearance kept between the arms at every grasp configuration")          \
  X(double, closeness_max_turn_rad, 0.35,                                                         \
    (number(Sign::Positive, {}, 180.0).in_degrees("closeness_max_turn_deg")), "largest turn (°)", \
    "the largest turn of a link in one step of a grasp type")                                     \
  X(RegraspPlacement, regrasp_placement, RegraspPlacement::Roomiest, (choice(kPlacementNames)),   \
    "regrasps at", "where the fewest regrasps go along the bar path")                             \
  X(int, transit_retries, 8, (integer(0, 64)), "transit retries",                                 \
    "other placements of a regrasp tried when its transit fails")

struct Planner1Settings {
  int grid_x = 128;                  // cells over the workspace width (paper: 128)
  int grid_y = 128;                  // cells over the workspace height (paper: 128)
  int grid_theta = 120;              // cells over a full turn (paper: 120, i.e. 3 degrees)
  ArbitrationOptions arbitration{};  // the paper's min + epsilon max
  DUALARM_PLANNER1_REGRASP_OPTIONS(DUALARM_SETTINGS_FIELD)
  DUALARM_PLANNER1_CLOSENESS_OPTIONS(DUALARM_SETTINGS_FIELD)
  // transits on the 4-D grid of the arms; off, shortcuts leave the paper's planner, slower
  TransitOptions transit{};
  long max_bar_expansions = 10'000'000;     // search bound, work done
  long transit_max_expansions = 2'000'000;  // bound of each transit search, work done
  DUALARM_PLANNER1_OPTIONS(DUALARM_SETTINGS_FIELD)
};

/// Plans the scene; the result is checked by the path checker and is `solved` only if accepted.
/// Scenes outside the planner's assumptions get `invalid_scene` with the reason.
/// Precondition: the settings that are plan options are within their ranges (docs/api.md);
/// api::check_plan_options refuses others, naming each.
Plan plan_planner1(const Scene& scene, const Planner1Settings& settings, PlanContext& context);

}  // namespace dualarm
