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
struct GridCounts {
  double components = 0.0;
  double free_cells = 0.0;
  double largest_component = 0.0;  // cells
  double collision_checks = 0.0;
};
GridCounts grid_counts(const CgraspGrid& g);

struct Stats {
  std::array<std::optional<GridCounts>, 2> grids;  // pairings {0, 1} and {1, 0}
  std::optional<double> grid_ms;                   // ms, both grids' builds but their grouping
  std::optional<double> components_ms;  // ms, the grouping into components and its listing
  std::optional<double> components;     // nodes of the manipulation graph
  std::optional<SearchCounts> search;
  std::optional<double> nodes_reached;
  std::optional<double> transfer_expansions;  // cells expanded, all transfers
  std::optional<double> components_used;      // nodes on the plan's path

  // The stats set into plan.stats under their names.
  void write(Plan& plan) const;
};

}  // namespace dualarm::planner2
