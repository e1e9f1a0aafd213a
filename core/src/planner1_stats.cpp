#include "planner1_stats.h"

namespace dualarm::planner1 {
namespace {

#define DUALARM_STATS_ROW(type, name) {#name, &Stats::name},
constexpr detail::StatRow<Stats, std::optional<double>> kCounts[] = {
    DUALARM_PLANNER1_STATS(DUALARM_STATS_ROW)};
#undef DUALARM_STATS_ROW

}  // namespace

void Stats::write(Plan& plan) const {
  detail::write_stats(plan, *this, kCounts);
}

}  // namespace dualarm::planner1
