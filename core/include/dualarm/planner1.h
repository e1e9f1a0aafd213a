#pragma once
/// Planner 1 of Koga and Latombe (section 4): arms above the bar's plane, two 2-link arms without
/// joint stops. A bar path by best-first search on a grid over C_obj with grasp-type continuity,
/// the fewest regrasps along it, and transit paths on a 4-D grid over the arms.

#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/workspace_potential.h"

namespace dualarm {

/// Where the fewest regrasps go along the bar path (their number is the same).
enum class RegraspPlacement {
  RunEnds,   // the paper: each run of one type as long as it goes, the regrasp at its end
  Roomiest,  // each regrasp where the arms have the most clearance, so its transit is easy
};

struct Planner1Settings {
  int grid_x = 128;      // cells over the workspace width (paper: 128)
  int grid_y = 128;      // cells over the workspace height (paper: 128)
  int grid_theta = 120;  // cells over a full turn (paper: 120, i.e. 3 degrees)
  Arbitration arbitration = Arbitration::MinPlusMax;
  double arbitration_epsilon = 0.1;  // weight of the trailing control point
  double closeness_cells = 2.0;      // elbows may move this many translational increments per step
  bool allow_regrasps = true;        // false: the whole bar path keeps one grasp type
  double transit_step_rad = 3.0 * kPi / 180.0;  // 4-D transit grid increment (paper: 3 degrees)
  long max_bar_expansions = 10'000'000;         // search bound, work done
  // The paper is silent on what follows; each choice is explained beside it.
  // m, added to the bar's radius in the C_obj grid; negative: half the largest travel of a bar
  // point in one grid step, so that two adjacent free cells have a free straight motion between.
  double bar_margin_m = -1.0;
  // m, clearance kept between the arms at every grasp configuration (0: they merely do not touch,
  // as in the paper). A step keeps a type only when the arms' clearances at its ends (and, where
  // needed, halfway) exceed their travel, which proves the closed chain's straight motion free.
  double arm_clearance_m = 0.0;
  // rad, largest turn of either link of an arm in one step of a type: the paper's closeness
  // bounds the elbow, this bounds link 2 too, so that joints unwrap unambiguously.
  double closeness_max_turn_rad = 0.35;
  long transit_max_expansions = 2'000'000;  // bound of each transit search, work done
  // Roomiest: the paper's number of regrasps, at the places that make their transits easy.
  RegraspPlacement regrasp_placement = RegraspPlacement::Roomiest;
  int transit_retries = 8;  // other placements of the grasps tried when a transit is not found
  // Straight transit motions tried before the 4-D grid search (TransitSettings::shortcuts); the
  // paper searches the grid only. Off, the planner is the paper's and slower.
  bool transit_shortcuts = true;
};

/// Plans the scene; the result is checked by the path checker and is `solved` only if accepted.
/// Scenes outside the planner's assumptions get `invalid_scene` with the reason.
/// Precondition: the settings that are plan options are within their ranges (docs/api.md);
/// api::check_plan_options refuses others, naming each.
Plan plan_planner1(const Scene& scene, const Planner1Settings& settings, PlanContext& context);

}  // namespace dualarm
