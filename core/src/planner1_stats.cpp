#include "planner1_stats.h"

#include <utility>

namespace dualarm::planner1 {
namespace {

// The one list of the stats' names.
constexpr std::pair<const char*, std::optional<double> Stats::*> kCounts[] = {
    {"cells_expanded", &Stats::cells_expanded},
    {"bar_path_cells", &Stats::bar_path_cells},
    {"transit_expansions", &Stats::transit_expansions},
    {"grasp_placements", &Stats::grasp_placements},
};

}  // namespace

void Stats::write(Plan& plan) const {
  for (const auto& [name, count] : kCounts) {
    if (this->*count) plan.stats[name] = *(this->*count);
  }
}

}  // namespace dualarm::planner1
