#pragma once
// Planner 3's counters, each written into the plan's stats under its name. Internal to the core.

#include "dualarm/plan.h"

namespace dualarm::planner3 {

// What the search counts (planner3.h lists their meanings).
struct SearchStats {
  long minima = 0;
  long escapes_tried = 0;
  long escapes_won = 0;
  long random_walks = 0;
  long transit_attempts = 0;
  long transit_failures = 0;
  long transit_no_goal = 0;
  long transit_no_obstacle = 0;
  long one_arm_blocked_by_other = 0;
  long transit_fallbacks = 0;
  long backtracks = 0;
  long down_steps = 0;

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
