#pragma once
/// Planner 2 of Koga and Latombe (section 5): arms in the bar's plane, two 2-link arms, joint stops
/// allowed. The manipulation graph: its nodes are the connected components of C_grasp (one 3-D
/// grid per grasp pairing, see cgrasp.h) plus the start and the goal; its links, built lazily as
/// the graph is searched breadth-first from the start, are transit paths found by best-first
/// search on the 4-D grid of the arms between jump points (two configurations of two components
/// with the same bar pose), at most `max_jump_points` per pair, drawn at random from the seed.
/// Transfer paths join a component's entry and exit by best-first search over its cells.

#include "dualarm/cgrasp.h"
#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/settings_field.h"
#include "dualarm/transit.h"

namespace dualarm {

/// The order in which the breadth-first search tries a node's successors (the paper is silent).
enum class SuccessorOrder {
  GoalThenSize,  // components holding a grasp of the goal pose first, then the larger ones
  Index,         // by component number: pairing {0, 1} first, each in the order of its cells
};

// Planner 2's own plan options, one row each: X(type, name, default, row, label, doc), as Planner
// 3's (planner3.h). transit_max_expansions bounds each transit search, work done; the paper is
// silent. A jump point whose transit is not found within it costs the bound; the next of the 30 is
// often easier than searching on.
#define DUALARM_PLANNER2_OPTIONS(X)                                                               \
  X(int, max_jump_points, 30, (integer(1, 100'000)), "jump points per pair",                      \
    "the most jump points tried per pair of nodes")                                               \
  X(long, transit_max_expansions, 50'000, (integer(1, 100'000'000).keyed("jump_max_expansions")), \
    "jump expansions", "the work bound of each transit search from a jump point, in nodes")       \
  X(SuccessorOrder, successor_order, SuccessorOrder::GoalThenSize, (choice(kSuccessorNames)),     \
    "successors", "the order in which the graph search tries a node's successors")

struct Planner2Settings {
  CgraspSettings cgrasp{};   // the C_grasp grids (paper: 3 degrees)
  TransitOptions transit{};  // transits on the 4-D grid of the arms
  DUALARM_PLANNER2_OPTIONS(DUALARM_SETTINGS_FIELD)
  long max_transfer_expansions = 2'000'000;  // bound of each transfer search, work done
};

/// Plans the scene; the result is checked by the path checker and is `solved` only if accepted.
/// Scenes outside the planner's assumptions get `invalid_scene` with the reason.
/// Precondition: the settings that are plan options are within their ranges (docs/api.md);
/// api::check_plan_options refuses others, naming each.
Plan plan_planner2(const Scene& scene, const Planner2Settings& settings, PlanContext& context);

}  // namespace dualarm
