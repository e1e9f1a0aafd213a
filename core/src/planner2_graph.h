#pragma once
// Planner 2's manipulation graph: its nodes are the components of the two C_grasp grids (one per
// grasp pairing), each with its free cells listed; an anchor is a grasp configuration of a node,
// and a node is reached by a transit from the node before. Internal to the core.

#include "dualarm/cgrasp.h"
#include "dualarm/closed_chain.h"
#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dualarm::planner2 {

// The closed chain of one pairing, its halfway configurations led by an arm as the grid's cells
// are (ChainHalfway::ArmLed).
ClosedChain chain_of(const Scene& scene, const Validity& validity, std::array<int, 2> pairing);

// Node ids of the manipulation graph: the components of grid 0, then those of grid 1.
struct Graph {
  std::array<CgraspGrid, 2> grids;
  std::array<int, 2> offset{0, 0};
  int components = 0;
  std::vector<long> members;       // free cells ordered by node
  std::vector<long> member_start;  // per node, into members; one more at the end

  int grid_of(int node) const { return node >= offset[1] ? 1 : 0; }
  int node_of(int grid, long cell) const {
    const std::int32_t c = grids[static_cast<std::size_t>(grid)].component(cell);
    return c < 0 ? -1 : offset[static_cast<std::size_t>(grid)] + c;
  }
  long size(int node) const {
    return member_start[static_cast<std::size_t>(node) + 1] -
           member_start[static_cast<std::size_t>(node)];
  }
};

// Lists each node's cells (after both grids are built); false when the context said stop
// (polled every 512 rows of psi, some 60 000 cells).
bool index_members(Graph& g, PlanContext& context);

// A grasp configuration of a component, off the grid or on it, and the cell it is joined to.
struct Anchor {
  int node = -1;
  long cell = -1;
  Config config;  // exact: the effectors on their grasp points
};

// How a node was reached: a transit from `from` (a configuration of the node before) to the
// node's entry configuration.
struct Reach {
  int previous = -1;  // -1: the start
  Config from;        // the configuration the transit leaves (a cell's, or the start's)
  long from_cell = -1;
  Anchor entry;
  std::vector<Config> transit;  // its waypoints, from `from` to the entry
};

}  // namespace dualarm::planner2
