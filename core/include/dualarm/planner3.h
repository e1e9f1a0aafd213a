#pragma once
/// Planner 3 of Koga and Latombe (section 6): arms in the bar's plane, two redundant 3-link arms,
/// joint stops allowed. Randomized potential field planning (RPP, Barraquand and Latombe) on the
/// implicit grid of the closed chain (chain3.h): down motions along a workspace potential of the
/// bar's two ends to a local minimum; at a minimum a bounded number of escape attempts, each a
/// random walk (probability 0.8) or a transit path (0.2) followed by a down motion, won when the
/// new minimum is lower; random backtracking onto the current path when all fail. The transit's
/// kind comes from the collisions met during the down motion: inter-arm collisions predominating
/// give a two-arm transit that swaps the grasps, otherwise a one-arm transit of the arm that hit
/// obstacles most, around one of the obstacles it hit, with an artificial barrier from its grasp
/// point to that obstacle. Each transit is itself planned by RPP in the moving arms' joint grid,
/// drawn by wavefront potentials of the effectors, once a cross-section scan of C_grasp has shown
/// that its goal region is not empty. Every subpath is smoothed; the plan is checked.

#include "dualarm/chain3.h"
#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/workspace_potential.h"

namespace dualarm {

struct Planner3Settings {
  Chain3Settings chain{};  // the closed chain's grid (paper: 3 degrees)
  // The bar's potential: NF1 of each end over a workspace grid, arbitrated as in Planner 1.
  int potential_grid = 128;  // cells along the workspace's longer side (Planner 1's 128)
  Arbitration arbitration = Arbitration::MinPlusMax;
  double arbitration_epsilon = 0.1;
  // The paper's empirical choice between the two sorts of escape.
  double walk_probability = 0.8;
  // What the paper leaves open (RPP's two key knobs, background 2.6-2.7):
  int escape_attempts = 16;    // attempts at one minimum before backtracking
  int walk_max_steps = 40;     // a walk's duration is drawn uniformly in [1, walk_max_steps]
  long max_minima = 20'000;    // local minima met before the search gives up (work, not time)
  // Transits: RPP in the moving arms' joint grid (one or two arms, 3 joints each).
  double transit_step_rad = 3.0 * kPi / 180.0;  // joint grid increment (paper: 3 degrees)
  int transit_walk_max_steps = 30;              // duration bound of a transit's random walks
  long transit_max_motions = 6'000;             // motions tested per transit before it fails
  int transit_goals_tried = 6;  // scanned goal configurations a transit tries to join, nearest first
  // Smoothing (paper: all subpaths, after the search): random shortcuts per subpath.
  int smoothing_trials = 120;
};

/// Plans the scene; the result is checked by the path checker and is `solved` only if accepted.
/// Scenes outside the planner's assumptions get `invalid_scene` with the reason. The seed of the
/// context drives every random choice (the same seed, the same plan, natively and in wasm).
///
/// Stats besides time_ms and regrasps: minima, escapes_tried, escapes_won, random_walks,
/// transits_one_arm, transits_two_arm (found and kept on the path), transit_attempts,
/// transit_failures, transit_no_goal (scans that found the goal region empty),
/// transit_no_obstacle (one-arm transits with no obstacle hit to go around), backtracks,
/// down_steps, smoothing_gain (fraction of the path's joint travel removed), and the phase times
/// potential_ms, search_ms, smoothing_ms, check_ms.
Plan plan_planner3(const Scene& scene, const Planner3Settings& settings, PlanContext& context);

}  // namespace dualarm
