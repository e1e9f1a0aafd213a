// Planner 2's stats: each grid's counts under its pairing's suffix, the search's counts, and
// only what the run's phases set.

#include "planner2_stats.h"

#include <catch2/catch.hpp>

namespace dualarm::planner2 {
namespace {

TEST_CASE("planner 2's stats write each grid under its pairing and only what was set",
          "[planner2]") {
  Stats stats;
  GridCounts g;
  g.components = 3.0;
  g.free_cells = 100.0;
  g.largest_component = 90.0;
  g.collision_checks = 7.0;
  stats.grids[1] = g;
  Plan plan;
  stats.write(plan);
  CHECK(plan.stats.at("components_p10") == 3.0);
  CHECK(plan.stats.at("free_cells_p10") == 100.0);
  CHECK(plan.stats.at("largest_component_p10") == 90.0);
  CHECK(plan.stats.at("collision_checks_p10") == 7.0);
  CHECK(plan.stats.size() == 4);

  SearchCounts counts;
  counts.links = 2;
  counts.jump_points = 50;
  stats.search = counts;
  stats.components = 6.0;
  stats.write(plan);
  CHECK(plan.stats.at("links") == 2.0);
  CHECK(plan.stats.at("jump_points") == 50.0);
  CHECK(plan.stats.at("nodes_expanded") == 0.0);
  CHECK(plan.stats.at("components") == 6.0);
  CHECK(plan.stats.count("components_p01") == 0);
  CHECK(plan.stats.count("transfer_expansions") == 0);
}

}  // namespace
}  // namespace dualarm::planner2
