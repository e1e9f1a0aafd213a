#pragma once
// Planner 1's counts, each written into the plan's stats under its name once its phase has run
// (the phases' times are their PhaseTimers'). Internal to the core.

#include "dualarm/plan.h"

#include <optional>

namespace dualarm::planner1 {

struct Stats {
  std::optional<double> cells_expanded;      // cells the bar search expanded
  std::optional<double> bar_path_cells;      // cells of the bar path found
  std::optional<double> transit_expansions;  // transit nodes expanded, all placements
  std::optional<double> grasp_placements;    // placements of the grasps assembled

  // The counts set into plan.stats under their fields' names.
  void write(Plan& plan) const;
};

}  // namespace dualarm::planner1
