#pragma once
/// Planner 3 of Koga and Latombe (section 6): arms in the bar's plane, two redundant 3-link arms,
/// joint stops allowed. Randomized potential field planning (RPP, Barraquand and Latombe) on the
/// implicit grid of the closed chain (chain3.h): down motions along a potential of the bar (by
/// default NF1 over its own configurations; the paper's workspace potential of its two ends is
/// bar_potential ControlPoints) to a local minimum; at a minimum a bounded number of escape
/// attempts, each a random walk (probability 0.8) or a transit path (0.2) followed by a down
/// motion, won when the new minimum is lower; random backtracking onto the current path when all
/// fail. The transit's kind comes from the collisions met during the down motion: inter-arm
/// collisions predominating give a two-arm transit that swaps the grasps, otherwise a one-arm
/// transit of the arm that hit obstacles most, around one of the obstacles it hit, with an
/// artificial barrier from its grasp point to that obstacle. Each transit is itself planned by RPP
/// in the moving arms' joint grid, drawn by wavefront potentials of the effectors, once a
/// cross-section scan of C_grasp has shown that its goal region is not empty. Every subpath is
/// smoothed; the plan is checked.

#include "dualarm/chain3.h"
#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/settings_field.h"
#include "dualarm/transit.h"
#include "dualarm/workspace_potential.h"

namespace dualarm {

// Planner 3's own plan options, one row each: X(type, name, default, range, label, doc). The
// settings struct declares each as a field with its default, and the options table
// (plan_options.cpp) makes each a row, its range a Row of that file. Why the defaults:
// - walk_probability: the paper's empirical choice between the two sorts of escape.
// - escape_attempts, walk_max_steps: RPP's two key knobs, which the paper leaves open (background
//   2.6-2.7); a walk's duration is drawn uniformly in [1, walk_max_steps].
// - max_minima: a bound on work, not time, so that a seed gives the same plan on any machine.
// - transit_walk_max_steps, transit_max_motions, transit_goals_tried: each transit is RPP in the
//   moving arms' joint grid (one or two arms, 3 joints each), bounded so; its goals are the
//   scanned goal configurations, nearest first.
// - smoothing_trials: the paper smooths all subpaths after the search, by random shortcuts.
// - potential_grid: the workspace grid of the NF1 potentials (the bar's ends with ControlPoints,
//   the arms' control points, the transits' wavefronts), Planner 1's 128.
// - comfort_weight: 0 is the bar's potential alone, flat along the arms' redundancy, so that down
//   motions never use it and stop at a joint stop within a few steps; the term, the sum over
//   limited joints of ((q - middle) / half range)^2, moves the last links away from the stops.
// - arm_potential_weight: the arms' control points (background 2.4), NF1 of each elbow and wrist
//   towards where the most comfortable free grasp of the goal pose has them: the down motions
//   then lead the arms through the gaps the bar passes (0: the bar's potential alone).
// - reach_votes_swap: the paper swaps when inter-arm collisions predominate; a down motion is also
//   stopped by reach and joint stops, which a swap undoes and going around an obstacle does not,
//   so true counts those with the inter-arm collisions (false: the paper's rule alone).
// - transit_fallback: when the kind of transit the paper's rule picks has nothing to aim at (an
//   empty goal scan, no obstacle hit to go around), true tries the other kind in the same attempt.
#define DUALARM_PLANNER3_BAR_OPTION(X)                                                        \
  X(BarPotentialKind, bar_potential, BarPotentialKind::CobjNf1, (choice(kBarPotentialNames)), \
    "bar potential", "the potential the bar's down motions follow")
#define DUALARM_PLANNER3_OPTIONS(X)                                                        \
  X(double, walk_probability, 0.8, (number(Sign::Any, 0.0, 1.0)), "walk probability",      \
    "the chance that an escape from a minimum is a random walk rather than a transit")     \
  X(int, escape_attempts, 16, (integer(1, 1'000)), "escapes per minimum",                  \
    "escape attempts at one local minimum before backtracking")                            \
  X(int, walk_max_steps, 40, (integer(1, 10'000)), "walk steps",                           \
    "a random walk's duration is drawn from 1 to this many grid steps")                    \
  X(long, max_minima, 20'000, (integer(1, 10'000'000)), "local minima",                    \
    "local minima met before the search gives up")                                         \
  X(int, transit_walk_max_steps, 30, (integer(1, 10'000)), "transit walk steps",           \
    "the duration bound of a transit's random walks")                                      \
  X(long, transit_max_motions, 1'500, (integer(1, 10'000'000)), "transit motions",         \
    "motions tested per transit before it fails")                                          \
  X(int, transit_goals_tried, 6, (integer(1, 100)), "transit goals",                       \
    "goal configurations a transit tries to join, nearest first")                          \
  X(int, smoothing_trials, 120, (integer(0, 100'000)), "smoothing trials",                 \
    "random shortcuts tried per subpath once the search is over")                          \
  X(int, potential_grid, 128, (integer(8, 1024)), "potential grid",                        \
    "cells along the workspace's longer side of the potentials' grid")                     \
  X(double, comfort_weight, 0.5, (number(Sign::NonNegative, {}, 100.0)), "comfort weight", \
    "weight of the arms' joint-range term in the potential")                               \
  X(double, arm_potential_weight, 0.25, (number(Sign::NonNegative, {}, 100.0)),            \
    "arm potential weight", "weight of the arms' control points in the potential")         \
  X(bool, reach_votes_swap, true, (kind(Kind::Boolean)), "reach votes swap",               \
    "moves refused for reach or joint stops count towards a swap of the grasps")           \
  X(bool, transit_fallback, true, (kind(Kind::Boolean)), "transit fallback",               \
    "the other kind of transit is tried when the chosen one has nothing to aim at")

