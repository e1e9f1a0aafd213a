#include "planner1_stats.h"

#include "stats_table.h"

namespace dualarm::planner1 {
namespace {

// The one list of the stats' names.
constexpr detail::StatRow<Stats, std::optional<double>> kCounts[] = {
    {"cells_expanded", &Stats::cells_expanded},
    {"bar_path_cells", &Stats::bar_path_cells},
    {"transit_expansions", &Stats::transit_expansions},
    {"grasp_placements", &Stats::grasp_placements},
};

}  // namespace

void Stats::write(Plan& plan) const {
  detail::write_stats(plan, *this, kCounts);
}

}  // namespace dualarm::planner1
