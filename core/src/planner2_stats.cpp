#include "planner2_stats.h"

#include "stats_table.h"

#include <algorithm>
#include <cstddef>

namespace dualarm::planner2 {
namespace {

// Each grid's names end with its pairing's suffix.
#define DUALARM_GRID_ROW(type, name) {#name "_", &GridCounts::name},
#define DUALARM_SEARCH_ROW(type, name) {#name, &SearchCounts::name},
#define DUALARM_STATS_ROW(type, name) {#name, &Stats::name},
constexpr detail::StatRow<GridCounts, double> kGridCounts[] = {
    DUALARM_PLANNER2_GRID_STATS(DUALARM_GRID_ROW)};
constexpr const char* kPairings[] = {"p01", "p10"};
constexpr detail::StatRow<SearchCounts, long> kSearchCounts[] = {
    DUALARM_PLANNER2_SEARCH_STATS(DUALARM_SEARCH_ROW)};
constexpr detail::StatRow<Stats, std::optional<double>> kValues[] = {
    DUALARM_PLANNER2_STATS(DUALARM_STATS_ROW)};
#undef DUALARM_GRID_ROW
#undef DUALARM_SEARCH_ROW
#undef DUALARM_STATS_ROW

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
