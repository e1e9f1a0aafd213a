#pragma once
/// Transit paths: the arms move with the bar fixed, by best-first search on a grid over the arms'
/// joint space (the 4-D C1 x C2 of the paper for two 2-link arms), with exact off-grid ends.

#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"

#include <array>
#include <vector>

namespace dualarm {

struct TransitSettings {
  double step_rad = 3.0 * kPi / 180.0;     // grid increment of every joint (paper: 3 degrees)
  std::array<bool, 2> moving{true, true};  // which arms move (a one-arm transit moves one)
  long max_expansions = 2'000'000;         // search bound (work done, not time, for determinism)
  // Before the grid, straight motions with joints either way round and the arms together or in
  // turn (the paper: the grid search alone; these cost a few motion checks and often suffice).
  bool shortcuts = true;
};

/// The waypoints begin with `from` exactly and end with the configuration reached: `to` on every
/// limited joint and on the arm that does not move, and `to` plus whole turns on the joints
/// without stop, where the path takes the way round it found. A caller continues from that last
/// waypoint (plan segments join exactly), not from `to`.
struct TransitResult {
  bool found = false;
  std::vector<Config> waypoints;  // straight motions between them are free; bar pose fixed
  long expanded = 0;              // grid nodes expanded
};

/// Searches a collision-free motion of the arms from `from` to `to` (same bar pose, and the same
/// values on an arm that does not move) with `validity` deciding every configuration and motion.
/// First the straight motion (the short way round), then (with `shortcuts`) straight motions with
/// the wrapping joints either way round, both arms together or one after the other, then
/// best-first search on the grid from +
/// n * step_rad of the moving joints, by the sum of the joints' distances to `to`, ties to the
/// earlier node; a node is tested (free, and a free motion from an expanded neighbour) when it
/// is first popped, and the goal is joined from a node within one step of it. Collinear grid
/// steps are merged where the merged motion is free too. Joints without stop wrap,
/// so the path may take either way round; limited joints stay within their limits. Polls
/// `context` every expansion: found = false when it stops the search (its stop_status says why),
/// when max_expansions are spent, when no path exists on the grid, and at once (0 expanded) when
/// `from` or `to` is not free.
TransitResult plan_transit(const Validity& validity, const Config& from, const Config& to,
                           const TransitSettings& settings, PlanContext& context);

}  // namespace dualarm