struct Planner3Settings {
  // The closed chain's grid (paper: 3 degrees), each joint turning by up to 4 increments between
  // adjacent points rather than chain3's 3, since a joint may swing fast (docs/decisions.md).
  Chain3Settings chain{{.closeness_increments = 4.0}};
  // Sum, not Planner 1's min + epsilon max: with one end leading, the bar turns across its way,
  // which two arms holding both its ends seldom follow (docs/decisions.md).
  ArbitrationOptions arbitration{.rule = Arbitration::Sum};
  // The bar's potential: ControlPoints is the paper's (background 2.4), the NF1 of each of its
  // ends, arbitrated, with minima of the bar's own; CobjNf1 is NF1 over the bar's configurations
  // on the closed chain's (x, y, theta) grid, whose minima are only the arms' (docs/decisions.md).
  enum class BarPotentialKind { ControlPoints, CobjNf1 };
  DUALARM_PLANNER3_BAR_OPTION(DUALARM_SETTINGS_FIELD)
  // The transits' joint grid; shortcuts: before a transit's RPP, straight motions to its nearest
  // goals, and for the start's grasp the arms in turn: a few motion checks or small searches that
  // often suffice. Off, every transit is the paper's RPP.
  TransitOptions transit{};
  DUALARM_PLANNER3_OPTIONS(DUALARM_SETTINGS_FIELD)
};

/// Plans the scene; the result is checked by the path checker and is `solved` only if accepted.
/// Scenes outside the planner's assumptions get `invalid_scene` with the reason.
/// Precondition: the settings that are plan options are within their ranges (docs/api.md);
/// api::check_plan_options refuses others, naming each. The seed of the context drives every
/// random choice (the same seed, the same plan, natively and in wasm).
///
/// Stats besides time_ms and regrasps: minima, escapes_tried, escapes_won, random_walks,
/// transits_one_arm, transits_two_arm (found and kept on the path), transit_attempts,
/// transit_failures, transit_no_goal (scans that found the goal region empty),
/// transit_no_obstacle (one-arm transits with no obstacle hit to go around), transit_fallbacks
/// (attempts that tried the other kind, transit_fallback), backtracks,
/// down_steps, smoothing_gain (fraction of the path's joint travel removed), and the phase times
/// potential_ms, search_ms, smoothing_ms, check_ms.
Plan plan_planner3(const Scene& scene, const Planner3Settings& settings, PlanContext& context);

}  // namespace dualarm
