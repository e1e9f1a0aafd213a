#include "planner3_stats.h"

namespace dualarm::planner3 {
namespace {

#define DUALARM_SEARCH_ROW(type, name) {#name, &SearchStats::name},
constexpr detail::StatRow<SearchStats, long> kSearchCounters[] = {
    DUALARM_PLANNER3_SEARCH_STATS(DUALARM_SEARCH_ROW)};
#undef DUALARM_SEARCH_ROW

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
