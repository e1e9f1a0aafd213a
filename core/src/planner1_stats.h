#pragma once
// Planner 1's counts, each written into the plan's stats under its name once its phase has run
// (the phases' times are their PhaseTimers'). Internal to the core.

#include "dualarm/plan.h"
#include "stats_table.h"

#include <optional>

namespace dualarm::planner1 {

// The cells the bar search expanded, the cells of the bar path found, the transit nodes expanded
// over all placements, and the placements of the grasps assembled.
#define DUALARM_PLANNER1_STATS(X)              \
  X(std::optional<double>, cells_expanded)     \
  X(std::optional<double>, bar_path_cells)     \
  X(std::optional<double>, transit_expansions) \
  X(std::optional<double>, grasp_placements)

struct Stats {
  DUALARM_PLANNER1_STATS(DUALARM_STAT_FIELD)

  // The counts set into plan.stats under their fields' names.
  void write(Plan& plan) const;
};

}  // namespace dualarm::planner1
