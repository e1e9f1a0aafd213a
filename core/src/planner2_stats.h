#pragma once
// Planner 2's counts and composite times, each written into the plan's stats under its name once
// its phase has run (the graph search's and the transfers' times are their PhaseTimers').
// Internal to the core.

#include "dualarm/cgrasp.h"
#include "dualarm/plan.h"
#include "planner2_search.h"

#include <array>
#include <optional>

namespace dualarm::planner2 {

// One C_grasp grid's counts, written with its pairing's suffix (`components_p01`, ...).
// largest_component in cells.
#define DUALARM_PLANNER2_GRID_STATS(X) \
  X(double, components)                \
  X(double, free_cells)                \
  X(double, largest_component)         \
  X(double, collision_checks)

struct GridCounts {
  DUALARM_PLANNER2_GRID_STATS(DUALARM_STAT_FIELD)
};
GridCounts grid_counts(const CgraspGrid& g);

// grid_ms: both grids' builds but their grouping; components_ms: the grouping into components
// and its listing; components: nodes of the manipulation graph; transfer_expansions: cells
// expanded, all transfers; components_used: nodes on the plan's path.
#define DUALARM_PLANNER2_STATS(X)               \
  X(std::optional<double>, grid_ms)             \
  X(std::optional<double>, components_ms)       \
  X(std::optional<double>, components)          \
  X(std::optional<double>, nodes_reached)       \
  X(std::optional<double>, transfer_expansions) \
  X(std::optional<double>, components_used)

struct Stats {
  std::array<std::optional<GridCounts>, 2> grids;  // pairings {0, 1} and {1, 0}
  std::optional<SearchCounts> search;
  DUALARM_PLANNER2_STATS(DUALARM_STAT_FIELD)

  // The stats set into plan.stats under their names.
  void write(Plan& plan) const;
};

}  // namespace dualarm::planner2
