#pragma once
// Planner 2's transfer paths: inside one component of C_grasp, from the cell a transit entered to
// the cell a transit leaves, the bar carried by both arms as a closed chain from cell to cell.
// Internal to the core.

#include "dualarm/cgrasp.h"
#include "dualarm/closed_chain.h"
#include "dualarm/scene.h"
#include "search.h"

#include <vector>

namespace dualarm::planner2 {

struct TransferResult {
  bool found = false;
  long expanded = 0;      // cells expanded, over all rounds
  long rounds = 0;        // searches: one more for each step found blocked
  long steps_tested = 0;  // closed motions between cells tested
};

// A path of cells of one component from the cell of `out.back()` (whose exact configuration is
// already the last waypoint) to `exit_cell`, then on to `exit` when given (an exact configuration
// off the grid), appended to `out`. Best-first search by the grid distance over the cells'
// adjacency, lazily: the steps are taken as free until the path is found, then each is tested as
// a closed motion (see ClosedChain); the first blocked step is struck out and the search runs
// again. Most steps between adjacent free cells are free, so few are tested.
TransferResult transfer(const Scene& scene, const ClosedChain& chain, const CgraspGrid& grid,
                        long entry_cell, long exit_cell, const Config* exit, long max_expansions,
                        detail::PhaseTimer& phase, std::vector<Config>& out);

}  // namespace dualarm::planner2
