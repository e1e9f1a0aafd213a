#pragma once
// Planner 3's counters, each written into the plan's stats under its name. Internal to the core.

#include "dualarm/plan.h"
#include "stats_table.h"

namespace dualarm::planner3 {

// What the search counts (planner3.h lists their meanings), each under its name.
#define DUALARM_PLANNER3_SEARCH_STATS(X) \
  X(long, minima)                        \
  X(long, escapes_tried)                 \
  X(long, escapes_won)                   \
  X(long, random_walks)                  \
  X(long, transit_attempts)              \
  X(long, transit_failures)              \
  X(long, transit_no_goal)               \
  X(long, transit_no_obstacle)           \
  X(long, one_arm_blocked_by_other)      \
  X(long, transit_fallbacks)             \
  X(long, backtracks)                    \
  X(long, down_steps)

struct SearchStats {
  DUALARM_PLANNER3_SEARCH_STATS(DUALARM_STAT_FIELD)

  // Every counter into plan.stats under its field's name.
  void write(Plan& plan) const;
};

// What the smoothing and the plan's segments count.
struct SmoothingStats {
  double before = 0.0;  // rad, the joint travel of the subpaths before smoothing
  double after = 0.0;   // rad, and after
  long transits_one_arm = 0;
  long transits_two_arm = 0;

  // smoothing_gain (the fraction of the joint travel removed) and the transits kept.
  void write(Plan& plan) const;
};

}  // namespace dualarm::planner3
