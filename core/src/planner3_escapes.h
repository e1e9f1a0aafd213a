#pragma once
// Planner 3's transits at a local minimum of the closed chain's search: the kind the down
// motion's collisions choose (inter-arm collisions predominating give a two-arm transit that
// swaps the grasps, otherwise a one-arm transit of the arm that hit obstacles most, around one of
// them), the other kind when the chosen one has nothing to aim at. Internal to the core.

#include "planner3_search.h"

#include <vector>

namespace dualarm::planner3 {

// A transit from the minimum branch.back(), of the kind `hits` chooses, appended to `branch` as a
// step; false when none was found.
bool escape_transit(const Problem& p, SearchState& s, std::vector<Step>& branch, const Hits& hits);

}  // namespace dualarm::planner3
