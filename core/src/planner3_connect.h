#pragma once
// Planner 3's ends: from the scene's start, a two-arm transit to a grasp of the start pose; from
// the goal pose's grid point, a transfer to the exact goal pose and a two-arm transit to the
// scene's goal. Internal to the core.

#include "planner3_search.h"

namespace dualarm::planner3 {

// The first grasp: route.path's first step, reached by route.start_transit from the scene's start
// (pairing {0, 1} first), or the start itself when it holds the bar already.
bool begin_route(const Problem& p, SearchState& s);

// The goal reached from route.path's last point (at the goal pose's grid point): a transfer to the
// exact goal pose (route.goal_pose_config), then route.goal_transit to the scene's goal.
bool finish_route(const Problem& p, SearchState& s);

}  // namespace dualarm::planner3
