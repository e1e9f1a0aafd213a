#pragma once
// Planner 3's moves on the closed chain's grid: down motions along the potential and random walks
// (Brownian motion on the grid, background 2.6), with the memo of what they have tested. A lazy
// move leaves its motion untested until the branch it is on would win. Internal to the core.

#include "planner3_search.h"

#include <cstddef>
#include <vector>

namespace dualarm::planner3 {

// Down motion from branch.back(): to the lowest free adjacent point while one is lower. The
// collisions of the points it explores are counted into `hits`.
void descend(const Problem& p, SearchState& s, std::vector<Step>& branch, Hits& hits,
             bool lazy = false);

// Random walk from branch.back(): `steps` tries, each to an adjacent point drawn at random,
// taken when free. With `lazy`, a step's motion is not tested yet (its ends are): most escapes
// are lost and their walks thrown away, and first_blocked tests the motions of the branch that
// wins.
void walk(const Problem& p, SearchState& s, std::vector<Step>& branch, int steps,
          bool lazy = false);

// A walk's duration, drawn uniformly in [1, max_steps].
int walk_length(SearchState& s, int max_steps);

// The first step of `branch` whose motion from the step before it is not free (after testing
// the lazy walk's steps in order), or branch.size() when all are.
std::size_t first_blocked(const Problem& p, SearchState& s, std::vector<Step>& branch);

}  // namespace dualarm::planner3
