#include "planner3_stats.h"

#include "stats_table.h"

namespace dualarm::planner3 {
namespace {

// The one list of the search's stats: name and counter.
constexpr detail::StatRow<SearchStats, long> kSearchCounters[] = {
    {"minima", &SearchStats::minima},
    {"escapes_tried", &SearchStats::escapes_tried},
    {"escapes_won", &SearchStats::escapes_won},
    {"random_walks", &SearchStats::random_walks},
    {"transit_attempts", &SearchStats::transit_attempts},
    {"transit_failures", &SearchStats::transit_failures},
    {"transit_no_goal", &SearchStats::transit_no_goal},
    {"transit_no_obstacle", &SearchStats::transit_no_obstacle},
    {"one_arm_blocked_by_other", &SearchStats::one_arm_blocked_by_other},
    {"transit_fallbacks", &SearchStats::transit_fallbacks},
    {"backtracks", &SearchStats::backtracks},
    {"down_steps", &SearchStats::down_steps},
};

}  // namespace

void SearchStats::write(Plan& plan) const {
  detail::write_stats(plan, *this, kSearchCounters);
}

void SmoothingStats::write(Plan& plan) const {
  plan.stats["smoothing_gain"] = before > 0.0 ? 1.0 - after / before : 0.0;
  plan.stats["transits_one_arm"] = static_cast<double>(transits_one_arm);
  plan.stats["transits_two_arm"] = static_cast<double>(transits_two_arm);
}

}  // namespace dualarm::planner3
