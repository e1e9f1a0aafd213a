#include "planner2_stats.h"

#include "stats_table.h"

#include <algorithm>
#include <cstddef>

namespace dualarm::planner2 {
namespace {

// The one list of the stats' names.
constexpr detail::StatRow<GridCounts, double> kGridCounts[] = {
    {"components_", &GridCounts::components},
    {"free_cells_", &GridCounts::free_cells},
    {"largest_component_", &GridCounts::largest_component},
    {"collision_checks_", &GridCounts::collision_checks},
};
constexpr const char* kPairings[] = {"p01", "p10"};
constexpr detail::StatRow<SearchCounts, long> kSearchCounts[] = {
    {"nodes_expanded", &SearchCounts::nodes_expanded},
    {"links", &SearchCounts::links},
    {"jump_points", &SearchCounts::jump_points},
    {"jump_points_tried", &SearchCounts::jump_points_tried},
    {"transit_searches", &SearchCounts::transit_searches},
    {"transit_expansions", &SearchCounts::transit_expansions},
};
constexpr detail::StatRow<Stats, std::optional<double>> kValues[] = {
    {"grid_ms", &Stats::grid_ms},
    {"components_ms", &Stats::components_ms},
    {"components", &Stats::components},
    {"nodes_reached", &Stats::nodes_reached},
    {"transfer_expansions", &Stats::transfer_expansions},
    {"components_used", &Stats::components_used},
};

}  // namespace

GridCounts grid_counts(const CgraspGrid& g) {
  GridCounts c;
  c.components = static_cast<double>(g.component_sizes.size());
  c.free_cells = static_cast<double>(g.free_cells);
  c.largest_component = g.component_sizes.empty()
                            ? 0.0
                            : static_cast<double>(*std::max_element(g.component_sizes.begin(),
                                                                    g.component_sizes.end()));
  c.collision_checks = static_cast<double>(g.collision_checks);
  return c;
}

void Stats::write(Plan& plan) const {
  for (std::size_t p = 0; p < 2; ++p) {
    if (grids[p]) detail::write_stats(plan, *grids[p], kGridCounts, kPairings[p]);
  }
  if (search) detail::write_stats(plan, *search, kSearchCounts);
  detail::write_stats(plan, *this, kValues);
}

}  // namespace dualarm::planner2
